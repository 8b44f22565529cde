#pragma once
// Where GUI tests save their screenshots: $VGR_SCREENSHOT_DIR (set by ctest to the build
// tree), else the working directory.

#include <QDir>
#include <QString>

namespace vgr::test {

inline QString screenshotPath(const QString& name) {
    QString dir = qEnvironmentVariable("VGR_SCREENSHOT_DIR");
    if (dir.isEmpty()) dir = QDir::currentPath();
    QDir().mkpath(dir);
    return QDir(dir).filePath(name);
}

}  // namespace vgr::test
