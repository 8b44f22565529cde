#include "drivers/sim/ObjectMotion.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vgr::sim {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr int kSamplesPerSegment = 64;
}  // namespace

ObjectMotionModel::ObjectMotionModel(const SceneObject& object)
    : rest_(object.pose), motion_(object.motion) {
    if (motion_.kind != MotionKind::ScriptedPath || motion_.waypointsMm.size() < 2) return;
    const int segments = static_cast<int>(motion_.waypointsMm.size());
    const int samples = segments * kSamplesPerSegment;
    arcLength_.resize(static_cast<std::size_t>(samples) + 1);
    arcLength_[0] = 0.0;
    Eigen::Vector3d previous = curvePoint(0.0);
    for (int i = 1; i <= samples; ++i) {
        const Eigen::Vector3d p = curvePoint(static_cast<double>(i) / kSamplesPerSegment);
        arcLength_[static_cast<std::size_t>(i)] =
            arcLength_[static_cast<std::size_t>(i - 1)] + (p - previous).norm();
        previous = p;
    }
    pathLength_ = arcLength_.back();
    const Eigen::Vector3d t0 = curveTangent(0.0);
    const double restYaw = rpyFromRotation(rest_.linear()).z();
    restYawOffset_ = restYaw - std::atan2(t0.y(), t0.x());
}

ObjectMotionModel::CurveSegment ObjectMotionModel::segmentAt(double u) const {
    // The closed Catmull-Rom loop: segment i runs from waypoint i to i + 1.
    const auto& w = motion_.waypointsMm;
    const int n = static_cast<int>(w.size());
    const int i = static_cast<int>(std::floor(u));
    auto at = [&](int k) { return w[static_cast<std::size_t>(((k % n) + n) % n)]; };
    return {at(i - 1), at(i), at(i + 1), at(i + 2), u - i};
}

Eigen::Vector3d ObjectMotionModel::curvePoint(double u) const {
    const auto [p0, p1, p2, p3, f] = segmentAt(u);
    const double f2 = f * f, f3 = f2 * f;
    return 0.5 * ((2.0 * p1) + (-p0 + p2) * f + (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) * f2 +
                  (-p0 + 3.0 * p1 - 3.0 * p2 + p3) * f3);
}

Eigen::Vector3d ObjectMotionModel::curveTangent(double u) const {
    const auto [p0, p1, p2, p3, f] = segmentAt(u);
    Eigen::Vector3d d = 0.5 * ((-p0 + p2) + 2.0 * (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) * f +
                               3.0 * (-p0 + 3.0 * p1 - 3.0 * p2 + p3) * f * f);
    if (d.norm() < 1e-9) {
        // A reversal point of a two-waypoint path: the chord gives the direction.
        d = p2 - p1;
    }
    return d;
}

double ObjectMotionModel::parameterAtArcLength(double s) const {
    const auto it = std::upper_bound(arcLength_.begin(), arcLength_.end(), s);
    const std::size_t hi = std::clamp<std::size_t>(
        static_cast<std::size_t>(it - arcLength_.begin()), 1, arcLength_.size() - 1);
    const std::size_t lo = hi - 1;
    const double span = arcLength_[hi] - arcLength_[lo];
    const double f = span > 1e-12 ? (s - arcLength_[lo]) / span : 0.0;
    return (static_cast<double>(lo) + std::clamp(f, 0.0, 1.0)) / kSamplesPerSegment;
}

ObjectState ObjectMotionModel::at(double t) const {
    ObjectState s;
    s.pose = rest_;
    switch (motion_.kind) {
        case MotionKind::Static:
            break;
        case MotionKind::Turntable: {
            const double sign = motion_.clockwise ? -1.0 : 1.0;
            const double omega = sign * kTwoPi / motion_.periodS;
            const double turned = omega * t;
            const double a = motion_.phaseRad + turned;
            const Eigen::Vector3d radial(std::cos(a), std::sin(a), 0.0);
            s.pose.translation() = Eigen::Vector3d(motion_.centerMm.x(), motion_.centerMm.y(),
                                                   rest_.translation().z()) +
                                   motion_.radiusMm * radial;
            s.pose.linear() =
                Eigen::AngleAxisd(turned, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                rest_.linear();
            s.velocityMmS =
                omega * motion_.radiusMm * Eigen::Vector3d(-radial.y(), radial.x(), 0.0);
            break;
        }
        case MotionKind::LinearActuator: {
            const Eigen::Vector3d dir(std::cos(motion_.directionRad) * std::cos(motion_.inclineRad),
                                      std::sin(motion_.directionRad) * std::cos(motion_.inclineRad),
                                      std::sin(motion_.inclineRad));
            const double w = kTwoPi / motion_.periodS;
            const double a = w * t + motion_.phaseRad;
            const double extension = 0.5 * motion_.strokeMm * (1.0 - std::cos(a));
            s.pose.translation() = rest_.translation() + extension * dir;
            s.velocityMmS = 0.5 * motion_.strokeMm * w * std::sin(a) * dir;
            break;
        }
        case MotionKind::ScriptedPath: {
            if (pathLength_ <= 0.0) break;
            const double travelled = std::fmod(motion_.speedMmS * std::max(t, 0.0), pathLength_);
            const double u = parameterAtArcLength(travelled);
            s.pose.translation() = curvePoint(u);
            const Eigen::Vector3d tangent = curveTangent(u);
            const double norm = tangent.norm();
            if (norm > 1e-9) s.velocityMmS = tangent / norm * motion_.speedMmS;
            if (motion_.alignWithPath && norm > 1e-9) {
                const Eigen::Vector3d rpy = rpyFromRotation(rest_.linear());
                const double yaw = std::atan2(tangent.y(), tangent.x()) + restYawOffset_;
                s.pose.linear() = rotationFromRpy(rpy.x(), rpy.y(), yaw);
            }
            break;
        }
    }
    return s;
}

}  // namespace vgr::sim
