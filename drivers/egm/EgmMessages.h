#pragma once
// The two EGM messages as plain values, and their wire form (egm.proto). The driver and the
// virtual controller see only these; protobuf stays inside EgmCodec.cpp.
//
// Units on the wire: millimetres, unit quaternions (u0 = scalar), degrees per second. Here:
// millimetres, radians, Pose (Eigen::Isometry3d), rad/s.

#include "core/common/Status.h"
#include "core/geometry/Pose.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace vgr::egm {

enum class MotorState { Undefined, On, Off };
enum class MotionState { Undefined, Error, Stopped, Running };  // EGM's "MCI" state
enum class ProgramState { Undefined, Stopped, Running };        // RAPID execution

const char* toString(MotorState s);
const char* toString(MotionState s);
const char* toString(ProgramState s);

// EgmRobot: the controller's report, every \SampleRate ms.
struct RobotReport {
    std::uint32_t seqno = 0;
    std::uint32_t timeMs = 0;
    Pose feedback = Pose::Identity();      // TCP in the work object
    std::optional<double> feedbackClockS;  // the controller's clock, if sent
    MotorState motors = MotorState::Undefined;
    MotionState motion = MotionState::Undefined;
    ProgramState program = ProgramState::Undefined;
    bool convergenceMet = false;
};

// EgmSensor: the answer, a position-guidance (CORRECTION) target.
struct SensorCorrection {
    std::uint32_t seqno = 0;
    std::uint32_t timeMs = 0;
    Pose target = Pose::Identity();     // TCP in the work object
    Vector6d speed = Vector6d::Zero();  // mm/s and rad/s
};

// The largest datagram either side accepts; an EGM message is a few hundred bytes.
constexpr std::size_t kMaxDatagramBytes = 4096;

// Decoding checks what a controller must send (header with seqno, feedback position and
// orientation, motor and EGM states) and that every number is finite and in range; the message
// says which field is wrong.
Result<RobotReport> decodeRobotReport(std::span<const std::uint8_t> bytes);
Result<SensorCorrection> decodeSensorCorrection(std::span<const std::uint8_t> bytes);

// Encoding writes into `out` and returns the bytes written, or 0 when a value is not finite or
// the buffer is too small: nothing non-finite ever reaches the wire.
std::size_t encodeSensorCorrection(const SensorCorrection& message, std::span<std::uint8_t> out);
std::size_t encodeRobotReport(const RobotReport& message, std::span<std::uint8_t> out);

}  // namespace vgr::egm
