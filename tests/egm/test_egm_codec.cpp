// The EGM wire format: the note's test vector byte for byte, round trips of both messages, and
// the decoder's checks on what a controller must send.

#include "drivers/egm/EgmMessages.h"
#include "drivers/egm/sim/MalformedReports.h"

#include <QtTest>

#include <array>
#include <cmath>
#include <limits>
#include <numbers>

using namespace vgr;
using namespace vgr::egm;

namespace {

std::vector<std::uint8_t> fromHex(const char* hex) {
    std::vector<std::uint8_t> out;
    for (const char* p = hex; p[0] && p[1]; p += 2)
        out.push_back(static_cast<std::uint8_t>(std::stoi(std::string(p, 2), nullptr, 16)));
    return out;
}

// EgmSensor {header {seqno 1, tm 0, mtype CORRECTION}, planned.cartesian {pos (500, 0, 800),
// orient (1, 0, 0, 0)}, speedRef.cartesians [10, 0, 0, 0, 0, 0]}, proto2, 137 bytes.
constexpr const char* kSensorVector =
    "0a06080110001803124512430a1b090000000000407f40110000000000000000190000000000008940122409000000"
    "000000f03f1100000000000000001900000000000000002100000000000000001a3812360900000000000024400900"
    "00000000000000090000000000000000090000000000000000090000000000000000090000000000000000";

RobotReport goodReport() {
    RobotReport r;
    r.seqno = 42;
    r.timeMs = 1234;
    r.feedback = poseFromXyzRpy(512.5, -40.0, 731.0, std::numbers::pi, 0.1, -0.3);
    r.feedbackClockS = 17.25;
    r.motors = MotorState::On;
    r.motion = MotionState::Running;
    r.program = ProgramState::Running;
    return r;
}

}  // namespace

class EgmCodecTest : public QObject {
    Q_OBJECT
  private slots:
    void sensorMessageMatchesTheNotesBytes() {
        SensorCorrection c;
        c.seqno = 1;
        c.timeMs = 0;
        c.target = Pose::Identity();
        c.target.translation() = Eigen::Vector3d(500.0, 0.0, 800.0);
        c.speed << 10.0, 0.0, 0.0, 0.0, 0.0, 0.0;
        std::array<std::uint8_t, kMaxDatagramBytes> buffer{};
        const std::size_t n = encodeSensorCorrection(c, buffer);
        const auto expected = fromHex(kSensorVector);
        QCOMPARE(expected.size(), std::size_t{137});
        QCOMPARE(n, expected.size());
        QVERIFY(std::equal(expected.begin(), expected.end(), buffer.begin()));
        // And it reads back as what was written.
        auto back = decodeSensorCorrection(expected);
        QVERIFY2(back.ok(), back.error().c_str());
        QCOMPARE(back->seqno, 1u);
        QVERIFY(back->target.translation().isApprox(Eigen::Vector3d(500.0, 0.0, 800.0)));
        QVERIFY(back->target.linear().isIdentity(1e-12));
        QCOMPARE(back->speed[0], 10.0);
    }

    void robotReportRoundTrips() {
        const RobotReport r = goodReport();
        std::array<std::uint8_t, kMaxDatagramBytes> buffer{};
        const std::size_t n = encodeRobotReport(r, buffer);
        QVERIFY(n > 0);
        auto back = decodeRobotReport({buffer.data(), n});
        QVERIFY2(back.ok(), back.error().c_str());
        QCOMPARE(back->seqno, 42u);
        QCOMPARE(back->timeMs, 1234u);
        QVERIFY(back->feedback.isApprox(r.feedback, 1e-12));
        QCOMPARE(*back->feedbackClockS, 17.25);
        QCOMPARE(back->motors, MotorState::On);
        QCOMPARE(back->motion, MotionState::Running);
        QCOMPARE(back->program, ProgramState::Running);
    }

    void angularSpeedIsDegreesOnTheWire() {
        SensorCorrection c;
        c.speed << 0.0, 0.0, 0.0, 0.0, 0.0, std::numbers::pi;  // rad/s
        std::array<std::uint8_t, kMaxDatagramBytes> buffer{};
        const std::size_t n = encodeSensorCorrection(c, buffer);
        // The last double of the message is wz: 180 degrees per second.
        double wz = 0.0;
        std::memcpy(&wz, buffer.data() + n - 8, 8);
        QCOMPARE(wz, 180.0);
    }

    void nonFiniteValuesNeverReachTheWire() {
        std::array<std::uint8_t, kMaxDatagramBytes> buffer{};
        SensorCorrection c;
        c.target.translation().x() = std::numeric_limits<double>::quiet_NaN();
        QCOMPARE(encodeSensorCorrection(c, buffer), std::size_t{0});
        c = SensorCorrection{};
        c.speed[4] = std::numeric_limits<double>::infinity();
        QCOMPARE(encodeSensorCorrection(c, buffer), std::size_t{0});
    }

    void everyMalformedVariantIsRefusedWithItsReason() {
        const auto variants = malformedRobotReports(goodReport());
        QVERIFY(variants.size() >= 15);
        for (const auto& v : variants) {
            auto decoded = decodeRobotReport(v.bytes);
            QVERIFY2(!decoded.ok(), v.what.c_str());
            QVERIFY2(decoded.error().rfind("EgmRobot: ", 0) == 0, decoded.error().c_str());
        }
    }

    void truncatedPrefixesDecodeOrFailButNeverCrash() {
        std::array<std::uint8_t, kMaxDatagramBytes> buffer{};
        const std::size_t n = encodeRobotReport(goodReport(), buffer);
        int accepted = 0;
        for (std::size_t k = 0; k < n; ++k) accepted += decodeRobotReport({buffer.data(), k}).ok();
        // A prefix can end between fields and still hold every required one only near the end
        // (the optional trailing states): most prefixes must be refused.
        QVERIFY2(accepted <= 3, qPrintable(QString("%1 prefixes accepted").arg(accepted)));
    }

    void oversizedInputIsRefused() {
        std::vector<std::uint8_t> big(kMaxDatagramBytes + 1, 0);
        auto decoded = decodeRobotReport(big);
        QVERIFY(!decoded.ok());
        QVERIFY(decoded.error().find("bytes") != std::string::npos);
    }
};

QTEST_APPLESS_MAIN(EgmCodecTest)
#include "test_egm_codec.moc"
