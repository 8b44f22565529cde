#include "SeedCorpus.h"

#include "drivers/egm/EgmMessages.h"
#include "drivers/egm/sim/MalformedReports.h"

#include <array>
#include <cmath>

namespace vgr::egm::fuzz {

std::vector<std::vector<std::uint8_t>> seedCorpus() {
    std::vector<std::vector<std::uint8_t>> out;
    std::array<std::uint8_t, kMaxDatagramBytes> buffer{};
    for (int i = 0; i < 8; ++i) {
        RobotReport r;
        r.seqno = static_cast<std::uint32_t>(i * 977 + 1);
        r.timeMs = static_cast<std::uint32_t>(i * 4);
        r.feedback = Pose::Identity();
        r.feedback.translation() = Eigen::Vector3d(300.0 + 50.0 * i, -20.0 * i, 900.0 - 10.0 * i);
        r.feedback.linear() =
            Eigen::AngleAxisd(0.4 * i, Eigen::Vector3d(1.0, 0.5 * i, -0.2).normalized())
                .toRotationMatrix();
        if (i % 2 == 0) r.feedbackClockS = 1000.0 + 0.004 * i;
        r.motors = i % 3 == 0 ? MotorState::Off : MotorState::On;
        r.motion = static_cast<MotionState>(i % 4);
        r.program = static_cast<ProgramState>(i % 3);
        r.convergenceMet = i == 5;
        const std::size_t n = encodeRobotReport(r, buffer);
        out.emplace_back(buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(n));
        if (i == 0)
            for (auto& m : malformedRobotReports(r)) out.push_back(std::move(m.bytes));

        SensorCorrection c;
        c.seqno = static_cast<std::uint32_t>(i + 1);
        c.target = r.feedback;
        c.speed << 10.0 * i, -5.0, 0.0, 0.1 * i, 0.0, -0.2;
        const std::size_t k = encodeSensorCorrection(c, buffer);
        out.emplace_back(buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(k));
    }
    return out;
}

}  // namespace vgr::egm::fuzz
