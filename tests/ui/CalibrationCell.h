#pragma once
// What the calibration dialog tests share: the built-in calibration-board cell in lockstep, the
// hand-eye pose plan about its board, and a drive loop that renders frames only while the robot
// stands at a pose (as the lockstep calibration test does) and lets the dialog see each.

#include "core/calibration/CalibrationBoard.h"
#include "core/calibration/HandEyePoseGenerator.h"
#include "drivers/sim/Scene.h"

#include <QCoreApplication>
#include <QElapsedTimer>

#include "LockstepSimSession.h"

#include <functional>
#include <numbers>

namespace vgr::test {

// The board of the calibration-board scene: 9 x 6 inner corners, 30 mm squares.
inline calib::CalibrationBoard sceneBoard() {
    calib::CalibrationBoard b;
    b.cols = 9;
    b.rows = 6;
    b.squareMm = 30.0;
    return b;
}

inline sim::Scene calibrationScene() {
    auto scene = sim::loadScene("calibration-board");
    if (!scene) qFatal("%s", scene.error().c_str());
    return scene.value();
}

// Processes events until `done` or `timeoutMs` of wall time.
inline bool waitUntil(const std::function<bool()>& done, int timeoutMs = 30000) {
    QElapsedTimer t;
    t.start();
    while (!done()) {
        if (t.elapsed() > timeoutMs) return false;
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
    }
    return true;
}

// Runs the session's calibration motion to its end. At each pose, frames are rendered until
// `atPose` (called once per delivered frame taken at rest, with the pose's index) returns true;
// then the sample is reported taken and the robot moves on.
inline void runPosesAtRest(LockstepSimSession& session,
                           const std::function<bool(std::size_t)>& atPose,
                           double timeoutS = 400.0) {
    const double end = session.now() + timeoutS;
    while (session.control().mode() == OperatorMode::Calibrating && session.now() < end) {
        const CalibrationMotion m = session.control().calibrationMotion();
        session.renderFrames(m.readyForSample());
        const std::size_t frames = session.advance(0.05);
        const CalibrationMotion after = session.control().calibrationMotion();
        if (frames > 0 && after.readyForSample() && session.snapshot()->frame &&
            session.snapshot()->frame->timestampS >= after.readySinceS && atPose(after.poseIndex))
            session.calibrationSampleTaken();
    }
    session.renderFrames(false);
}

}  // namespace vgr::test
