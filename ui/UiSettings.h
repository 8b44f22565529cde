#pragma once
// The operator's remembered choices, kept in QSettings (organization "vgr", application
// "vgr-operator" in the app; tests pass their own file). Read once, written when changed.

#include <QString>

class QSettings;

namespace vgr::ui {

struct UiSettings {
    QString driverUri;                  // last cell the operator connected to
    bool startTrackingOnSelect = true;  // the paper's behaviour: a click starts tracking at once
    QString gainProfileFolder;          // where profile files were last loaded or saved
    QString exportFolder;               // where CSV and PNG exports were last written
    double stepAmplitudeMm = 70.0;      // Figure 8 of the paper
    double stepAmplitudeDeg = 10.0;
    double stepDurationS = 12.0;
};

UiSettings loadUiSettings(const QSettings& store);
void saveUiSettings(const UiSettings& settings, QSettings& store);

}  // namespace vgr::ui
