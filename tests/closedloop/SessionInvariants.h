#pragma once
// What must hold after every operator action on the running session, whatever the operator did:
//  - every command inside the workspace box, the speed limits, the acceleration limits and the
//    step per tick (from the previous command, or from the robot's own state where a mode
//    restarts the limiter there);
//  - after STOP, until the operator starts a motion again, no command speeds up, and after the
//    braking time the robot stands still;
//  - while the robot state or, in a mode that follows the camera, the camera's frames are older
//    than the watchdog's hold age, no command speeds up (the robot brakes or stops);
//  - no NaN or infinity in a command or in the snapshot;
//  - every mode the snapshot reports is one the mode bar has a label for.
// The checker is told what the operator and the faults did; it reads each command sent.

#include "core/control/SafetyLimits.h"
#include "core/robot/RobotTypes.h"
#include "core/runtime/OperatorSession.h"

#include <string>
#include <vector>

namespace vgr::test {

class SessionInvariants {
  public:
    SessionInvariants(const SafetyLimits& limits, double controlPeriodS);

    // Operator actions and faults, as they happen.
    void operatorStopped(double nowS);
    void operatorStarted();  // any action that may start a motion (a click with start on click)

    // Every command the runtime sent during the tick that ended at `nowS`, then the tick's
    // snapshot and the ages of the data the runtime had (robot state, newest frame).
    void commandSent(const RobotCommand& command);
    void tickEnded(double nowS, const SessionSnapshot& snapshot, double robotStateAgeS,
                   double frameAgeS);

    const std::vector<std::string>& violations() const { return violations_; }
    std::size_t commandsChecked() const { return commandsChecked_; }

  private:
    void violation(double nowS, const std::string& what);
    void checkCommand(double nowS, const RobotCommand& c, const RobotState& robot,
                      bool mustNotSpeedUp, const char* why);

    SafetyLimits limits_;
    double periodS_;
    std::vector<RobotCommand> tickCommands_;
    bool havePrevious_ = false;
    RobotCommand previous_;
    OperatorMode previousMode_ = OperatorMode::Idle;
    bool stopped_ = false;
    double stoppedAtS_ = 0.0;
    std::size_t commandsChecked_ = 0;
    std::vector<std::string> violations_;
};

}  // namespace vgr::test
