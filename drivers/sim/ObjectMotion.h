#pragma once
// Where a scene object is at a given time: its motion (static, turntable, linear actuator,
// scripted path) evaluated as a pure function of time, so any thread can ask for any time.

#include "core/geometry/Pose.h"
#include "drivers/sim/Scene.h"

#include <vector>

namespace vgr::sim {

struct ObjectState {
    Pose pose = Pose::Identity();                           // base frame
    Eigen::Vector3d velocityMmS = Eigen::Vector3d::Zero();  // of the pose origin
};

class ObjectMotionModel {
  public:
    explicit ObjectMotionModel(const SceneObject& object);
    ObjectState at(double timeS) const;
    double pathLengthMm() const { return pathLength_; }  // scripted path loop; 0 otherwise

  private:
    // Closed uniform Catmull-Rom curve through the waypoints: point and derivative.
    struct CurveSegment {
        Eigen::Vector3d p0, p1, p2, p3;  // control points around the segment
        double f;                        // position within it, 0..1
    };
    CurveSegment segmentAt(double u) const;
    Eigen::Vector3d curvePoint(double u) const;
    Eigen::Vector3d curveTangent(double u) const;
    double parameterAtArcLength(double s) const;

    Pose rest_;
    Motion motion_;
    // Arc-length table of the scripted path: curve parameter u (segment index + fraction) and
    // the length travelled up to it; samples are uniform in u.
    std::vector<double> arcLength_;
    double pathLength_ = 0.0;
    double restYawOffset_ = 0.0;  // rest yaw minus the path heading at the start
};

}  // namespace vgr::sim
