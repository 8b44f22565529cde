// The threaded runtime with a fake camera and a fake robot: selection by pixel starts tracking,
// the robot converges on the plate, Stop reaches the robot at once, and shutdown joins quickly;
// a calibration plan is visited pose by pose on the control thread, and Stop ends it mid-move;
// a frame replaced in the mailbox before the tracker took it is counted as lost, a capture the
// camera skipped is not; a finished frame is commanded at once, not at the next tick.
// Run under the tsan preset too (label "threads").

#include "core/control/PidGains.h"
#include "core/perception/TargetObservation.h"
#include "core/runtime/RealtimeRuntime.h"

#include <QtTest>

#include "tests/SanitizerScale.h"

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <numbers>
#include <thread>

using namespace vgr;
using namespace std::chrono_literals;

namespace {

const auto kEpoch = std::chrono::steady_clock::now();
double clockS() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - kEpoch).count();
}

// Follows commands exactly, like a perfect arm.
class FakeRobot {
  public:
    FakeRobot() { state_.toolInBase = poseFromXyzRpy(15, -10, 600, std::numbers::pi, 0, 0); }
    RobotState state() {
        std::lock_guard lock(mutex_);
        state_.timestampS = clockS();
        state_.mode = RobotMode::Idle;
        state_.enabled = true;
        state_.linkHealthy = true;
        return state_;
    }
    Status send(const RobotCommand& c) {
        std::lock_guard lock(mutex_);
        if (stopped_) return Status::failure("stopped");
        state_.toolInBase = c.targetToolInBase;
        ++commands_;
        return Status::success();
    }
    void stopNow() {
        std::lock_guard lock(mutex_);
        stopped_ = true;
        stopAt_ = clockS();
    }
    Pose pose() {
        std::lock_guard lock(mutex_);
        return state_.toolInBase;
    }
    int commands() {
        std::lock_guard lock(mutex_);
        return commands_;
    }
    bool stopped() {
        std::lock_guard lock(mutex_);
        return stopped_;
    }

  private:
    std::mutex mutex_;
    RobotState state_;
    bool stopped_ = false;
    double stopAt_ = 0.0;
    int commands_ = 0;
};

Intrinsics smallCamera() {
    Intrinsics in;
    in.width = 160;
    in.height = 120;
    in.fx = in.fy = 250.0;
    in.cx = 79.5;
    in.cy = 59.5;
    return in;
}

// A 110 mm plate at the base origin, seen from `camera`.
Frame render(const Pose& camera, const Intrinsics& in, std::uint64_t seq) {
    Frame f;
    f.sequence = seq;
    f.timestampS = clockS();
    f.cloud = cv::Mat(in.height, in.width, CV_32FC3, cv::Scalar(0, 0, 0));
    f.left = cv::Mat(in.height, in.width, CV_8UC1, cv::Scalar(90));
    for (int v = 0; v < in.height; ++v)
        for (int u = 0; u < in.width; ++u) {
            const Eigen::Vector3d ray((u - in.cx) / in.fx, (v - in.cy) / in.fy, 1.0);
            const Eigen::Vector3d d = camera.linear() * ray;
            const double s = -camera.translation().z() / d.z();
            const Eigen::Vector3d hit = camera.translation() + s * d;
            if (std::abs(hit.x()) <= 55 && std::abs(hit.y()) <= 45) {
                const Eigen::Vector3d p = s * ray;
                f.cloud.at<cv::Vec3f>(v, u) = cv::Vec3f(float(p.x()), float(p.y()), float(p.z()));
                f.left.at<uchar>(v, u) = 200;
            }
        }
    return f;
}

// The runtime on the fake robot, with a camera thread rendering the plate at 30 frames/s.
struct Rig {
    FakeRobot robot;
    Mailbox<Frame> frames;
    Intrinsics in = smallCamera();
    std::atomic<bool> quit{false};
    std::thread camera;
    std::unique_ptr<RealtimeRuntime> runtime;

    explicit Rig(double controlRateHz = 100.0) {
        camera = std::thread([this] {
            std::uint64_t seq = 0;
            while (!quit) {
                frames.publish(std::make_shared<const Frame>(render(robot.pose(), in, ++seq)));
                std::this_thread::sleep_for(33ms);
            }
        });
        RuntimeSettings settings;
        settings.gains = loadBuiltinGainProfile("default").value();
        settings.control.standoffMm = 600.0;
        settings.control.robotLatencyS = 0.0;
        settings.control.rateHz = controlRateHz;
        RobotPort port{clockS,
                       [this] { return robot.state(); },
                       [this](const RobotCommand& c) { return robot.send(c); },
                       [this] { robot.stopNow(); },
                       {},   // no enable: the fake robot is always enabled
                       {}};  // and reports no link
        runtime = std::make_unique<RealtimeRuntime>(frames, in, port, settings);
        runtime->start();
    }
    ~Rig() {
        runtime->shutdown();
        quit = true;
        camera.join();
    }
    // Image pixel of a point on the table (base frame, mm).
    cv::Point2i pixelOf(const Eigen::Vector3d& p) {
        const Eigen::Vector3d o = robot.pose().inverse() * p;
        return {int(in.cx + in.fx * o.x() / o.z()), int(in.cy + in.fy * o.y() / o.z())};
    }
};

}  // namespace

class TestRealtimeRuntime : public QObject {
    Q_OBJECT
  private slots:
    void selectTrackStopShutdown() {
        Rig rig;
        RealtimeRuntime& runtime = *rig.runtime;
        std::this_thread::sleep_for(150ms);

        // The plate is at the image position of the base origin.
        runtime.selectTarget(rig.pixelOf(Eigen::Vector3d::Zero()));
        bool tracking = false;
        for (int i = 0; i < 100 && !tracking; ++i) {
            std::this_thread::sleep_for(20ms);
            tracking = runtime.snapshot()->mode == OperatorMode::Tracking;
        }
        QVERIFY2(tracking, runtime.snapshot()->statusText.c_str());
        // It converges over the plate's centre.
        double lateral = 1e9;
        for (int i = 0; i < 150 && lateral > 2.0; ++i) {
            std::this_thread::sleep_for(20ms);
            lateral = rig.robot.pose().translation().head<2>().norm();
        }
        QVERIFY2(lateral < 2.0, qPrintable(QString("lateral %1 mm").arg(lateral)));
        auto snap = runtime.snapshot();
        QVERIFY(snap->frame);
        QVERIFY(snap->observation);
        QVERIFY(snap->stats.controlRateHz > 50.0);

        // Stop reaches the robot from the caller's thread, at once.
        runtime.stop();
        QVERIFY(rig.robot.stopped());
        const int commandsAtStop = rig.robot.commands();
        std::this_thread::sleep_for(100ms);
        QCOMPARE(rig.robot.commands(), commandsAtStop);  // nothing after the stop

        const auto t0 = std::chrono::steady_clock::now();
        runtime.shutdown();  // the rig's own shutdown then finds nothing left to join
        QVERIFY(std::chrono::steady_clock::now() - t0 < 500ms);
    }

    // Start pressed right after the second contour pick, before the tracker thread has measured
    // the points: the contour starts once they have depth, instead of refusing the operator.
    void contourStartBeforeThePathIsMeasuredWaits() {
        Rig rig;
        std::this_thread::sleep_for(150ms);
        ContourPoints points;
        points.startPx = rig.pixelOf({-35.0, 0.0, 0.0});
        points.endPx = rig.pixelOf({35.0, 0.0, 0.0});
        points.hasEnd = true;
        rig.runtime->setContourPoints(points);
        rig.runtime->startContour();
        bool running = false;
        for (int i = 0; i < 100 && !running; ++i) {
            std::this_thread::sleep_for(20ms);
            const OperatorMode m = rig.runtime->snapshot()->mode;
            QVERIFY2(m != OperatorMode::Fault, rig.runtime->snapshot()->statusText.c_str());
            running = m == OperatorMode::ContourApproach || m == OperatorMode::ContourRunning;
        }
        QVERIFY2(running, rig.runtime->snapshot()->statusText.c_str());
        rig.runtime->stop();
        QVERIFY(rig.robot.stopped());
    }

    // Start pressed on a pick the tracker cannot use (both points on one pixel): the operator
    // reads the tracker's reason and nothing moves.
    void contourStartOnAnUnusablePickSaysTheTrackersReason() {
        Rig rig;
        std::this_thread::sleep_for(150ms);
        const Eigen::Vector3d before = rig.robot.pose().translation();
        ContourPoints points;
        points.startPx = points.endPx = rig.pixelOf({0.0, 0.0, 0.0});
        points.hasEnd = true;
        rig.runtime->setContourPoints(points);
        rig.runtime->startContour();
        std::string status;
        for (int i = 0; i < 100 && status.find("5 mm") == std::string::npos; ++i) {
            std::this_thread::sleep_for(20ms);
            status = rig.runtime->snapshot()->statusText;
        }
        QCOMPARE(status, std::string("contour: start and end are less than 5 mm apart"));
        QVERIFY(rig.runtime->snapshot()->mode == OperatorMode::Idle);
        QVERIFY((rig.robot.pose().translation() - before).norm() < 1e-6);
    }

    // Start with no contour picked says what is missing and moves nothing.
    void contourStartWithoutPointsSaysWhy() {
        Rig rig;
        std::this_thread::sleep_for(100ms);
        const Eigen::Vector3d before = rig.robot.pose().translation();
        rig.runtime->startContour();
        std::string status;
        for (int i = 0; i < 50 && status.find("pick a start") == std::string::npos; ++i) {
            std::this_thread::sleep_for(20ms);
            status = rig.runtime->snapshot()->statusText;
        }
        QVERIFY2(status.find("pick a start and an end point") != std::string::npos, status.c_str());
        QVERIFY((rig.robot.pose().translation() - before).norm() < 1e-6);
    }

    // The tracker is held inside its first frame while the camera delivers two more. In a
    // mailbox that keeps one, the second is replaced by the third before the tracker comes
    // back, so the runtime lost one; a camera's mailbox (FrameMailbox) keeps a few, and the
    // tracker catches up on both. The third is numbered as if the camera had skipped two
    // captures: those are the camera's, not the runtime's.
    void aFrameReplacedBeforeTheTrackerTookItIsLost_data() {
        QTest::addColumn<int>("kept");
        QTest::addColumn<int>("processed");
        QTest::newRow("one kept") << 1 << 2;
        QTest::newRow("five kept, as a camera's") << 5 << 3;  // drivers/Camera.h, kKeptFrames
    }
    void aFrameReplacedBeforeTheTrackerTookItIsLost() {
        QFETCH(int, kept);
        QFETCH(int, processed);
        FakeRobot robot;
        Mailbox<Frame> frames(static_cast<std::size_t>(kept));
        const Intrinsics in = smallCamera();
        RuntimeSettings settings;
        settings.gains = loadBuiltinGainProfile("default").value();
        RobotPort port{clockS,
                       [&] { return robot.state(); },
                       [&](const RobotCommand& c) { return robot.send(c); },
                       [&] { robot.stopNow(); },
                       {},
                       {}};
        RealtimeRuntime runtime(frames, in, port, settings);
        std::atomic<int> entered{0};
        std::atomic<bool> release{false};
        runtime.setAfterFrameHook([&](const TrackingResult&) {
            if (entered.fetch_add(1) == 0)
                while (!release) std::this_thread::sleep_for(1ms);
        });
        runtime.start();
        auto waitFor = [&](int n) {
            for (int i = 0; i < 500 && entered < n; ++i) std::this_thread::sleep_for(2ms);
            return entered >= n;
        };
        const Pose camera = robot.pose();
        frames.publish(std::make_shared<const Frame>(render(camera, in, 1)));
        QVERIFY(waitFor(1));
        frames.publish(std::make_shared<const Frame>(render(camera, in, 2)));
        frames.publish(std::make_shared<const Frame>(render(camera, in, 5)));
        release = true;
        QVERIFY(waitFor(processed));
        std::this_thread::sleep_for(50ms);  // nothing newer comes: the tracker stays there
        runtime.shutdown();

        const RuntimeMeasurements& m = runtime.measurements();
        QCOMPARE(m.framesProcessed, std::uint64_t(processed));
        QCOMPARE(m.framesCaptured(), std::uint64_t(5));
        QCOMPARE(m.framesDelivered(), std::uint64_t(3));
        QCOMPARE(m.framesLost(), std::uint64_t(3 - processed));
        if (processed == 3) {
            QVERIFY(m.lossEvents.empty());
            return;
        }
        // The loss is recorded with its cause: the frame before it held the tracker (for the
        // 2 ms waits and the three publishes, at least) while the taken frame had just come.
        QCOMPARE(m.lossEvents.size(), std::size_t(1));
        const FrameLossEvent& loss = m.lossEvents.front();
        QCOMPARE(loss.frames, std::uint64_t(1));
        QVERIFY2(loss.previousFrameMs > 1.0, qPrintable(QString::number(loss.previousFrameMs)));
        QVERIFY(loss.idleBeforeTakeMs >= 0.0 && loss.idleBeforeTakeMs < loss.previousFrameMs);
        QVERIFY(loss.takenFrameWaitedMs < loss.previousFrameMs);
    }

    // A finished frame starts a tick at once: at a 10 Hz control rate a frame's first command
    // would otherwise wait for the next tick, 50 ms on average; with the frame tick it goes out
    // within the tracker's and the control thread's wake-ups and one tick (well under 1 ms on
    // an idle machine; the bounds leave room for a loaded one and for the sanitizers).
    void aFinishedFrameIsCommandedWithoutWaitingForTheNextTick() {
        const double startS = clockS();
        Rig rig(10.0);
        std::this_thread::sleep_for(150ms);
        rig.runtime->selectTarget(rig.pixelOf(Eigen::Vector3d::Zero()));
        bool tracking = false;
        for (int i = 0; i < 100 && !tracking; ++i) {
            std::this_thread::sleep_for(20ms);
            tracking = rig.runtime->snapshot()->mode == OperatorMode::Tracking;
        }
        QVERIFY2(tracking, rig.runtime->snapshot()->statusText.c_str());
        // 1.5 s of frames, times the sanitizer's factor: a sanitized camera thread renders
        // fewer than its 30 frames/s, and every frame it gives must still be commanded.
        std::this_thread::sleep_for(1500ms * test::realTimeScale());
        // The status bar's control rate is the schedule's, not the schedule's and the frames'.
        const double shownHz = rig.runtime->snapshot()->stats.controlRateHz;
        rig.runtime->shutdown();
        QVERIFY2(shownHz > 7.0 && shownHz < 12.0, qPrintable(QString("shown %1 Hz").arg(shownHz)));
        const double ranS = clockS() - startS;

        const RuntimeMeasurements& m = rig.runtime->measurements();
        const LatencyHistogram& pipeline = m.deliveredToCommandMs;
        qInfo(
            "%llu ticks, %llu on a frame; delivered to command p50 %.2f ms, max %.2f ms (%llu); "
            "processed to command p50 %.2f ms; perception p50 %.2f ms",
            static_cast<unsigned long long>(m.controlTicks),
            static_cast<unsigned long long>(m.frameTicks), pipeline.percentileMs(0.5),
            pipeline.maxMs(), static_cast<unsigned long long>(pipeline.count()),
            m.processedToCommandMs.percentileMs(0.5), m.perceptionMs.percentileMs(0.5));
        QVERIFY(pipeline.count() >= 30);  // 30 frames/s for 1.5 s, each commanded
        QVERIFY(m.frameTicks >= 30);
        QVERIFY2(pipeline.percentileMs(0.5) < 15.0, "the frame waited for a scheduled tick");
        QVERIFY(m.processedToCommandMs.percentileMs(0.5) < 10.0);
        // The scheduled ticks kept their 10 Hz grid beside the frame ticks.
        QVERIFY(static_cast<double>(m.controlTicks - m.frameTicks) <= 10.0 * ranS + 1.0);
        QVERIFY(m.tickLatenessMs.count() == m.controlTicks - m.frameTicks);
    }

    // Calibration motion: the control thread moves to each pose, waits there for the sample,
    // goes on when told; Stop ends it mid-move, at once.
    void calibrationMovesVisitPosesAndStop() {
        Rig rig;
        std::this_thread::sleep_for(100ms);
        const Pose start = rig.robot.pose();
        auto plan = std::make_shared<calib::HandEyePosePlan>();
        for (const Eigen::Vector3d& step :
             {Eigen::Vector3d(20, 0, 0), Eigen::Vector3d(20, 40, 0)}) {
            calib::PlannedPose p;
            p.flangeInBase = start;
            p.flangeInBase.translation() += step;
            p.moveDurationS = 0.3;
            plan->poses.push_back(p);
        }
        plan->returnDurationS = 0.3;
        rig.runtime->startCalibrationMoves(plan);
        auto ready = [&] {
            for (int i = 0; i < 200; ++i) {
                std::this_thread::sleep_for(10ms);
                if (rig.runtime->snapshot()->calibration.readyForSample()) return true;
            }
            return false;
        };
        QVERIFY2(ready(), rig.runtime->snapshot()->statusText.c_str());
        auto snap = rig.runtime->snapshot();
        QCOMPARE(snap->mode, OperatorMode::Calibrating);
        QCOMPARE(snap->calibration.poseIndex, std::size_t(0));
        QVERIFY(snap->calibration.planId > 0);
        QVERIFY(
            (rig.robot.pose().translation() - plan->poses[0].flangeInBase.translation()).norm() <
            0.1);

        rig.runtime->calibrationSampleTaken();
        bool moving = false;
        for (int i = 0; i < 100 && !moving; ++i) {
            std::this_thread::sleep_for(10ms);
            const auto s = rig.runtime->snapshot();
            moving = s->calibration.poseIndex == 1 &&
                     s->calibration.phase == calib::HandEyeSequence::Phase::Moving;
        }
        QVERIFY(moving);
        QCOMPARE(rig.runtime->snapshot()->calibration.samplesTaken, std::size_t(1));
        std::this_thread::sleep_for(150ms);  // mid-move
        rig.runtime->stop();
        QVERIFY(rig.robot.stopped());
        const int commandsAtStop = rig.robot.commands();
        bool stopped = false;
        for (int i = 0; i < 50 && !stopped; ++i) {
            std::this_thread::sleep_for(10ms);
            const auto s = rig.runtime->snapshot();
            stopped = s->mode == OperatorMode::Idle &&
                      s->calibration.phase == calib::HandEyeSequence::Phase::Stopped;
        }
        QVERIFY(stopped);
        std::this_thread::sleep_for(100ms);
        QCOMPARE(rig.robot.commands(), commandsAtStop);  // nothing after the stop
    }
};

QTEST_GUILESS_MAIN(TestRealtimeRuntime)
#include "test_core_realtime_runtime.moc"
