#include "FakeOperatorSession.h"

#include <cmath>

namespace vgr::test {

std::shared_ptr<Frame> makePlateFrame(const Intrinsics& k, const SyntheticPlate& plate,
                                      std::uint64_t sequence) {
    auto frame = std::make_shared<Frame>();
    frame->sequence = sequence;
    frame->timestampS = 0.033 * static_cast<double>(sequence);
    frame->left = cv::Mat(k.height, k.width, CV_8UC1, cv::Scalar(90));
    frame->cloud = cv::Mat(k.height, k.width, CV_32FC3, cv::Scalar(0, 0, 0));
    const double half = plate.plateSizeMm / 2.0;
    for (int v = 0; v < k.height; ++v) {
        for (int u = 0; u < k.width; ++u) {
            const double rx = (u - k.cx) / k.fx;
            const double ry = (v - k.cy) / k.fy;
            const double px = rx * plate.plateDepthMm;
            const double py = ry * plate.plateDepthMm;
            const bool onPlate = std::abs(px - plate.plateCentreXMm) <= half &&
                                 std::abs(py - plate.plateCentreYMm) <= half;
            const double z = onPlate ? plate.plateDepthMm : plate.tableDepthMm;
            // A faint texture, so the image is not a flat fill in the screenshots.
            const int texture = ((u / 8 + v / 8) % 2) * 10;
            frame->left.at<uchar>(v, u) = static_cast<uchar>((onPlate ? 190 : 80) + texture);
            frame->cloud.at<cv::Vec3f>(v, u) = cv::Vec3f(float(rx * z), float(ry * z), float(z));
        }
    }
    return frame;
}

std::shared_ptr<StepRun> makeStepRun(int id, Axis axis, double amplitude, double zeta) {
    auto run = std::make_shared<StepRun>();
    run->id = id;
    run->axis = axis;
    run->amplitude = amplitude;
    run->durationS = 12.0;
    run->complete = true;
    const double wn = 1.5;
    const double wd = wn * std::sqrt(1.0 - zeta * zeta);
    for (int i = 0; i <= 1200; ++i) {
        const double t = i * 0.01;
        const double y =
            1.0 - std::exp(-zeta * wn * t) *
                      (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t));
        run->samples.push_back({t, amplitude, amplitude * y});
    }
    run->metrics = computeStepMetrics(run->samples, 0.0, amplitude);
    return run;
}

FakeOperatorSession::FakeOperatorSession() {
    auto s = std::make_shared<SessionSnapshot>();
    s->intrinsics = Intrinsics{};
    s->frame = makePlateFrame(s->intrinsics, SyntheticPlate{}, 1);
    s->stats = LoopStats{30.0, 8.5, 100.0, 0.35, 42.0};
    s->robot.mode = RobotMode::Idle;
    s->robot.linkHealthy = true;
    s->statusText = "ready";
    snapshot_ = s;
    gains_.name = "fake";
    for (auto& g : gains_.axes) {
        g.kp = 0.2;
        g.ki = 0.001;
        g.kd = 0.11;
    }
}

std::shared_ptr<const SessionSnapshot> FakeOperatorSession::snapshot() const {
    std::lock_guard lock(mutex_);
    return snapshot_;
}

SessionSnapshot FakeOperatorSession::current() const { return *snapshot(); }

void FakeOperatorSession::publish(std::shared_ptr<const SessionSnapshot> snapshot) {
    std::lock_guard lock(mutex_);
    snapshot_ = std::move(snapshot);
}

void FakeOperatorSession::selectTarget(cv::Point2i pixel) { selections.push_back(pixel); }

void FakeOperatorSession::startStepTest(Axis axis, double amplitude, double durationS) {
    stepRequests.push_back({axis, amplitude, durationS});
}

}  // namespace vgr::test
