// The campaign's verdicts: the thresholds applied to a report (lateral 3 mm up to
// 100 mm/s and 10 mm beyond, locked 99 %, no yaw asked of a disc, full hides judged on
// re-acquisition only, contours on reaching the end), and the expected-failure list held in both
// directions: a listed scene that passes, or fails on another criterion, is a mismatch as much
// as an unlisted scene that fails.

#include <QTemporaryDir>
#include <QtTest>

#include "tools/campaign/CampaignTable.h"

#include <fstream>

using namespace vgr::campaign;
using nlohmann::json;

namespace {

json trackingReport(double lateralMm, double yawDeg = 0.5) {
    return json{{"target",
                 {{"identity_switches", 0},
                  {"locked_fraction", 1.0},
                  {"true_visibility", {{"full_hides", 0}, {"not_reacquired", 0}}}}},
                {"error",
                 {{"lateral_mm", {{"rms", lateralMm}}},
                  {"standoff_mm", {{"rms", 0.5}}},
                  {"tilt_deg", {{"rms", 0.5}}},
                  {"yaw_deg", {{"rms", yawDeg}}}}}};
}

Verdict judged(const json& report, double speedMmS, int exitCode = 0, bool contour = false) {
    return judge(JudgeInput{&report, exitCode, contour, speedMmS});
}

}  // namespace

class CampaignJudgeTest : public QObject {
    Q_OBJECT
  private slots:
    void lateralBoundDependsOnTheTargetSpeed() {
        QVERIFY(judged(trackingReport(2.9), 100.0).passed);
        QVERIFY(!judged(trackingReport(3.1), 100.0).passed);
        QVERIFY(judged(trackingReport(9.9), 100.1).passed);
        const Verdict fast = judged(trackingReport(10.1), 300.0);
        QVERIFY(!fast.passed);
        QCOMPARE(fast.failedNames(), std::vector<std::string>{"lateral_rms_mm"});
        QCOMPARE(fast.failedSummary(), std::string("lateral_rms_mm 10.1 > 10"));
    }

    void aDiscIsNotAskedForYawButAnAbsentFigureFails() {
        json disc = trackingReport(1.0);
        disc["error"].erase("yaw_deg");
        QVERIFY(judged(disc, 50.0).passed);
        json noLateral = trackingReport(1.0);
        noLateral["error"].erase("lateral_mm");
        const Verdict v = judged(noLateral, 50.0);
        QVERIFY(!v.passed);
        QCOMPARE(v.failedSummary(), std::string("lateral_rms_mm absent"));
    }

    void aFullHideIsJudgedOnReacquisitionOnly() {
        json hidden = trackingReport(50.0, 30.0);
        hidden["target"]["locked_fraction"] = 0.6;
        hidden["target"]["true_visibility"]["full_hides"] = 2;
        const Verdict found = judged(hidden, 200.0);
        QVERIFY(found.fullyHidden);
        QVERIFY(found.passed);
        hidden["target"]["true_visibility"]["not_reacquired"] = 1;
        QCOMPARE(judged(hidden, 200.0).failedNames(), std::vector<std::string>{"not_reacquired"});
        // A run that stopped fails on its exit code, hidden or not.
        QVERIFY(!judged(trackingReport(1.0), 50.0, 1).passed);
        QVERIFY(!judge(JudgeInput{nullptr, 0, false, 0.0}).passed);
    }

    void aContourMustReachItsEnd() {
        json c{{"path", {{"reached_end", true}}},
               {"error", {{"standoff_mm", {{"rms", 2.9}}}, {"tilt_deg", {{"rms", 2.9}}}}}};
        QVERIFY(judged(c, 0.0, 0, true).passed);
        c["path"]["reached_end"] = false;
        QCOMPARE(judged(c, 0.0, 0, true).failedNames(), std::vector<std::string>{"reached_end"});
    }

    void theExpectedFailureListIsHeldBothWays() {
        QTemporaryDir dir;
        const std::string path = dir.filePath("expected.txt").toStdString();
        std::ofstream(path) << "# id criterion measured note\n\n"
                               "s1-000  lateral_rms_mm  4.2  loop/rect\n"
                               "s1-001  yaw_rms_deg     3.0\n";
        const auto list = readExpectedFailures(path);
        QVERIFY2(list.ok(), list.ok() ? "" : list.error().c_str());
        QCOMPARE(list->size(), std::size_t(2));
        QCOMPARE(list->at("s1-000").note, std::string("4.2  loop/rect"));

        const auto outcome = [&](const std::string& id, double lateralMm) {
            SceneOutcome o;
            o.scene.id = id;
            const json report = trackingReport(lateralMm);
            o.verdict = judged(report, 50.0);
            checkExpectation(o, &list.value());
            return o;
        };
        QCOMPARE(outcome("s1-000", 4.2).expectation, Expectation::AsExpected);
        QCOMPARE(outcome("s1-000", 1.0).expectation, Expectation::UnexpectedPass);
        QCOMPARE(outcome("s1-001", 4.2).expectation, Expectation::OtherCriterion);
        QCOMPARE(outcome("s1-002", 4.2).expectation, Expectation::UnexpectedFailure);
        QCOMPARE(outcome("s1-002", 1.0).expectation, Expectation::AsExpected);
        QVERIFY(expectationMismatch(outcome("s1-000", 1.0)));
        QVERIFY(!expectationMismatch(outcome("s1-000", 4.2)));

        std::ofstream(path) << "s1-000\n";
        const auto bad = readExpectedFailures(path);
        QVERIFY(!bad.ok());
        QVERIFY2(
            bad.error().find("expected.txt:1: a scene id needs a criterion") != std::string::npos,
            bad.error().c_str());
    }
};

QTEST_APPLESS_MAIN(CampaignJudgeTest)
#include "test_campaign_judge.moc"
