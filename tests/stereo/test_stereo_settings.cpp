// The matcher settings: OpenCV's documented defaults, the checks OpenCV would otherwise fail on
// (or misread), and the strict JSON form a cell file uses, read back to the same settings.

#include "core/common/JsonReader.h"
#include "core/stereo/StereoMatcherSettingsJson.h"

#include <QtTest>

using namespace vgr;
using namespace vgr::stereo;

namespace {

// Reads `text` as a cell file's "stereo_matcher" block would be: unknown keys refused.
std::pair<StereoMatcherSettings, std::vector<std::string>> read(const std::string& text) {
    JsonProblems problems("cell.json");
    StereoMatcherSettings s;
    const auto doc = nlohmann::json::parse(text);
    if (JsonReader::expectObject(doc, "stereo_matcher", problems)) {
        JsonReader r(doc, "stereo_matcher", problems);
        readMatcherSettings(r, s);
        r.rejectUnknownKeys();
    }
    return {s, problems.messages()};
}

}  // namespace

class StereoSettingsTest : public QObject {
    Q_OBJECT
  private slots:
    void defaultsFollowOpenCvsDocumentation() {
        const StereoMatcherSettings s;
        QVERIFY(s.algorithm == MatcherAlgorithm::Sgbm);
        QCOMPARE(s.numDisparities, 128);
        QCOMPARE(s.blockSize, 5);
        QCOMPARE(s.effectiveP1(), 8 * 5 * 5);   // P1 = 8 * cn * blockSize^2, grey: cn = 1
        QCOMPARE(s.effectiveP2(), 32 * 5 * 5);  // P2 = 32 * cn * blockSize^2
        QVERIFY(validate(s).ok());
        StereoMatcherSettings given = s;
        given.p1 = 300;
        given.p2 = 1200;
        QCOMPARE(given.effectiveP1(), 300);
        QCOMPARE(given.effectiveP2(), 1200);
    }

    void whatOpenCvWouldRejectIsNamed() {
        StereoMatcherSettings s;
        s.blockSize = 4;
        QCOMPARE(QString::fromStdString(validate(s).message()),
                 QString("blockSize: must be odd and positive (got 4)"));
        s = {};
        s.algorithm = MatcherAlgorithm::Bm;
        s.blockSize = 3;
        QVERIFY(validate(s).message().find("StereoBM takes an odd block of 5 to 255") !=
                std::string::npos);
        s = {};
        s.p1 = 900;  // above the default P2 (800)
        QCOMPARE(QString::fromStdString(validate(s).message()),
                 QString("P2: must be greater than P1 (900) (got 800)"));
        s = {};
        s.preFilterCap = 64;
        QVERIFY(!validate(s).ok());
    }

    void jsonReadsEveryKnobAndWritesItBack() {
        const auto [s, problems] = read(R"({"algorithm": "3way", "numDisparities": 96,
            "minDisparity": 32, "blockSize": 7, "P1": 400, "P2": 1600, "uniquenessRatio": 12,
            "textureThreshold": 20, "speckleWindowSize": 150, "speckleRange": 1,
            "disp12MaxDiff": -1, "preFilterCap": 63})");
        QVERIFY2(problems.empty(), problems.empty() ? "" : problems.front().c_str());
        QVERIFY(s.algorithm == MatcherAlgorithm::Sgbm3Way);
        QCOMPARE(s.numDisparities, 96);
        QCOMPARE(s.minDisparity, 32);
        QCOMPARE(s.blockSize, 7);
        QCOMPARE(s.p1, 400);
        QCOMPARE(s.p2, 1600);
        QCOMPARE(s.uniquenessRatio, 12);
        QCOMPARE(s.textureThreshold, 20);
        QCOMPARE(s.speckleWindowSize, 150);
        QCOMPARE(s.speckleRange, 1);
        QCOMPARE(s.disp12MaxDiff, -1);
        QCOMPARE(s.preFilterCap, 63);
        const auto [back, again] = read(matcherSettingsJson(s).dump());
        QVERIFY(again.empty());
        QVERIFY(back == s);
        // Absent keys keep the defaults.
        const auto [empty, none] = read("{}");
        QVERIFY(none.empty());
        QVERIFY(empty == StereoMatcherSettings{});
    }

    void everyProblemIsReportedWithItsPath() {
        const auto [s, problems] = read(R"({"algorithm": "census", "numDisparities": 100,
            "blockSize": "five", "P1": 2000, "speckle": 3})");
        for (const auto& p : problems) std::printf("%s\n", p.c_str());
        const auto has = [&](const std::string& line) {
            return std::find(problems.begin(), problems.end(), line) != problems.end();
        };
        QVERIFY(
            has("cell.json: stereo_matcher.algorithm: unknown value 'census' (expected one "
                "of: sgbm, hh, 3way, bm)"));
        QVERIFY(
            has("cell.json: stereo_matcher.numDisparities: out of range: must be a positive "
                "multiple of 16 (got 100)"));
        QVERIFY(std::any_of(problems.begin(), problems.end(), [](const std::string& p) {
            return p.rfind("cell.json: stereo_matcher.blockSize: wrong type", 0) == 0;
        }));
        QVERIFY(
            has("cell.json: stereo_matcher.P2: out of range: must be greater than P1 (2000) "
                "(got 800)"));
        QVERIFY(std::any_of(problems.begin(), problems.end(), [](const std::string& p) {
            return p.rfind("cell.json: stereo_matcher.speckle: unknown key", 0) == 0;
        }));
        QCOMPARE(problems.size(), std::size_t(5));
    }
};

QTEST_APPLESS_MAIN(StereoSettingsTest)
#include "test_stereo_settings.moc"
