#include "core/calibration/HandEyeSampling.h"

namespace vgr::calib {

Result<Eigen::Vector3d> boardCentreInCamera(const CalibrationBoard& board,
                                            const BoardDetection& view, const cv::Mat& K,
                                            const cv::Mat& D) {
    using R = Result<Eigen::Vector3d>;
    if (!view.found()) return R::failure("the board is not in view: " + view.problem);
    const auto pose = boardPoseFromCorners(board, view.corners, view.ids, K, D);
    if (!pose) return R::failure(pose.error());
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (const auto& p : board.cornerPoints(view.ids)) centre += Eigen::Vector3d(p.x, p.y, p.z);
    centre /= static_cast<double>(view.ids.size());
    return pose.value() * centre;
}

Result<HandEyeSample> makeHandEyeSample(const CalibrationBoard& board, const BoardDetection& left,
                                        const Pose& flangeInBase, const cv::Mat& K,
                                        const cv::Mat& D) {
    using R = Result<HandEyeSample>;
    if (!left.found()) return R::failure("the board is not in the left image: " + left.problem);
    HandEyeSample s;
    s.flangeInBase = flangeInBase;
    s.corners = left.corners;
    s.ids = left.ids;
    auto pose = boardPoseFromCorners(board, s.corners, s.ids, K, D);
    if (!pose) return R::failure(pose.error());
    s.boardInCamera = pose.value();
    return s;
}

cv::Mat pinholeCameraMatrix(double fx, double fy, double cx, double cy) {
    return (cv::Mat_<double>(3, 3) << fx, 0.0, cx, 0.0, fy, cy, 0.0, 0.0, 1.0);
}

}  // namespace vgr::calib
