#include "drivers/egm/sim/MalformedReports.h"

#include "egm.pb.h"

#include <array>
#include <limits>

namespace vgr::egm {

std::vector<MalformedReport> malformedRobotReports(const RobotReport& good) {
    std::array<std::uint8_t, kMaxDatagramBytes> buffer{};
    const std::size_t n = encodeRobotReport(good, buffer);
    abb::egm::EgmRobot base;
    base.ParseFromArray(buffer.data(), static_cast<int>(n));

    std::vector<MalformedReport> out;
    auto add = [&](std::string what, const auto& edit) {
        abb::egm::EgmRobot m = base;
        edit(m);
        MalformedReport r{std::move(what), {}};
        r.bytes.resize(m.ByteSizeLong());
        m.SerializePartialToArray(r.bytes.data(), static_cast<int>(r.bytes.size()));
        out.push_back(std::move(r));
    };
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    add("no header", [](auto& m) { m.clear_header(); });
    add("no seqno", [](auto& m) { m.mutable_header()->clear_seqno(); });
    add("mtype CORRECTION",
        [](auto& m) { m.mutable_header()->set_mtype(abb::egm::EgmHeader::MSGTYPE_CORRECTION); });
    add("no feedback", [](auto& m) { m.clear_feedback(); });
    add("no feedback pose", [](auto& m) { m.mutable_feedback()->clear_cartesian(); });
    add("no position", [](auto& m) { m.mutable_feedback()->mutable_cartesian()->clear_pos(); });
    add("no orientation",
        [](auto& m) { m.mutable_feedback()->mutable_cartesian()->clear_orient(); });
    add("position x missing (required)",
        [](auto& m) { m.mutable_feedback()->mutable_cartesian()->mutable_pos()->clear_x(); });
    add("NaN position",
        [&](auto& m) { m.mutable_feedback()->mutable_cartesian()->mutable_pos()->set_y(nan); });
    add("infinite position",
        [&](auto& m) { m.mutable_feedback()->mutable_cartesian()->mutable_pos()->set_z(-inf); });
    add("position 1000 km away",
        [](auto& m) { m.mutable_feedback()->mutable_cartesian()->mutable_pos()->set_x(1e9); });
    add("non-unit quaternion",
        [](auto& m) { m.mutable_feedback()->mutable_cartesian()->mutable_orient()->set_u0(2.0); });
    add("NaN quaternion",
        [&](auto& m) { m.mutable_feedback()->mutable_cartesian()->mutable_orient()->set_u3(nan); });
    add("no motor state", [](auto& m) { m.clear_motorstate(); });
    add("no EGM state", [](auto& m) { m.clear_mcistate(); });
    add("motor state missing its required value",
        [](auto& m) { m.mutable_motorstate()->clear_state(); });
    return out;
}

}  // namespace vgr::egm
