#include "tools/campaign/CampaignOptions.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string_view>

namespace vgr::campaign {

namespace {

// A whole number in [lo, hi].
std::optional<long long> wholeNumber(const std::string& text, long long lo, long long hi) {
    if (text.empty()) return std::nullopt;
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(text.c_str(), &end, 10);
    if (errno != 0 || *end != '\0' || v < lo || v > hi) return std::nullopt;
    return v;
}

std::optional<double> realNumber(const std::string& text, double lo, double hi) {
    if (text.empty()) return std::nullopt;
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (*end != '\0' || !std::isfinite(v) || v < lo || v > hi) return std::nullopt;
    return v;
}

}  // namespace

const char* campaignUsage() {
    return "Usage: vgr-campaign --scenes N --seed S [--report FILE] [--out DIR] [--jobs J]\n"
           "                    [--duration S] [--first I] [--operator PATH]\n"
           "                    [--expected-failures FILE]\n"
           "Draws N valid scenes from seed S, runs each with vgr-operator --headless in lockstep\n"
           "(J at a time), judges the reports against the campaign's thresholds and prints a\n"
           "table and a summary. Every failing scene is written to DIR/failures/ with the command\n"
           "that reproduces it. Exit code 0 when every scene passes (or, with\n"
           "--expected-failures, when every scene passes or fails as the list says), 1 otherwise,\n"
           "2 for bad options.\n"
           "  --scenes N               scenes to draw, 1 to 100000 (default 20)\n"
           "  --seed S                 campaign seed, a whole number >= 0 (default 1)\n"
           "  --first I                index of the first scene (default 0)\n"
           "  --report FILE            JSON report of every scene\n"
           "  --out DIR                scene files, runs and failures (default campaign-out)\n"
           "  --jobs J                 runs at a time, 1 to 64 (default 2)\n"
           "  --duration S             simulated seconds of a tracking scene, 2 to 600 (default "
           "8)\n"
           "  --operator PATH          the vgr-operator to run (default: the one beside this)\n"
           "  --expected-failures FILE the scenes expected to fail, each with its criterion\n";
}

Result<CampaignOptions> parseCampaignOptions(int argc, char** argv) {
    using R = Result<CampaignOptions>;
    CampaignOptions o;
    bool haveScenes = false;
    for (int i = 1; i < argc; ++i) {
        const std::string_view arg = argv[i];
        if (arg == "--help" || arg == "-h") {
            o.help = true;
            continue;
        }
        const bool known = arg == "--scenes" || arg == "--seed" || arg == "--first" ||
                           arg == "--report" || arg == "--out" || arg == "--jobs" ||
                           arg == "--duration" || arg == "--operator" ||
                           arg == "--expected-failures";
        if (!known) return R::failure("unknown option '" + std::string(arg) + "' (see --help)");
        if (i + 1 >= argc) return R::failure(std::string(arg) + ": needs a value");
        const std::string value = argv[++i];
        if (arg == "--scenes") {
            const auto v = wholeNumber(value, 1, 100000);
            if (!v)
                return R::failure("--scenes: '" + value + "' is not a whole number in [1, 100000]");
            o.scenes = static_cast<int>(*v);
            haveScenes = true;
        } else if (arg == "--seed") {
            const auto v = wholeNumber(value, 0, 4000000000000000000LL);
            if (!v) return R::failure("--seed: '" + value + "' is not a whole number >= 0");
            o.seed = static_cast<std::uint64_t>(*v);
        } else if (arg == "--first") {
            const auto v = wholeNumber(value, 0, 1000000);
            if (!v)
                return R::failure("--first: '" + value + "' is not a whole number in [0, 1000000]");
            o.first = static_cast<int>(*v);
        } else if (arg == "--jobs") {
            const auto v = wholeNumber(value, 1, 64);
            if (!v) return R::failure("--jobs: '" + value + "' is not a whole number in [1, 64]");
            o.jobs = static_cast<int>(*v);
        } else if (arg == "--duration") {
            const auto v = realNumber(value, 2.0, 600.0);
            if (!v)
                return R::failure("--duration: '" + value +
                                  "' is not a number of seconds in [2, 600]");
            o.trackDurationS = *v;
        } else if (value.empty()) {
            return R::failure(std::string(arg) + ": needs a non-empty value");
        } else if (arg == "--report") {
            o.reportPath = value;
        } else if (arg == "--out") {
            o.outDir = value;
        } else if (arg == "--operator") {
            o.operatorPath = value;
        } else {
            o.expectedFailuresPath = value;
        }
    }
    if (!o.help && !haveScenes) return R::failure("--scenes N is required (see --help)");
    return o;
}

}  // namespace vgr::campaign
