#pragma once
// The operator's remembered choices, kept in QSettings (organization "vgr", application
// "vgr-operator" in the app; tests pass their own file). Read once, written when changed.

#include <QString>
#include <QStringList>

class QSettings;

namespace vgr::ui {

struct UiSettings {
    QString driverUri;                  // last cell the operator connected to
    QStringList recentCells;            // cell files opened or saved, newest first
    bool startTrackingOnSelect = true;  // the paper's behaviour: a click starts tracking at once
    QString gainProfileFolder;          // where profile files were last loaded or saved
    QString exportFolder;               // where CSV and PNG exports were last written
    double stepAmplitudeMm = 70.0;      // Figure 8 of the paper
    double stepAmplitudeDeg = 10.0;
    double stepDurationS = 12.0;
};

inline constexpr int kRecentCellCount = 8;

UiSettings loadUiSettings(const QSettings& store);
// Puts `path` first in the recent cell files, once, keeping at most kRecentCellCount.
void rememberRecentCell(UiSettings& settings, const QString& path);
void saveUiSettings(const UiSettings& settings, QSettings& store);

}  // namespace vgr::ui
