#pragma once
// The simulated cell as the calibration dialogs see it, in lockstep: the test advances the
// cell's clock (advance), and each control period the control stage ticks, as the runtime's
// control thread would, and a snapshot is published. Operator actions apply at once (the test
// is the only thread). Rendering only while asked (renderFrames), as in the lockstep
// calibration test, keeps the runs short.

#include "core/runtime/ControlStage.h"
#include "core/runtime/OperatorSession.h"
#include "drivers/sim/SimCell.h"

#include <memory>

namespace vgr::test {

class LockstepSimSession : public OperatorSession {
  public:
    LockstepSimSession(const sim::Scene& scene, std::uint64_t seed);
    ~LockstepSimSession() override;

    // Moves the clock on by `seconds` in control periods; returns the frames delivered.
    std::size_t advance(double seconds);
    void renderFrames(bool on);
    double now() const { return now_; }
    sim::SimCell& cell() { return *cell_; }
    const ControlStage& control() const { return control_; }
    int stopCalls = 0;

    std::shared_ptr<const SessionSnapshot> snapshot() const override { return snapshot_; }
    void selectTarget(cv::Point2i) override {}
    void startTracking() override {}
    void setContourPoints(const ContourPoints&) override {}
    void startContour() override {}
    void startStepTest(Axis, double, double) override {}
    void startAutotune(Axis) override {}
    void startCalibrationMoves(std::shared_ptr<const calib::HandEyePosePlan> plan) override;
    void calibrationSampleTaken() override;
    SafetyLimits safetyLimits() const override { return limits_; }
    void stop() override;
    GainProfile gains() const override { return {}; }
    void setGains(const GainProfile&) override {}

  private:
    void publish();

    std::unique_ptr<sim::SimCell> cell_;
    std::shared_ptr<Robot> robot_;
    std::shared_ptr<Camera> camera_;
    SafetyLimits limits_;
    PoseHistory poses_;
    ControlStage control_;
    std::shared_ptr<const Frame> newestFrame_;
    std::shared_ptr<const SessionSnapshot> snapshot_;
    double now_ = 0.0;
    bool rendering_ = false;
};

}  // namespace vgr::test
