#include "ui/UiSettings.h"

#include <QSettings>

namespace vgr::ui {

UiSettings loadUiSettings(const QSettings& store) {
    UiSettings s;
    s.driverUri = store.value("cell/driverUri", s.driverUri).toString();
    s.startTrackingOnSelect = store.value("track/startOnSelect", s.startTrackingOnSelect).toBool();
    s.gainProfileFolder = store.value("tuning/profileFolder", s.gainProfileFolder).toString();
    s.exportFolder = store.value("tuning/exportFolder", s.exportFolder).toString();
    s.stepAmplitudeMm = store.value("tuning/stepAmplitudeMm", s.stepAmplitudeMm).toDouble();
    s.stepAmplitudeDeg = store.value("tuning/stepAmplitudeDeg", s.stepAmplitudeDeg).toDouble();
    s.stepDurationS = store.value("tuning/stepDurationS", s.stepDurationS).toDouble();
    return s;
}

void saveUiSettings(const UiSettings& s, QSettings& store) {
    store.setValue("cell/driverUri", s.driverUri);
    store.setValue("track/startOnSelect", s.startTrackingOnSelect);
    store.setValue("tuning/profileFolder", s.gainProfileFolder);
    store.setValue("tuning/exportFolder", s.exportFolder);
    store.setValue("tuning/stepAmplitudeMm", s.stepAmplitudeMm);
    store.setValue("tuning/stepAmplitudeDeg", s.stepAmplitudeDeg);
    store.setValue("tuning/stepDurationS", s.stepDurationS);
    store.sync();
}

}  // namespace vgr::ui
