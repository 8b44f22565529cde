#include "tools/campaign/CampaignJudge.h"

#include <cstdio>
#include <optional>
#include <sstream>

namespace vgr::campaign {

namespace {

using nlohmann::json;

// The limits.
constexpr double kMinLockedFraction = 0.99;
constexpr double kSlowTargetMmS = 100.0;
constexpr double kLateralSlowMm = 3.0;
constexpr double kLateralFastMm = 10.0;
constexpr double kStandoffMm = 2.0;
constexpr double kTiltDeg = 1.5;
constexpr double kYawDeg = 2.0;
constexpr double kContourStandoffMm = 3.0;
constexpr double kContourTiltDeg = 3.0;

// A figure of the report by its dotted path; nothing when absent.
std::optional<double> figure(const json& report, const std::string& path) {
    const json* node = &report;
    std::stringstream keys(path);
    std::string key;
    while (std::getline(keys, key, '.')) {
        if (!node->is_object() || !node->contains(key)) return std::nullopt;
        node = &(*node)[key];
    }
    if (node->is_boolean()) return node->get<bool>() ? 1.0 : 0.0;
    if (!node->is_number()) return std::nullopt;
    return node->get<double>();
}

class Checks {
  public:
    explicit Checks(const json& report, Verdict& v) : report_(report), v_(v) {}
    void atMost(const std::string& name, const std::string& path, double limit) {
        add(name, path, limit, true);
    }
    void atLeast(const std::string& name, const std::string& path, double limit) {
        add(name, path, limit, false);
    }

  private:
    void add(const std::string& name, const std::string& path, double limit, bool atMostLimit) {
        Criterion c{name, 0.0, limit, atMostLimit, true, true};
        if (const auto value = figure(report_, path)) {
            c.measured = *value;
            c.passed = atMostLimit ? c.measured <= limit : c.measured >= limit;
        } else {
            c.present = false;
            c.passed = false;
        }
        v_.passed = v_.passed && c.passed;
        v_.criteria.push_back(c);
    }
    const json& report_;
    Verdict& v_;
};

}  // namespace

std::string Verdict::failedSummary() const {
    std::string out;
    for (const Criterion& c : criteria) {
        if (c.passed) continue;
        if (!out.empty()) out += "; ";
        char buf[160];
        if (!c.present)
            std::snprintf(buf, sizeof buf, "%s absent", c.name.c_str());
        else
            std::snprintf(buf, sizeof buf, "%s %.3g %s %.3g", c.name.c_str(), c.measured,
                          c.atMost ? ">" : "<", c.limit);
        out += buf;
    }
    return out;
}

std::vector<std::string> Verdict::failedNames() const {
    std::vector<std::string> names;
    for (const Criterion& c : criteria)
        if (!c.passed) names.push_back(c.name);
    return names;
}

Verdict judge(const JudgeInput& in) {
    Verdict v;
    // The run must finish as asked (exit 0): tracked the whole duration, or reached the
    // contour's end. A run without a report fails on that alone.
    v.criteria.push_back(
        {"exit_code", static_cast<double>(in.exitCode), 0.0, true, in.exitCode == 0, true});
    v.passed = in.exitCode == 0;
    if (in.report == nullptr) {
        v.criteria.push_back({"report", 0.0, 0.0, true, false, false});
        v.passed = false;
        return v;
    }
    const json& r = *in.report;
    Checks check(r, v);
    if (in.contour) {
        check.atLeast("reached_end", "path.reached_end", 1.0);
        check.atMost("standoff_rms_mm", "error.standoff_mm.rms", kContourStandoffMm);
        check.atMost("tilt_rms_deg", "error.tilt_deg.rms", kContourTiltDeg);
        return v;
    }
    check.atMost("identity_switches", "target.identity_switches", 0.0);
    v.fullyHidden = figure(r, "target.true_visibility.full_hides").value_or(0.0) > 0.0;
    if (v.fullyHidden) {
        check.atMost("not_reacquired", "target.true_visibility.not_reacquired", 0.0);
        return v;
    }
    check.atLeast("locked_fraction", "target.locked_fraction", kMinLockedFraction);
    check.atMost("lateral_rms_mm", "error.lateral_mm.rms",
                 in.peakSpeedMmS <= kSlowTargetMmS ? kLateralSlowMm : kLateralFastMm);
    check.atMost("standoff_rms_mm", "error.standoff_mm.rms", kStandoffMm);
    check.atMost("tilt_rms_deg", "error.tilt_deg.rms", kTiltDeg);
    // A disc's outline has no axis: the report has no yaw error for it, and none is asked.
    if (r.contains("error") && r["error"].contains("yaw_deg"))
        check.atMost("yaw_rms_deg", "error.yaw_deg.rms", kYawDeg);
    return v;
}

}  // namespace vgr::campaign
