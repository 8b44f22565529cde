#pragma once
// A stand-in for the running cell: serves a synthetic frame (grey table, brighter plate) with
// its organized cloud, and records every operator action, so the widgets can be tested
// without workers or drivers.

#include "core/runtime/OperatorSession.h"

#include <memory>
#include <mutex>
#include <vector>

namespace vgr::test {

struct SyntheticPlate {
    double tableDepthMm = 800.0;
    double plateDepthMm = 700.0;
    double plateSizeMm = 110.0;
    double plateCentreXMm = 0.0;  // camera frame
    double plateCentreYMm = 0.0;
};

// Grey image and organized cloud of a flat table with a square plate, seen straight down.
std::shared_ptr<Frame> makePlateFrame(const Intrinsics& k, const SyntheticPlate& plate,
                                      std::uint64_t sequence);
// A completed step run of a second-order response with the given id and overshoot shape.
std::shared_ptr<StepRun> makeStepRun(int id, Axis axis, double amplitude, double dampingRatio);

class FakeOperatorSession : public OperatorSession {
  public:
    FakeOperatorSession();

    std::shared_ptr<const SessionSnapshot> snapshot() const override;
    void selectTarget(cv::Point2i pixel) override;
    void startTracking() override { ++startTrackingCalls; }
    void setContourPoints(const ContourPoints& points) override { contourCalls.push_back(points); }
    void startContour() override { ++startContourCalls; }
    void startStepTest(Axis axis, double amplitude, double durationS) override;
    void startAutotune(Axis axis) override { autotuneAxes.push_back(axis); }
    void startCalibrationMoves(std::shared_ptr<const calib::HandEyePosePlan> plan) override {
        calibrationPlans.push_back(std::move(plan));
    }
    void calibrationSampleTaken() override { ++calibrationSamplesTaken; }
    SafetyLimits safetyLimits() const override { return {}; }
    void stop() override { ++stopCalls; }
    GainProfile gains() const override { return gains_; }
    void setGains(const GainProfile& profile) override {
        gains_ = profile;
        ++setGainsCalls;
    }

    // Publishes a new snapshot (as the workers would).
    void publish(std::shared_ptr<const SessionSnapshot> snapshot);
    SessionSnapshot current() const;

    std::vector<cv::Point2i> selections;
    std::vector<ContourPoints> contourCalls;
    std::vector<Axis> autotuneAxes;
    struct StepRequest {
        Axis axis;
        double amplitude;
        double durationS;
    };
    std::vector<StepRequest> stepRequests;
    int startTrackingCalls = 0;
    int startContourCalls = 0;
    int stopCalls = 0;
    std::vector<std::shared_ptr<const calib::HandEyePosePlan>> calibrationPlans;
    int calibrationSamplesTaken = 0;
    int setGainsCalls = 0;

  private:
    mutable std::mutex mutex_;
    std::shared_ptr<const SessionSnapshot> snapshot_;
    GainProfile gains_;
};

}  // namespace vgr::test
