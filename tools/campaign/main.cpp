// vgr-campaign: the randomized scene campaign (see CampaignOptions.cpp for the command line and
// README.md, "The randomized scene campaign").

#include "core/common/AtomicFile.h"
#include "drivers/sim/Scene.h"

#include "tools/campaign/CampaignOptions.h"
#include "tools/campaign/CampaignTable.h"
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace {

namespace fs = std::filesystem;
using namespace vgr::campaign;
using nlohmann::json;

// Exit codes: every scene as required, some not, bad input.
constexpr int kExitPassed = 0;
constexpr int kExitFailed = 1;
constexpr int kExitBadInput = 2;

std::string defaultOperatorPath() {
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    return ec ? std::string("vgr-operator") : (self.parent_path() / "vgr-operator").string();
}

// The headless run of a scene file, as a user would type it.
std::vector<std::string> runArguments(const std::string& operatorPath, const CampaignScene& s,
                                      const std::string& scenePath, const std::string& reportPath) {
    std::vector<std::string> a{operatorPath, "--headless", "--scenario", scenePath};
    if (s.contour) a.insert(a.end(), {"--mode", "contour"});
    char duration[32], standoff[32];
    std::snprintf(duration, sizeof duration, "%.2f", s.durationS);
    std::snprintf(standoff, sizeof standoff, "%.1f", s.standoffMm);
    a.insert(a.end(), {"--duration", duration, "--standoff", standoff, "--seed",
                       std::to_string(s.runSeed), "--report", reportPath});
    return a;
}

std::string joined(const std::vector<std::string>& args) {
    std::string out;
    for (const std::string& a : args) out += (out.empty() ? "" : " ") + a;
    return out;
}

bool writeText(const fs::path& path, const std::string& text) {
    std::ofstream out(path);
    out << text;
    return static_cast<bool>(out);
}

std::optional<json> readReport(const fs::path& path) {
    std::ifstream in(path);
    if (!in) return std::nullopt;
    json j = json::parse(in, nullptr, false);
    if (j.is_discarded()) return std::nullopt;
    return j;
}

}  // namespace

int main(int argc, char** argv) {
    const auto parsed = parseCampaignOptions(argc, argv);
    if (!parsed) {
        std::cerr << "vgr-campaign: " << parsed.error() << "\n";
        return kExitBadInput;
    }
    const CampaignOptions& options = parsed.value();
    if (options.help) {
        std::cout << campaignUsage();
        return kExitPassed;
    }
    const std::string operatorPath =
        options.operatorPath.empty() ? defaultOperatorPath() : options.operatorPath;
    if (access(operatorPath.c_str(), X_OK) != 0) {
        std::cerr << "vgr-campaign: --operator: '" << operatorPath << "' is not an executable\n";
        return kExitBadInput;
    }
    std::optional<ExpectedFailureList> expected;
    if (!options.expectedFailuresPath.empty()) {
        auto list = readExpectedFailures(options.expectedFailuresPath);
        if (!list) {
            std::cerr << "vgr-campaign: --expected-failures: " << list.error() << "\n";
            return kExitBadInput;
        }
        expected = list.value();
    }
    const fs::path out = options.outDir;
    std::error_code ec;
    for (const char* sub : {"scenes", "runs", "failures"}) fs::create_directories(out / sub, ec);
    if (ec) {
        std::cerr << "vgr-campaign: --out: cannot create '" << out.string() << "': " << ec.message()
                  << "\n";
        return kExitBadInput;
    }

    // Draw every scene first; each must be one the simulator's parser accepts.
    GeneratorSettings settings;
    settings.trackDurationS = options.trackDurationS;
    std::vector<SceneOutcome> outcomes;
    std::vector<ProcessJob> jobs;
    for (int i = 0; i < options.scenes; ++i) {
        SceneOutcome o;
        o.scene = generateScene(options.seed, options.first + i, settings);
        const std::string text = o.scene.scene.dump(2) + "\n";
        const fs::path scenePath = out / "scenes" / (o.scene.id + ".json");
        if (const auto check = vgr::sim::parseScene(text, scenePath.string()); !check) {
            std::cerr << "vgr-campaign: the generator drew a scene the parser refuses:\n"
                      << check.error() << "\n";
            return kExitFailed;
        }
        if (!writeText(scenePath, text)) {
            std::cerr << "vgr-campaign: cannot write " << scenePath.string() << "\n";
            return kExitBadInput;
        }
        const fs::path reportPath = out / "runs" / (o.scene.id + ".json");
        fs::remove(reportPath, ec);
        ProcessJob job;
        job.argv = runArguments(operatorPath, o.scene, scenePath.string(), reportPath.string());
        job.stdoutPath = (out / "runs" / (o.scene.id + ".stdout")).string();
        job.stderrPath = (out / "runs" / (o.scene.id + ".stderr")).string();
        // Lockstep runs slower than real time on a loaded machine (a contour over the car at
        // 800x600 and 60 fps took 547 s of wall for 14 simulated seconds at a load of 13 on two
        // cores): a bound that only stops a run that hangs.
        job.timeoutS = 300.0 + 100.0 * o.scene.durationS;
        outcomes.push_back(std::move(o));
        jobs.push_back(std::move(job));
    }

    std::cout << "vgr-campaign: " << options.scenes << " scenes, seed " << options.seed << ", "
              << options.jobs << " at a time, " << operatorPath << "\n";
    printTableHeader(std::cout);
    const auto started = std::chrono::steady_clock::now();
    runProcesses(jobs, options.jobs, [&](std::size_t index, const ProcessResult& result) {
        SceneOutcome& o = outcomes[index];
        o.run = result;
        o.report = readReport(out / "runs" / (o.scene.id + ".json"));
        o.verdict = judge(JudgeInput{o.report ? &*o.report : nullptr, result.exitCode,
                                     o.scene.contour, o.scene.peakSpeedMmS});
        // A failing scene is written out with the command that reproduces it.
        const fs::path failedScene = out / "failures" / (o.scene.id + ".json");
        o.commandLine = joined(
            runArguments(operatorPath, o.scene, failedScene.string(), o.scene.id + "-report.json"));
        if (!o.verdict.passed) {
            fs::copy_file(out / "scenes" / (o.scene.id + ".json"), failedScene,
                          fs::copy_options::overwrite_existing, ec);
            writeText(out / "failures" / (o.scene.id + ".sh"),
                      "#!/bin/sh\n# " + o.scene.id + " (" + o.scene.sceneClass +
                          "): " + o.verdict.failedSummary() + "\n" + o.commandLine + "\n");
        }
        checkExpectation(o, expected ? &*expected : nullptr);
        printTableRow(std::cout, o);
        std::cout.flush();
    });
    const double wallS =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

    const ExpectedFailureList* list = expected ? &*expected : nullptr;
    printSummary(std::cout, outcomes, wallS, list);
    if (list != nullptr) {
        // A listed scene that the campaign did not draw cannot be checked: the list is stale.
        for (const auto& [id, failure] : *list) {
            bool drawn = false;
            for (const auto& o : outcomes) drawn = drawn || o.scene.id == id;
            if (!drawn) {
                std::cout << "expected failure " << id << " (" << failure.criterion
                          << ") is not among the scenes drawn: the list is stale\n";
                return kExitFailed;
            }
        }
    }
    if (!options.reportPath.empty()) {
        const json report = campaignReport(outcomes, options.seed, wallS);
        if (const vgr::Status s =
                vgr::writeFileAtomically(options.reportPath, report.dump(2) + "\n");
            !s) {
            std::cerr << "vgr-campaign: " << s.message() << "\n";
            return kExitFailed;
        }
    }
    bool ok = true;
    for (const auto& o : outcomes)
        ok = ok && (list != nullptr ? !expectationMismatch(o) : o.verdict.passed);
    return ok ? kExitPassed : kExitFailed;
}
