#include "tools/campaign/CampaignTable.h"

#include <cstdio>
#include <map>

namespace vgr::campaign {

namespace {

using nlohmann::json;

std::optional<double> at(const std::optional<json>& report, const std::vector<const char*>& path) {
    if (!report) return std::nullopt;
    const json* node = &*report;
    for (const char* key : path) {
        if (!node->is_object() || !node->contains(key)) return std::nullopt;
        node = &(*node)[key];
    }
    if (node->is_boolean()) return node->get<bool>() ? 1.0 : 0.0;
    if (!node->is_number()) return std::nullopt;
    return node->get<double>();
}

std::string cell(const std::optional<double>& v, const char* format = "%.2f") {
    if (!v) return "-";
    char buf[32];
    std::snprintf(buf, sizeof buf, format, *v);
    return buf;
}

double parameter(const CampaignScene& s, const std::string& key) {
    for (const auto& p : s.parameters)
        if (p.key == key) return p.value;
    return 0.0;
}

std::string keyParameters(const CampaignScene& s) {
    char buf[160];
    if (s.contour) {
        std::snprintf(buf, sizeof buf, "path %.0f mm, dir %.0f, tilt %.0f, z %.0f",
                      parameter(s, "path_mm"), parameter(s, "direction_deg"),
                      parameter(s, "tilt_deg"), s.standoffMm);
    } else {
        std::snprintf(buf, sizeof buf,
                      "%.0f mm/s %.0f deg/s tilt %.0f, %.0f mm, n %.0f, occ %.0f, z %.0f",
                      s.peakSpeedMmS, parameter(s, "yaw_rate_deg_s"), parameter(s, "tilt_deg"),
                      parameter(s, "size_mm"), parameter(s, "twins"), parameter(s, "occluders"),
                      s.standoffMm);
    }
    std::string text = buf;
    std::snprintf(buf, sizeof buf, " | %.0fpx f%.0f %.0ffps %.0fms n%.2f", parameter(s, "width_px"),
                  parameter(s, "focal_px"), parameter(s, "fps"), parameter(s, "latency_ms"),
                  parameter(s, "noise_px"));
    return text + buf;
}

const char* expectationText(Expectation e) {
    switch (e) {
        case Expectation::NotChecked:
            return "";
        case Expectation::AsExpected:
            return "";
        case Expectation::UnexpectedFailure:
            return "  << UNEXPECTED FAILURE";
        case Expectation::UnexpectedPass:
            return "  << UNEXPECTED PASS (remove it from the list)";
        case Expectation::OtherCriterion:
            return "  << FAILS ON ANOTHER CRITERION THAN LISTED";
    }
    return "";
}

}  // namespace

void checkExpectation(SceneOutcome& o, const ExpectedFailureList* list) {
    if (list == nullptr) return;
    const auto it = list->find(o.scene.id);
    const bool listed = it != list->end();
    if (listed) o.expectedCriterion = it->second.criterion;
    if (o.verdict.passed) {
        o.expectation = listed ? Expectation::UnexpectedPass : Expectation::AsExpected;
        return;
    }
    if (!listed) {
        o.expectation = Expectation::UnexpectedFailure;
        return;
    }
    bool same = false;
    for (const auto& name : o.verdict.failedNames()) same = same || name == it->second.criterion;
    o.expectation = same ? Expectation::AsExpected : Expectation::OtherCriterion;
}

bool expectationMismatch(const SceneOutcome& o) {
    return o.expectation == Expectation::UnexpectedFailure ||
           o.expectation == Expectation::UnexpectedPass ||
           o.expectation == Expectation::OtherCriterion;
}

void printTableHeader(std::ostream& out) {
    out << "id          class                              parameters (peak speed, peak yaw rate, "
           "tilt, size, "
           "identical objects, occluders, standoff | camera)\n"
           "            lateral standoff tilt  yaw   locked switch hides  verdict\n";
}

void printTableRow(std::ostream& out, const SceneOutcome& o) {
    char head[128];
    std::snprintf(head, sizeof head, "%-11s %-34s ", o.scene.id.c_str(),
                  o.scene.sceneClass.c_str());
    out << head << keyParameters(o.scene) << "\n";
    const auto& r = o.report;
    char figures[200];
    if (o.scene.contour) {
        std::snprintf(figures, sizeof figures, "            %7s %8s %5s %5s %6s %6s %5s  ", "-",
                      cell(at(r, {"error", "standoff_mm", "rms"})).c_str(),
                      cell(at(r, {"error", "tilt_deg", "rms"})).c_str(), "-",
                      at(r, {"path", "reached_end"}).value_or(0.0) > 0.0 ? "end" : "short", "-",
                      "-");
    } else {
        std::snprintf(figures, sizeof figures, "            %7s %8s %5s %5s %6s %6s %5s  ",
                      cell(at(r, {"error", "lateral_mm", "rms"})).c_str(),
                      cell(at(r, {"error", "standoff_mm", "rms"})).c_str(),
                      cell(at(r, {"error", "tilt_deg", "rms"})).c_str(),
                      cell(at(r, {"error", "yaw_deg", "rms"})).c_str(),
                      cell(at(r, {"target", "locked_fraction"}), "%.3f").c_str(),
                      cell(at(r, {"target", "identity_switches"}), "%.0f").c_str(),
                      cell(at(r, {"target", "true_visibility", "full_hides"}), "%.0f").c_str());
    }
    out << figures << (o.verdict.passed ? "pass" : "FAIL " + o.verdict.failedSummary());
    if (!o.run.problem.empty()) out << " (" << o.run.problem << ")";
    out << expectationText(o.expectation) << "\n";
}

void printSummary(std::ostream& out, const std::vector<SceneOutcome>& outcomes, double wallS,
                  const ExpectedFailureList* list) {
    int passed = 0, hidden = 0, contours = 0, mismatches = 0;
    std::map<std::string, int> byCriterion, failedByClass, byClass;
    for (const auto& o : outcomes) {
        if (o.verdict.passed) ++passed;
        if (o.verdict.fullyHidden) ++hidden;
        if (o.scene.contour) ++contours;
        if (expectationMismatch(o)) ++mismatches;
        // The class without its extras, then with: "loop/rect" and "loop/rect/twins".
        ++byClass[o.scene.sceneClass];
        if (o.verdict.passed) continue;
        ++failedByClass[o.scene.sceneClass];
        for (const auto& name : o.verdict.failedNames()) ++byCriterion[name];
    }
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "\n%zu scenes (%d contour, %d with the target hidden in full): %d passed, %zu "
                  "failed; %.0f s wall\n",
                  outcomes.size(), contours, hidden, passed, outcomes.size() - passed, wallS);
    out << buf;
    if (!byCriterion.empty()) {
        out << "failed criteria (a scene may fail several):\n";
        for (const auto& [name, n] : byCriterion) out << "  " << name << ": " << n << "\n";
        out << "failing classes (failed / run):\n";
        for (const auto& [name, n] : failedByClass)
            out << "  " << name << ": " << n << " / " << byClass[name] << "\n";
    }
    if (list != nullptr) {
        out << (mismatches == 0 ? "every scene as the expected-failure list says\n"
                                : std::to_string(mismatches) +
                                      " scene(s) not as the expected-failure list says\n");
    }
}

json campaignReport(const std::vector<SceneOutcome>& outcomes, std::uint64_t seed, double wallS) {
    json scenes = json::array();
    int passed = 0;
    for (const auto& o : outcomes) {
        json criteria = json::array();
        for (const auto& c : o.verdict.criteria) {
            json j{
                {"name", c.name}, {"limit", c.limit}, {"at_most", c.atMost}, {"passed", c.passed}};
            if (c.present) j["measured"] = c.measured;
            criteria.push_back(j);
        }
        json params = json::object();
        for (const auto& p : o.scene.parameters) params[p.key] = p.value;
        json s{{"id", o.scene.id},
               {"class", o.scene.sceneClass},
               {"mode", o.scene.contour ? "contour" : "track"},
               {"parameters", params},
               {"peak_speed_mm_s", o.scene.peakSpeedMmS},
               {"duration_s", o.scene.durationS},
               {"passed", o.verdict.passed},
               {"judged_on_reacquisition", o.verdict.fullyHidden},
               {"criteria", criteria},
               {"exit_code", o.run.exitCode},
               {"wall_s", o.run.wallS},
               {"command", o.commandLine}};
        if (!o.verdict.passed) s["failed"] = o.verdict.failedSummary();
        if (!o.run.problem.empty()) s["problem"] = o.run.problem;
        if (!o.expectedCriterion.empty()) s["expected_failure"] = o.expectedCriterion;
        if (o.report) s["report"] = *o.report;
        scenes.push_back(s);
        if (o.verdict.passed) ++passed;
    }
    return json{{"seed", seed},     {"scenes", outcomes.size()},
                {"passed", passed}, {"failed", static_cast<int>(outcomes.size()) - passed},
                {"wall_s", wallS},  {"results", scenes}};
}

}  // namespace vgr::campaign
