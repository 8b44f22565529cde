#pragma once
// Where GUI tests save their screenshots: $VGR_SCREENSHOT_DIR (set by ctest to the build
// tree), else vgr-screenshots in the system's temporary directory (not the working directory:
// a test binary run from the source tree would leave its pictures among the sources).

#include <QDir>
#include <QString>

namespace vgr::test {

inline QString screenshotPath(const QString& name) {
    QString dir = qEnvironmentVariable("VGR_SCREENSHOT_DIR");
    if (dir.isEmpty()) dir = QDir(QDir::tempPath()).filePath("vgr-screenshots");
    QDir().mkpath(dir);
    return QDir(dir).filePath(name);
}

}  // namespace vgr::test
