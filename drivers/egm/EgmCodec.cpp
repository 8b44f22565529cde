#include "drivers/egm/EgmMessages.h"

#include "egm.pb.h"

#include <cmath>
#include <numbers>

namespace vgr::egm {

namespace {

// Positions beyond this are no arm's workspace: a corrupted or foreign message.
constexpr double kMaxCoordinateMm = 1e5;
// A controller's quaternion is unit to its double rounding; a bit flip is not.
constexpr double kQuaternionNormTolerance = 1e-3;
constexpr double kRadPerDeg = std::numbers::pi / 180.0;

// One message object per thread, cleared and reused: parsing reuses its sub-messages and
// repeated fields, so the steady state does not allocate.
abb::egm::EgmRobot& robotMessage() {
    thread_local abb::egm::EgmRobot m;
    return m;
}
abb::egm::EgmSensor& sensorMessage() {
    thread_local abb::egm::EgmSensor m;
    return m;
}

bool finitePose(const Pose& p) { return p.matrix().allFinite(); }

bool finiteCoordinate(double v) { return std::isfinite(v) && std::abs(v) <= kMaxCoordinateMm; }

Result<Pose> poseFrom(const abb::egm::EgmPose& p, const char* where) {
    using R = Result<Pose>;
    if (!p.has_pos()) return R::failure(std::string(where) + ".pos is missing");
    const auto& pos = p.pos();
    if (!finiteCoordinate(pos.x()) || !finiteCoordinate(pos.y()) || !finiteCoordinate(pos.z()))
        return R::failure(std::string(where) + ".pos is not finite or beyond 100 m");
    Pose pose = Pose::Identity();
    pose.translation() = Eigen::Vector3d(pos.x(), pos.y(), pos.z());
    if (p.has_orient()) {
        const auto& q = p.orient();
        const Eigen::Quaterniond quat(q.u0(), q.u1(), q.u2(), q.u3());
        if (!quat.coeffs().allFinite() || std::abs(quat.norm() - 1.0) > kQuaternionNormTolerance)
            return R::failure(std::string(where) + ".orient is not a unit quaternion");
        pose.linear() = quat.normalized().toRotationMatrix();
    } else if (p.has_euler()) {
        const auto& e = p.euler();
        if (!std::isfinite(e.x()) || !std::isfinite(e.y()) || !std::isfinite(e.z()))
            return R::failure(std::string(where) + ".euler is not finite");
        // ABB's Euler angles are ZYX: R = Rz(z) Ry(y) Rx(x).
        pose.linear() = (Eigen::AngleAxisd(e.z() * kRadPerDeg, Eigen::Vector3d::UnitZ()) *
                         Eigen::AngleAxisd(e.y() * kRadPerDeg, Eigen::Vector3d::UnitY()) *
                         Eigen::AngleAxisd(e.x() * kRadPerDeg, Eigen::Vector3d::UnitX()))
                            .toRotationMatrix();
    } else {
        return R::failure(std::string(where) + ".orient is missing");
    }
    return pose;
}

void writePose(const Pose& pose, abb::egm::EgmPose& out) {
    auto* pos = out.mutable_pos();
    pos->set_x(pose.translation().x());
    pos->set_y(pose.translation().y());
    pos->set_z(pose.translation().z());
    Eigen::Quaterniond q(pose.linear());
    q.normalize();
    if (q.w() < 0.0) q.coeffs() = -q.coeffs();  // one sign for one rotation
    auto* o = out.mutable_orient();
    o->set_u0(q.w());
    o->set_u1(q.x());
    o->set_u2(q.y());
    o->set_u3(q.z());
}

std::size_t serialize(const google::protobuf::MessageLite& m, std::span<std::uint8_t> out) {
    const std::size_t size = m.ByteSizeLong();
    if (size > out.size()) return 0;
    if (!m.SerializeToArray(out.data(), static_cast<int>(out.size()))) return 0;
    return size;
}

}  // namespace

const char* toString(MotorState s) {
    switch (s) {
        case MotorState::On:
            return "on";
        case MotorState::Off:
            return "off";
        case MotorState::Undefined:
            break;
    }
    return "undefined";
}

const char* toString(MotionState s) {
    switch (s) {
        case MotionState::Error:
            return "error";
        case MotionState::Stopped:
            return "stopped";
        case MotionState::Running:
            return "running";
        case MotionState::Undefined:
            break;
    }
    return "undefined";
}

const char* toString(ProgramState s) {
    switch (s) {
        case ProgramState::Stopped:
            return "stopped";
        case ProgramState::Running:
            return "running";
        case ProgramState::Undefined:
            break;
    }
    return "undefined";
}

Result<RobotReport> decodeRobotReport(std::span<const std::uint8_t> bytes) {
    using R = Result<RobotReport>;
    if (bytes.size() > kMaxDatagramBytes)
        return R::failure("EgmRobot: " + std::to_string(bytes.size()) +
                          " bytes, more than an EGM message can be");
    abb::egm::EgmRobot& m = robotMessage();
    m.Clear();
    // Partial parsing, then the required-field check: the same verdict as ParseFromArray
    // without protobuf's own log line for every bad datagram.
    if (!m.ParsePartialFromArray(bytes.data(), static_cast<int>(bytes.size())))
        return R::failure("EgmRobot: not a valid protobuf EgmRobot message (" +
                          std::to_string(bytes.size()) + " bytes)");
    if (!m.IsInitialized())
        return R::failure("EgmRobot: required field missing: " + m.InitializationErrorString());
    if (!m.has_header() || !m.header().has_seqno())
        return R::failure("EgmRobot: header.seqno is missing");
    if (m.header().has_mtype() && m.header().mtype() != abb::egm::EgmHeader::MSGTYPE_DATA)
        return R::failure("EgmRobot: header.mtype is " + std::to_string(m.header().mtype()) +
                          ", expected MSGTYPE_DATA (2)");
    if (!m.has_feedback() || !m.feedback().has_cartesian())
        return R::failure("EgmRobot: feedBack.cartesian is missing");
    auto pose = poseFrom(m.feedback().cartesian(), "EgmRobot: feedBack.cartesian");
    if (!pose) return R::failure(pose.error());
    if (!m.has_motorstate()) return R::failure("EgmRobot: motorState is missing");
    if (!m.has_mcistate()) return R::failure("EgmRobot: mciState is missing");

    RobotReport r;
    r.seqno = m.header().seqno();
    r.timeMs = m.header().tm();
    r.feedback = pose.value();
    if (m.feedback().has_time())
        r.feedbackClockS = static_cast<double>(m.feedback().time().sec()) +
                           1e-6 * static_cast<double>(m.feedback().time().usec());
    switch (m.motorstate().state()) {
        case abb::egm::EgmMotorState::MOTORS_ON:
            r.motors = MotorState::On;
            break;
        case abb::egm::EgmMotorState::MOTORS_OFF:
            r.motors = MotorState::Off;
            break;
        default:
            r.motors = MotorState::Undefined;
    }
    switch (m.mcistate().state()) {
        case abb::egm::EgmMCIState::MCI_ERROR:
            r.motion = MotionState::Error;
            break;
        case abb::egm::EgmMCIState::MCI_STOPPED:
            r.motion = MotionState::Stopped;
            break;
        case abb::egm::EgmMCIState::MCI_RUNNING:
            r.motion = MotionState::Running;
            break;
        default:
            r.motion = MotionState::Undefined;
    }
    if (m.has_rapidexecstate()) {
        switch (m.rapidexecstate().state()) {
            case abb::egm::EgmRapidCtrlExecState::RAPID_STOPPED:
                r.program = ProgramState::Stopped;
                break;
            case abb::egm::EgmRapidCtrlExecState::RAPID_RUNNING:
                r.program = ProgramState::Running;
                break;
            default:
                r.program = ProgramState::Undefined;
        }
    }
    r.convergenceMet = m.mciconvergencemet();
    return r;
}

Result<SensorCorrection> decodeSensorCorrection(std::span<const std::uint8_t> bytes) {
    using R = Result<SensorCorrection>;
    if (bytes.size() > kMaxDatagramBytes)
        return R::failure("EgmSensor: " + std::to_string(bytes.size()) + " bytes, too large");
    abb::egm::EgmSensor& m = sensorMessage();
    m.Clear();
    if (!m.ParsePartialFromArray(bytes.data(), static_cast<int>(bytes.size())))
        return R::failure("EgmSensor: not a valid protobuf EgmSensor message");
    if (!m.IsInitialized())
        return R::failure("EgmSensor: required field missing: " + m.InitializationErrorString());
    if (!m.has_header() || !m.header().has_seqno())
        return R::failure("EgmSensor: header.seqno is missing");
    if (m.header().mtype() != abb::egm::EgmHeader::MSGTYPE_CORRECTION)
        return R::failure("EgmSensor: header.mtype is not MSGTYPE_CORRECTION (3)");
    if (!m.has_planned() || !m.planned().has_cartesian())
        return R::failure("EgmSensor: planned.cartesian is missing");
    auto pose = poseFrom(m.planned().cartesian(), "EgmSensor: planned.cartesian");
    if (!pose) return R::failure(pose.error());
    SensorCorrection c;
    c.seqno = m.header().seqno();
    c.timeMs = m.header().tm();
    c.target = pose.value();
    if (m.has_speedref() && m.speedref().has_cartesians()) {
        const auto& v = m.speedref().cartesians().value();
        if (v.size() != 6) return R::failure("EgmSensor: speedRef.cartesians has not 6 values");
        for (int i = 0; i < 6; ++i) {
            if (!std::isfinite(v[i])) return R::failure("EgmSensor: speedRef is not finite");
            c.speed[i] = i < 3 ? v[i] : v[i] * kRadPerDeg;
        }
    }
    return c;
}

std::size_t encodeSensorCorrection(const SensorCorrection& c, std::span<std::uint8_t> out) {
    if (!finitePose(c.target) || !c.speed.allFinite()) return 0;
    abb::egm::EgmSensor& m = sensorMessage();
    m.Clear();
    auto* h = m.mutable_header();
    h->set_seqno(c.seqno);
    h->set_tm(c.timeMs);
    h->set_mtype(abb::egm::EgmHeader::MSGTYPE_CORRECTION);
    writePose(c.target, *m.mutable_planned()->mutable_cartesian());
    auto* speed = m.mutable_speedref()->mutable_cartesians();
    for (int i = 0; i < 6; ++i) speed->add_value(i < 3 ? c.speed[i] : c.speed[i] / kRadPerDeg);
    return serialize(m, out);
}

std::size_t encodeRobotReport(const RobotReport& r, std::span<std::uint8_t> out) {
    if (!finitePose(r.feedback)) return 0;
    abb::egm::EgmRobot& m = robotMessage();
    m.Clear();
    auto* h = m.mutable_header();
    h->set_seqno(r.seqno);
    h->set_tm(r.timeMs);
    h->set_mtype(abb::egm::EgmHeader::MSGTYPE_DATA);
    writePose(r.feedback, *m.mutable_feedback()->mutable_cartesian());
    if (r.feedbackClockS && std::isfinite(*r.feedbackClockS) && *r.feedbackClockS >= 0.0) {
        const double s = std::floor(*r.feedbackClockS);
        m.mutable_feedback()->mutable_time()->set_sec(static_cast<std::uint64_t>(s));
        m.mutable_feedback()->mutable_time()->set_usec(
            static_cast<std::uint64_t>(std::lround((*r.feedbackClockS - s) * 1e6)));
    }
    m.mutable_motorstate()->set_state(
        r.motors == MotorState::On    ? abb::egm::EgmMotorState::MOTORS_ON
        : r.motors == MotorState::Off ? abb::egm::EgmMotorState::MOTORS_OFF
                                      : abb::egm::EgmMotorState::MOTORS_UNDEFINED);
    m.mutable_mcistate()->set_state(
        r.motion == MotionState::Running   ? abb::egm::EgmMCIState::MCI_RUNNING
        : r.motion == MotionState::Stopped ? abb::egm::EgmMCIState::MCI_STOPPED
        : r.motion == MotionState::Error   ? abb::egm::EgmMCIState::MCI_ERROR
                                           : abb::egm::EgmMCIState::MCI_UNDEFINED);
    m.mutable_rapidexecstate()->set_state(
        r.program == ProgramState::Running   ? abb::egm::EgmRapidCtrlExecState::RAPID_RUNNING
        : r.program == ProgramState::Stopped ? abb::egm::EgmRapidCtrlExecState::RAPID_STOPPED
                                             : abb::egm::EgmRapidCtrlExecState::RAPID_UNDEFINED);
    m.set_mciconvergencemet(r.convergenceMet);
    return serialize(m, out);
}

}  // namespace vgr::egm
