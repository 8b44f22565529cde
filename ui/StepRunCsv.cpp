#include "ui/StepRunCsv.h"

#include "core/common/AtomicFile.h"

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

// Not QSaveFile: Qt 6.4's takes a short write (a full disk) for a complete one.
Status writeStepRunCsv(const StepRun& run, const QString& path) {
    return writeFileAtomically(path.toStdString(), stepRunToCsv(run).toStdString());
}

}  // namespace vgr::ui
