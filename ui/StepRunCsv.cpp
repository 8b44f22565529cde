#include "ui/StepRunCsv.h"

#include <QSaveFile>

#include <numbers>

namespace vgr::ui {

double displayScale(Axis axis) { return isLinear(axis) ? 1.0 : 180.0 / std::numbers::pi; }
QString displayUnit(Axis axis) {
    return isLinear(axis) ? QStringLiteral("mm") : QStringLiteral("deg");
}

QString stepRunToCsv(const StepRun& run) {
    const double k = displayScale(run.axis);
    const QString u = displayUnit(run.axis);
    QString out = QStringLiteral("time_s,setpoint_%1,measured_%1,error_%1\n").arg(u);
    out.reserve(out.size() + static_cast<qsizetype>(run.samples.size()) * 40);
    for (const ResponseSample& s : run.samples) {
        out += QStringLiteral("%1,%2,%3,%4\n")
                   .arg(s.timeS, 0, 'f', 4)
                   .arg(s.setpoint * k, 0, 'f', 4)
                   .arg(s.measured * k, 0, 'f', 4)
                   .arg((s.setpoint - s.measured) * k, 0, 'f', 4);
    }
    return out;
}

Status writeStepRunCsv(const StepRun& run, const QString& path) {
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Text))
        return Status::failure("cannot write " + path.toStdString() + ": " +
                               file.errorString().toStdString());
    const QByteArray bytes = stepRunToCsv(run).toUtf8();
    if (file.write(bytes) != bytes.size() || !file.commit())
        return Status::failure("writing " + path.toStdString() +
                               " failed: " + file.errorString().toStdString());
    return Status::success();
}

}  // namespace vgr::ui
