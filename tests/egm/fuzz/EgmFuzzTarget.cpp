#include "EgmFuzzTarget.h"

#include "drivers/egm/EgmMessages.h"

#include <array>
#include <cmath>

namespace vgr::egm::fuzz {

namespace {

bool properRotation(const Pose& p) {
    const Eigen::Matrix3d r = p.linear();
    return (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-9 &&
           r.determinant() > 0.0;
}

}  // namespace

std::string checkOneInput(const std::uint8_t* data, std::size_t size) {
    const std::span<const std::uint8_t> bytes(data, size);
    std::array<std::uint8_t, kMaxDatagramBytes> buffer{};
    if (auto r = decodeRobotReport(bytes)) {
        if (!r->feedback.matrix().allFinite()) return "EgmRobot decoded to a non-finite pose";
        if (!properRotation(r->feedback)) return "EgmRobot decoded to an improper rotation";
        const std::size_t n = encodeRobotReport(r.value(), buffer);
        if (n == 0) return "a decoded EgmRobot does not encode";
        auto again = decodeRobotReport({buffer.data(), n});
        if (!again) return "a re-encoded EgmRobot does not decode: " + again.error();
        if (again->seqno != r->seqno || !again->feedback.isApprox(r->feedback, 1e-9))
            return "EgmRobot round trip changed the message";
    } else if (r.error().empty()) {
        return "EgmRobot refused without a reason";
    }
    if (auto c = decodeSensorCorrection(bytes)) {
        if (!c->target.matrix().allFinite() || !c->speed.allFinite())
            return "EgmSensor decoded to a non-finite value";
        if (!properRotation(c->target)) return "EgmSensor decoded to an improper rotation";
        if (encodeSensorCorrection(c.value(), buffer) == 0)
            return "a decoded EgmSensor does not encode";
    }
    return {};
}

}  // namespace vgr::egm::fuzz
