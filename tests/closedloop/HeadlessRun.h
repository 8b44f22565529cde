#pragma once
// Runs vgr-operator --headless as a user does and reads the report it writes.

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtGlobal>

#include <cmath>

namespace vgr::test {

struct HeadlessRun {
    int exitCode = -1;
    QString stderrText;
    QJsonObject report;
};

inline HeadlessRun runHeadless(const QStringList& args, int timeoutMs = 600000) {
    QTemporaryDir dir;
    const QString reportPath = dir.filePath("report.json");
    QProcess p;
    p.start(VGR_OPERATOR_EXE,
            QStringList{"--headless"} + args + QStringList{"--report", reportPath});
    HeadlessRun r;
    if (!p.waitForFinished(timeoutMs)) {
        p.kill();
        p.waitForFinished();
        r.stderrText = "timed out";
        return r;
    }
    r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.stderrText = QString::fromUtf8(p.readAllStandardError());
    QFile f(reportPath);
    if (f.open(QIODevice::ReadOnly)) r.report = QJsonDocument::fromJson(f.readAll()).object();
    return r;
}

// A field of the report by its dotted path ("error.lateral_mm.rms"); NaN when absent.
inline double at(const QJsonObject& o, const QString& path) {
    QJsonValue v = o;
    for (const QString& key : path.split('.')) v = v.toObject().value(key);
    return v.toDouble(std::nan(""));
}

// The tracking figures of a run, one line in the test's log.
inline void logTrackFigures(const char* run, const QJsonObject& r) {
    qInfo(
        "%s: locked %.4f, lost %g, switches %g, lateral rms %.2f mm, standoff rms %.2f mm, yaw "
        "rms %.2f deg",
        run, at(r, "target.locked_fraction"), at(r, "target.lost_events"),
        at(r, "target.identity_switches"), at(r, "error.lateral_mm.rms"),
        at(r, "error.standoff_mm.rms"), at(r, "error.yaw_deg.rms"));
}

inline bool has(const QJsonObject& o, const QString& path) {
    QJsonValue v = o;
    for (const QString& key : path.split('.')) {
        if (!v.isObject() || !v.toObject().contains(key)) return false;
        v = v.toObject().value(key);
    }
    return true;
}

}  // namespace vgr::test
