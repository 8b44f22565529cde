#include "ui/UiSettings.h"

#include <QSettings>

namespace vgr::ui {

UiSettings loadUiSettings(const QSettings& store) {
    UiSettings s;
    s.driverUri = store.value("cell/driverUri", s.driverUri).toString();
    s.recentCells = store.value("cell/recentFiles", s.recentCells).toStringList();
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
    store.setValue("cell/recentFiles", s.recentCells);
    store.setValue("track/startOnSelect", s.startTrackingOnSelect);
    store.setValue("tuning/profileFolder", s.gainProfileFolder);
    store.setValue("tuning/exportFolder", s.exportFolder);
    store.setValue("tuning/stepAmplitudeMm", s.stepAmplitudeMm);
    store.setValue("tuning/stepAmplitudeDeg", s.stepAmplitudeDeg);
    store.setValue("tuning/stepDurationS", s.stepDurationS);
    store.sync();
}

void rememberRecentCell(UiSettings& settings, const QString& path) {
    settings.recentCells.removeAll(path);
    settings.recentCells.prepend(path);
    while (settings.recentCells.size() > kRecentCellCount) settings.recentCells.removeLast();
}

}  // namespace vgr::ui
