#include "core/runtime/ControlStage.h"

#include <algorithm>
#include <cmath>

namespace vgr {

namespace {

bool rotational(Axis a) { return !isLinear(a); }

// Age of a time stamp. Clocks read on different threads can put a fresh stamp a little in the
// future; that is fresh. A stamp far in the future is broken data: infinitely old.
double ageOf(double nowS, double stampS) {
    const double age = nowS - stampS;
    if (!std::isfinite(age)) return 1e9;
    if (age < 0.0) return age > -0.05 ? 0.0 : 1e9;
    return age;
}

}  // namespace

double trackingCentreXMm(const Intrinsics& camera, double standoffMm, double radiusMm) {
    if (!(standoffMm > 0.0) || !(camera.fx > 0.0) || !(radiusMm > 0.0)) return 0.0;
    // The target's left edge, cx + f (x - r) / z, at or right of the band's edge, f B / z.
    const double needed = camera.baselineMm + radiusMm - camera.cx * standoffMm / camera.fx;
    return std::clamp(needed, 0.0, 0.5 * camera.baselineMm);
}

ControlStage::ControlStage(const GainProfile& gains, const SafetyLimits& limits,
                           const ControlSettings& settings, const PoseHistory& cameraPoses)
    : settings_(settings),
      cameraPoses_(cameraPoses),
      servo_(gains, settings.servo),
      limiter_(limits),
      watchdog_(limits),
      lossPolicy_(limits),
      predictionFollowMaxS_(limits.predictionFollowMaxS) {}

Vector6d ControlStage::defaultSetpoints() const {
    Vector6d s = Vector6d::Zero();
    const bool contour =
        mode_ == OperatorMode::ContourApproach || mode_ == OperatorMode::ContourRunning;
    s[0] = contour ? 0.0 : trackingCentreXMm_;
    s[2] = contour ? settings_.contourStandoffMm : settings_.standoffMm;
    return s;
}

void ControlStage::begin(OperatorMode mode, const RobotState& robot, double nowS,
                         const char* status) {
    endCalibration();  // before the limiter is cleared: ending one engages its stop
    mode_ = mode;
    status_ = status;
    modeStartS_ = nowS;
    lastTickS_ = nowS;
    approachGoodSinceS_ = -1.0;
    contourEndSinceS_ = -1.0;
    // A tracked target's offset at the pick is the proportional term's to remove; a step test's
    // or a contour's response is the loop's own (AxisController::setSwitchOnToProportional).
    servo_.setSwitchOnToProportional(mode == OperatorMode::Tracking);
    servo_.reset();
    servo_.setSetpoints(defaultSetpoints());
    // Bumpless: the limiter continues from where the robot is and how it moves.
    limiter_.clearStop();
    limiter_.reset(robot.toolInBase, robot.toolVelocity);
    watchdog_.reset();
    holds_ = HoldSummary{};
    lossPolicy_.reset();
    following_ = false;
    step_.reset();
    autotuner_.reset();
}

void ControlStage::startTracking(const RobotState& robot, double nowS) {
    begin(OperatorMode::Tracking, robot, nowS, "tracking");
}

void ControlStage::startContour(const ContourPath& path, const RobotState& robot, double nowS) {
    begin(OperatorMode::ContourApproach, robot, nowS, "contour: moving over the start point");
    contour_.start(path, settings_.contourSpeedMmS);
}

void ControlStage::startStepTest(Axis axis, double amplitude, double durationS,
                                 const RobotState& robot, double nowS) {
    begin(OperatorMode::StepTest, robot, nowS, "step test: settling before the step");
    step_.emplace(axis, amplitude, durationS, settings_.rateHz);
    ++stepRunId_;
    stepSnapshot_.reset();
}

void ControlStage::startAutotune(Axis axis, const RobotState& robot, double nowS) {
    begin(OperatorMode::AutoTune, robot, nowS, "auto-tune: settling before the relay");
    RelayAutotuneConfig config;
    const PidGains& current = servo_.gains()[axis];
    config.outputLimit = current.outputLimit;
    config.rateLimit = current.rateLimit;
    if (rotational(axis)) {
        config.relayAmplitude = 0.15;  // rad/s
        config.hysteresis = 0.004;     // rad
        config.maxExcursion = 0.35;
    }
    autotuner_.emplace(config);
    autotuneAxis_ = axis;
    autotuneStartS_ = nowS + settings_.stepSettleS;
    autotuneSnapshot_.reset();
}

void ControlStage::startCalibrationMoves(std::shared_ptr<const calib::HandEyePosePlan> plan,
                                         const RobotState& robot, double nowS) {
    begin(OperatorMode::Calibrating, robot, nowS, "calibration: moving to the first pose");
    calibrationPlan_ = std::move(plan);
    calibration_.emplace(*calibrationPlan_, robot.toolInBase);
    calibration_->start(nowS, robot, limiter_);
    calibrationMotion_.planId += 1;
    calibrationMotion_.samplesTaken = 0;
    noteCalibrationPhase(nowS);
}

void ControlStage::calibrationSampleTaken(double nowS) {
    if (mode_ != OperatorMode::Calibrating || !calibration_) return;
    calibration_->sampleTaken(nowS);
    noteCalibrationPhase(nowS);
}

void ControlStage::noteCalibrationPhase(double nowS) {
    if (!calibration_) return;
    const auto phase = calibration_->phase();
    const bool nowReady = phase == calib::HandEyeSequence::Phase::ReadyForSample;
    if (nowReady && !calibrationMotion_.readyForSample()) calibrationMotion_.readySinceS = nowS;
    if (!nowReady) calibrationMotion_.readySinceS = -1.0;
    calibrationMotion_.phase = phase;
    calibrationMotion_.poseIndex = calibration_->poseIndex();
    calibrationMotion_.samplesTaken = calibration_->samplesTaken();
}

// Ends a calibration motion (another mode, a stop or a fault); the plan stays readable.
void ControlStage::endCalibration() {
    if (!calibration_) return;
    if (calibration_->phase() != calib::HandEyeSequence::Phase::Done) calibration_->stop(limiter_);
    noteCalibrationPhase(lastTickS_);
    calibration_.reset();
}

ControlOutput ControlStage::tickCalibration(double nowS, const RobotState& robot) {
    // The sequence holds on a stale robot state; one that stays stale stops, as in every mode.
    if (ageOf(nowS, robot.timestampS) > watchdog_.limits().robotStateStopAgeS)
        return stopNow(OperatorMode::Fault, "stopped: no fresh robot state");
    lastTickS_ = nowS;
    ControlOutput out;
    out.command = calibration_->tick(nowS, robot, limiter_);
    noteCalibrationPhase(nowS);
    if (calibration_->phase() == calib::HandEyeSequence::Phase::Done) {
        mode_ = OperatorMode::Idle;
        status_ = "calibration moves done: back at the start pose";
        calibration_.reset();
    }
    return out;
}

void ControlStage::operatorStop(const std::string& why) {
    endCalibration();
    limiter_.engageStop();
    mode_ = OperatorMode::Idle;
    status_ = why;
    step_.reset();
    autotuner_.reset();
}

void ControlStage::fault(const std::string& why) {
    endCalibration();
    limiter_.engageStop();
    mode_ = OperatorMode::Fault;
    status_ = why;
}

void ControlStage::setGains(const GainProfile& gains) { servo_.setGains(gains); }

double ControlStage::dtSince(double nowS) {
    const double nominal = 1.0 / settings_.rateHz;
    const double dt = lastTickS_ < 0.0 ? nominal : nowS - lastTickS_;
    lastTickS_ = nowS;
    return std::isfinite(dt) && dt > 0.0 ? std::min(dt, 10.0 * nominal) : nominal;
}

ControlOutput ControlStage::stopNow(OperatorMode mode, const std::string& why) {
    endCalibration();
    limiter_.engageStop();
    mode_ = mode;
    status_ = why;
    step_.reset();
    autotuner_.reset();
    ControlOutput out;
    out.stopRobot = true;
    return out;
}

ControlOutput ControlStage::holdOrStop(double nowS, double dt, WatchdogVerdict verdict,
                                       const TargetObservation* observation) {
    if (verdict == WatchdogVerdict::Stop) {
        if (watchdog_.cause() == StaleSource::RobotState)
            return stopNow(OperatorMode::Fault, "stopped: no fresh robot state");
        // Fresh frames that measured nothing are not a camera fault: say what was missing (a
        // contour run off the surface, onto a plain table, has no depth under the centre).
        const bool framesFresh = observation && ageOf(nowS, observation->timestampS) < kFreshFrameS;
        if (framesFresh && !observation->reason.empty())
            return stopNow(
                OperatorMode::Fault,
                "stopped: nothing measured in the camera's frames: " + observation->reason);
        return stopNow(OperatorMode::Fault, "stopped: no fresh observation from the camera");
    }
    ControlOutput out;
    out.command = limiter_.brake(nowS, dt);
    return out;
}

void ControlStage::noteHold(WatchdogVerdict verdict, double observationAgeS, double robotAgeS,
                            double dt) {
    const bool held = verdict == WatchdogVerdict::Hold;
    holds_.fraction += ((held ? 1.0 : 0.0) - holds_.fraction) * std::min(1.0, dt / kHoldWindowS);
    if (!held) return;
    holds_.robotState = watchdog_.cause() == StaleSource::RobotState;
    holds_.lastAgeMs = 1000.0 * std::min(holds_.robotState ? robotAgeS : observationAgeS, 1e6);
    const SafetyLimits& limits = watchdog_.limits();
    holds_.limitMs =
        1000.0 * (holds_.robotState ? limits.robotStateHoldAgeS : limits.observationHoldAgeS);
}

bool ControlStage::mayFollowPrediction(const TargetObservation& obs) const {
    // Only plain tracking follows a prediction: a step test or a relay records measurements.
    const bool tracking = mode_ == OperatorMode::Tracking || mode_ == OperatorMode::TargetLost;
    return tracking && obs.status == TargetStatus::Occluded && obs.predictionConfident &&
           obs.secondsSinceMeasured <= predictionFollowMaxS_;
}

bool ControlStage::buildServoInput(double nowS, const RobotState& robot,
                                   const TargetObservation& obs, ServoInput& in) {
    in = ServoInput{};
    in.timestampS = nowS;
    in.hasObservation = obs.measured() || following_;
    in.targetInCamera = obs.pose;
    in.targetVelocityInCamera.head<3>() = obs.velocityMmS;
    in.targetAccelerationInCamera = obs.accelerationMmS2;
    in.velocityValid =
        (obs.status == TargetStatus::Locked || following_) && obs.velocityMmS.allFinite();
    // A turning target (a turntable, a part turning with its path): its yaw rate is fed forward
    // and predicted with like its linear velocity, where the tracker could tell it from noise.
    // Following a prediction the angles hold, and so does this.
    if (obs.status == TargetStatus::Locked && !following_ && obs.yawRateRadS &&
        obs.quality.isTrusted(PoseAxis::Yaw))
        in.targetVelocityInCamera[5] = *obs.yawRateRadS;
    for (int i = 0; i < kAxisCount; ++i) in.trusted[i] = obs.quality.trusted[i];
    // Following a prediction: the position is the track's; the angles hold where they are.
    if (following_) in.trusted[0] = in.trusted[1] = in.trusted[2] = true;
    // A Locked target that is partly hidden reports the tracker's filtered x and y instead of
    // its biased centroid (flagged untrusted as a measurement). It was seen and identified in
    // this frame, so the lateral loops follow that estimate rather than let the target run out
    // of view; a target not seen at all (Occluded) is still never followed.
    if (obs.status == TargetStatus::Locked) in.trusted[0] = in.trusted[1] = true;
    in.observationAgeS = ageOf(nowS, obs.timestampS);
    in.robotLatencyS = settings_.robotLatencyS;
    if (auto pose = cameraPoses_.at(obs.timestampS)) {
        in.toolAtImageKnown = true;
        in.toolInBaseAtImage = *pose;
        // The tracker's filter was told the camera's motion between frames, so its velocity
        // is the target's own motion (in camera axes), not the apparent one: no camera
        // velocity is to be added back.
        in.toolVelocityAtImage = Vector6d::Zero();
    }
    in.commandedToolInBase = limiter_.lastSent().targetToolInBase;
    in.measuredToolInBase = robot.toolInBase;
    in.toolVelocityInBase = robot.toolVelocity;
    return in.hasObservation;
}

void ControlStage::recordStep(double nowS, const TargetObservation& obs, bool newObservation) {
    if (!step_) return;
    if (!step_->started()) {
        if (nowS - modeStartS_ >= settings_.stepSettleS) {
            step_->start(defaultSetpoints(), nowS);
            stepStartS_ = nowS;
            status_ = "step test: recording";
        }
        return;
    }
    servo_.setSetpoints(step_->setpoints());
    if (newObservation && obs.measured())
        step_->record(nowS, servo_.measured()[static_cast<int>(step_->axis())]);
}

void ControlStage::advanceAutotune(double nowS, double dt) {
    if (!autotuner_) return;
    const Axis a = autotuneAxis_;
    if (nowS < autotuneStartS_) return;
    if (!autotuner_->running() && !autotuner_->done()) {
        autotuner_->start(servo_.loopSetpoint(a));
        status_ = "auto-tune: relay running";
    }
    if (autotuner_->running()) {
        servo_.setAxisOverride(a, autotuner_->update(servo_.loopMeasurement(a), dt));
    }
    if (autotuner_->done()) {
        servo_.clearAxisOverride(a);
        mode_ = OperatorMode::Tracking;
        status_ = autotuner_->result().ok ? "auto-tune finished: review the proposed gains"
                                          : "auto-tune failed: " + autotuner_->result().message;
    }
}

void ControlStage::advanceContour(double nowS, const TargetObservation& obs, ServoInput& in) {
    const Pose camera = in.toolAtImageKnown ? in.toolInBaseAtImage : in.measuredToolInBase;
    if (mode_ == OperatorMode::ContourApproach) {
        guidance_ = contour_.approach(camera);
        in.targetInCamera = guidance_.targetInCamera;
        in.hasObservation = true;
        in.trusted.fill(true);
        in.velocityValid = false;
        const Vector6d& m = servo_.measured();
        const Vector6d sp = servo_.setpoints();
        const bool good = std::hypot(m[0] - sp[0], m[1] - sp[1]) < settings_.approachLateralMm &&
                          std::abs(m[2] - sp[2]) < settings_.approachStandoffMm &&
                          (m.tail<3>() - sp.tail<3>()).norm() < settings_.approachAngleRad;
        if (!good) {
            approachGoodSinceS_ = -1.0;
        } else if (approachGoodSinceS_ < 0.0) {
            approachGoodSinceS_ = nowS;
        } else if (nowS - approachGoodSinceS_ >= settings_.approachDwellS) {
            mode_ = OperatorMode::ContourRunning;
            status_ = "contour running";
        }
        return;
    }
    // Running: follow the surface under the image centre.
    guidance_ = contour_.follow(obs.pose, camera);
    // That point is where the image centre was when the image was taken; the camera has moved on
    // at the path speed since, and goes on until a stop acts: the end is called when the camera
    // will be over it, not when an image a frame interval and a delivery late shows it there.
    const double aheadMm =
        settings_.contourSpeedMmS * (ageOf(nowS, obs.timestampS) + settings_.robotLatencyS);
    if (guidance_.progressMm + aheadMm >= guidance_.lengthMm) guidance_.reachedEnd = true;
    in.targetInCamera = guidance_.targetInCamera;
    // The virtual target travels along the path at the set speed: the servo predicts it over
    // the loop's latency and feeds its velocity forward, so the along-path motion is neither
    // lagged nor pulled back by the lateral loops.
    in.targetVelocityInCamera.setZero();
    in.targetVelocityInCamera.head<3>() = camera.linear().transpose() * guidance_.alongPathVelocity;
    in.velocityValid = true;
    in.trusted[0] = in.trusted[1] = true;
    in.trusted[5] = true;
}

ControlOutput ControlStage::tick(double nowS, const RobotState& robot,
                                 const std::shared_ptr<const TargetObservation>& observation) {
    const double dt = dtSince(nowS);
    if (mode_ == OperatorMode::Idle || mode_ == OperatorMode::Fault) {
        // An engaged stop keeps braking until the robot is at rest; otherwise nothing is sent.
        return {};
    }
    if (robot.mode == RobotMode::Fault || robot.mode == RobotMode::Disconnected)
        return stopNow(OperatorMode::Fault,
                       std::string("stopped: robot is ") + toString(robot.mode));
    if (mode_ == OperatorMode::Calibrating) return tickCalibration(nowS, robot);

    const bool haveObs = observation != nullptr;
    if (haveObs && settings_.camera && observation->sizeMm.minCoeff() > 0.0) {
        // The target's size is known once it was seen whole: place it where both cameras see it.
        const double x = vgr::trackingCentreXMm(*settings_.camera, settings_.standoffMm,
                                                0.5 * observation->sizeMm.norm());
        if (std::abs(x - trackingCentreXMm_) > 0.5) {
            trackingCentreXMm_ = x;
            if (mode_ == OperatorMode::Tracking) servo_.setSetpoints(defaultSetpoints());
        }
    }
    const bool newObs = haveObs && observation->frameSequence != lastObservationSeq_;
    if (haveObs) lastObservationSeq_ = observation->frameSequence;
    const bool measured =
        haveObs && observation->measured() && observation->status == TargetStatus::Locked;
    const bool wasFollowing = following_;
    following_ = !measured && haveObs && mayFollowPrediction(*observation);

    // Ages: of the camera's data, and of the robot state. A target mode judges the camera by
    // its frames' age: how long the target itself has been hidden is the loss policy's (it
    // holds, then stops), and a prediction being followed is bounded by mayFollowPrediction.
    // A contour judges the surface under the image centre by the age of its last measurement.
    const bool targetMode = mode_ == OperatorMode::Tracking || mode_ == OperatorMode::TargetLost ||
                            mode_ == OperatorMode::StepTest || mode_ == OperatorMode::AutoTune;
    double obsAge = 1e9;
    if (haveObs && observation->hasPose())
        obsAge = ageOf(nowS, observation->timestampS) +
                 (measured || targetMode ? 0.0 : observation->secondsSinceMeasured);
    // Approaching a contour start needs no camera: the start point is known in the base frame.
    if (mode_ == OperatorMode::ContourApproach) obsAge = 0.0;
    const double robotAge = ageOf(nowS, robot.timestampS);
    const WatchdogVerdict verdict = watchdog_.evaluate(obsAge, robotAge);
    noteHold(verdict, obsAge, robotAge, dt);

    // Target loss: only a measurement the tracker is sure of counts as seen.
    const bool needsTarget = mode_ != OperatorMode::ContourApproach;
    if (needsTarget) {
        const TargetLossState loss = lossPolicy_.update(measured, nowS, following_);
        if (loss == TargetLossState::Stopped)
            return stopNow(
                OperatorMode::TargetLost,
                "target lost: " + (haveObs ? observation->reason : std::string("no observation")));
        if (loss == TargetLossState::Lost && mode_ != OperatorMode::TargetLost) {
            // The reason is written once, on entering the state: no string built every tick.
            mode_ = OperatorMode::TargetLost;
            if (haveObs) status_ = "target lost: " + observation->reason;
        } else if (loss == TargetLossState::Tracking && mode_ == OperatorMode::TargetLost) {
            mode_ = step_ ? OperatorMode::StepTest : OperatorMode::Tracking;
            status_ = "tracking";
        }
    }
    if (following_ != wasFollowing && mode_ == OperatorMode::Tracking)
        status_ = following_ ? "following the prediction: target hidden" : "tracking";
    if (verdict != WatchdogVerdict::Run) {
        following_ = false;
        return holdOrStop(nowS, dt, verdict, observation.get());
    }
    if (needsTarget && !measured && !following_)
        return holdOrStop(nowS, dt, WatchdogVerdict::Hold, observation.get());

    ServoInput in;
    const TargetObservation empty;
    buildServoInput(nowS, robot, haveObs ? *observation : empty, in);
    switch (mode_) {
        case OperatorMode::StepTest:
            recordStep(nowS, *observation, newObs);
            break;
        case OperatorMode::AutoTune:
            advanceAutotune(nowS, dt);
            break;
        case OperatorMode::ContourApproach:
        case OperatorMode::ContourRunning:
            advanceContour(nowS, haveObs ? *observation : empty, in);
            if (mode_ == OperatorMode::ContourRunning &&
                (guidance_.reachedEnd || contourEndSinceS_ >= 0.0)) {
                if (contourEndSinceS_ < 0.0) {
                    contourEndSinceS_ = nowS;
                    status_ = "contour: settling over the end point";
                }
                if (nowS - contourEndSinceS_ >= settings_.contourSettleS) {
                    mode_ = OperatorMode::Idle;
                    status_ = "contour finished: reached the end point";
                    ControlOutput out;
                    out.command = limiter_.brake(nowS, dt);
                    limiter_.engageStop();
                    return out;
                }
                // Settling: held over the surface under the centre, nothing along the path.
                in.targetVelocityInCamera.setZero();
            }
            break;
        default:
            break;
    }

    const RobotCommand desired = servo_.update(in, dt);
    ControlOutput out;
    out.command = limiter_.limit(desired, dt);
    constexpr unsigned kMotionLimits = 1u << static_cast<int>(LimitReason::LinearSpeed) |
                                       1u << static_cast<int>(LimitReason::AngularSpeed) |
                                       1u << static_cast<int>(LimitReason::LinearAcceleration) |
                                       1u << static_cast<int>(LimitReason::AngularAcceleration) |
                                       1u << static_cast<int>(LimitReason::LinearStep) |
                                       1u << static_cast<int>(LimitReason::AngularStep) |
                                       1u << static_cast<int>(LimitReason::Workspace);
    if (limiter_.lastReasons() & kMotionLimits) servo_.rejectLastIntegration();
    if (step_ && step_->finished(nowS)) {
        mode_ = OperatorMode::Tracking;
        status_ = "step test finished";
    }
    return out;
}

void ControlStage::refreshSnapshots(double nowS) {
    if (step_ && step_->started()) {
        auto run = std::make_shared<StepRun>();
        run->id = stepRunId_;
        run->axis = step_->axis();
        run->amplitude = step_->amplitude();
        run->durationS = step_->durationS();
        run->complete = step_->finished(nowS);
        run->samples = step_->samples();
        if (run->complete) run->metrics = step_->metrics();
        stepSnapshot_ = std::move(run);
        if (stepSnapshot_->complete) step_.reset();
    }
    if (autotuner_) {
        auto run = std::make_shared<AutotuneRun>();
        run->axis = autotuneAxis_;
        run->progress = autotuner_->progress();
        run->complete = autotuner_->done();
        const RelayAutotuneResult& r = autotuner_->result();
        if (run->complete) {
            if (r.ok) {
                run->proposed = r.proposed;
                run->ultimateGain = r.ultimateGain;
                run->ultimatePeriodS = r.ultimatePeriodS;
                const double amplitude = isLinear(autotuneAxis_) ? 70.0 : 0.17;
                run->predictedStep =
                    predictStep(r.proposed, r.model, amplitude, 2.5, settings_.rateHz);
            } else {
                run->message = r.message;
            }
        }
        autotuneSnapshot_ = std::move(run);
        if (autotuneSnapshot_->complete) autotuner_.reset();
    }
}

}  // namespace vgr
