// Gain profiles as data: the built-in ones, per-sample conversion, round trip, clear errors.
#include "core/control/PidGains.h"

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <filesystem>

using namespace vgr;

class TestGainProfiles : public QObject {
    Q_OBJECT
  private slots:
    void axisNames() {
        QCOMPARE(axisFromName("pitch").value(), Axis::Pitch);
        QCOMPARE(axisFromName("YAW").value(), Axis::Yaw);
        QVERIFY(!axisFromName("w").has_value());
        QVERIFY(!axisFromName("").has_value());
    }

    void builtinProfilesLoad() {
        const auto names = builtinGainProfileNames();
        QVERIFY(std::find(names.begin(), names.end(), "default") != names.end());
        QVERIFY(std::find(names.begin(), names.end(), "paper") != names.end());
        for (const std::string& n : names) {
            const auto p = loadGainProfile(n);
            QVERIFY2(p.ok(), p.error().c_str());
            QCOMPARE(p->name, n);
            QVERIFY(p->axes[0].kp > 0.0);
        }
    }

    void paperProfileHoldsThePapersNumbersPerSample() {
        const auto p = loadBuiltinGainProfile("paper");
        QVERIFY2(p.ok(), p.error().c_str());
        QVERIFY(p->sampledAtRate);
        const double f = p->rateHz;
        for (Axis a : kAllAxes) {
            QVERIFY(std::abs(p.value()[a].kp - 0.2 * f) < 1e-12);
            QVERIFY(std::abs(p.value()[a].ki - 0.001 * f * f) < 1e-12);
            QVERIFY(std::abs(p.value()[a].kd - 0.11) < 1e-12);
        }
    }

    void roundTripThroughAFile() {
        auto p = loadBuiltinGainProfile("default");
        QVERIFY(p.ok());
        GainProfile edited = p.value();
        edited.name = "edited";
        edited[Axis::Yaw].kp = 1.234;
        edited[Axis::Z].setpointWeight = 0.75;
        const std::string path =
            (std::filesystem::temp_directory_path() / "vgr-test-gains.json").string();
        QVERIFY(saveGainProfileFile(edited, path).ok());
        QVERIFY(!std::filesystem::exists(path + ".tmp"));
        const auto back = loadGainProfile(path);
        QVERIFY2(back.ok(), back.error().c_str());
        QCOMPARE(back->name, std::string("edited"));
        QCOMPARE(back->rateHz, edited.rateHz);
        for (Axis a : kAllAxes) {
            QCOMPARE(back.value()[a].kp, edited[a].kp);
            QCOMPARE(back.value()[a].ki, edited[a].ki);
            QCOMPARE(back.value()[a].kd, edited[a].kd);
            QCOMPARE(back.value()[a].setpointWeight, edited[a].setpointWeight);
            QCOMPARE(back.value()[a].outputLimit, edited[a].outputLimit);
        }
        std::filesystem::remove(path);
    }

    void errorsSayWhatAndWhere() {
        const auto check = [](const std::string& json, const std::string& expected) {
            const auto r = parseGainProfile(json, "cell.json");
            QVERIFY(!r.ok());
            QVERIFY2(r.error().find(expected) != std::string::npos, r.error().c_str());
            QVERIFY2(r.error().find("cell.json") != std::string::npos, r.error().c_str());
        };
        const std::string axis = R"({"kp":1})";
        const std::string five = R"("x":)" + axis + R"(,"y":)" + axis + R"(,"z":)" + axis +
                                 R"(,"roll":)" + axis + R"(,"pitch":)" + axis;
        check(R"({"axes":{)" + five + "}}", "cell.json: axes.yaw: missing required field");
        check(R"({"axes":{)" + five + R"(,"yaw":{"kp":-1}}})",
              "cell.json: axes.yaw.kp: out of range: -1 must be >= 0");
        check(R"({"axes":{)" + five + R"(,"yaw":{"kP":1}}})",
              "cell.json: axes.yaw.kP: unknown key");
        check(R"({"axes":{)" + five + R"(,"yaw":{"kp":"fast"}}})",
              "cell.json: axes.yaw.kp: wrong type: expected a number, got a string");
        check(R"({"axes":{)" + five + R"(,"yaw":)" + axis + R"(,"w":{}}})",
              "cell.json: axes.w: unknown key");
        check(R"({"rateHz":0,"axes":{}})",
              "cell.json: rateHz: out of range: 0 must be in (0, 10000]");
        check(R"({"gainUnit":"perFrame","axes":{}})",
              "cell.json: gainUnit: unknown value 'perFrame'");
        check(R"({"axes":{}, "gain": 1})", "cell.json: gain: unknown key");
        check("{\"axes\": {\n  \"x\": }", "line 2");
        // Every problem at once, one line each, not only the first.
        const auto all =
            parseGainProfile(R"({"rateHz":-1,"axes":{"x":{"kp":"a","kd":-2}}})", "g.json");
        QVERIFY(!all.ok());
        for (const char* line :
             {"g.json: rateHz: out of range", "g.json: axes.x.kp: wrong type",
              "g.json: axes.x.kd: out of range", "g.json: axes.y: missing required field",
              "g.json: axes.yaw: missing required field"})
            QVERIFY2(all.error().find(line) != std::string::npos, all.error().c_str());
        QCOMPARE(std::count(all.error().begin(), all.error().end(), '\n'), 7L);
        QVERIFY(!loadGainProfile("/nonexistent/gains.json").ok());
        QVERIFY(
            loadGainProfile("/nonexistent/gains.json").error().find("/nonexistent/gains.json") !=
            std::string::npos);
    }
};

QTEST_GUILESS_MAIN(TestGainProfiles)
#include "test_control_gain_profiles.moc"
