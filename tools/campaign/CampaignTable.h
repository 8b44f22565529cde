#pragma once
// One scene's outcome in the campaign, and what the campaign prints and writes of them: a table
// row per scene (class, key parameters, the figures, pass or fail with the failed criterion), a
// summary (by failed criterion and by class), and the JSON report.

#include "tools/campaign/CampaignJudge.h"
#include "tools/campaign/ExpectedFailures.h"
#include "tools/campaign/ProcessPool.h"
#include "tools/campaign/SceneGenerator.h"
#include <nlohmann/json.hpp>

#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace vgr::campaign {

// How a scene's verdict stands against the expected-failure list (when one is given).
enum class Expectation {
    NotChecked,
    AsExpected,
    UnexpectedFailure,
    UnexpectedPass,
    OtherCriterion
};

struct SceneOutcome {
    CampaignScene scene;
    ProcessResult run;
    std::optional<nlohmann::json> report;
    Verdict verdict;
    std::string commandLine;  // reproduces the run (with the scene file written for it)
    Expectation expectation = Expectation::NotChecked;
    std::string expectedCriterion;
};

void checkExpectation(SceneOutcome& o, const ExpectedFailureList* list);
bool expectationMismatch(const SceneOutcome& o);

void printTableHeader(std::ostream& out);
void printTableRow(std::ostream& out, const SceneOutcome& o);
void printSummary(std::ostream& out, const std::vector<SceneOutcome>& outcomes, double wallS,
                  const ExpectedFailureList* list);
nlohmann::json campaignReport(const std::vector<SceneOutcome>& outcomes, std::uint64_t seed,
                              double wallS);

}  // namespace vgr::campaign
