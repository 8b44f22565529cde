// Fuzz check of the command line: the input is the argument list, one argument per line.

#include "app/CommandLine.h"

#include <QCoreApplication>
#include <QStringList>

#include "FuzzTargets.h"
#include "FuzzVerdicts.h"

namespace vgr::fuzz {

std::string checkCommandLine(const std::uint8_t* data, std::size_t size) {
    // QCommandLineParser names the application from QCoreApplication, as main() has one.
    static int argc = 1;
    static char name[] = "vgr-operator";
    static char* argv[] = {name, nullptr};
    static QCoreApplication* application =
        QCoreApplication::instance() ? nullptr : new QCoreApplication(argc, argv);
    (void)application;

    QStringList arguments{QStringLiteral("vgr-operator")};
    const QString text =
        QString::fromUtf8(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    for (const QString& line : text.split(u'\n')) arguments << line;
    const app::ParseOutcome outcome = app::parseCommandLine(arguments);
    if (!outcome.options) {
        if (outcome.exitCode != 0 && outcome.message.empty())
            return "refused the command line without a message";
        return {};
    }
    const app::AppOptions& o = *outcome.options;
    if (!(o.durationS > 0.0 && std::isfinite(o.durationS)))
        return "accepted a duration that is not positive";
    for (const std::optional<double>* v :
         {&o.targetSpeedMmS, &o.stepAmplitude, &o.standoffMm, &o.quitAfterS})
        if (*v && !std::isfinite(**v)) return "accepted a non-finite number";
    return {};
}

}  // namespace vgr::fuzz
