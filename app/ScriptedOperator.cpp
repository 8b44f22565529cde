#include "app/ScriptedOperator.h"

#include <cmath>

namespace vgr::app {

namespace {

constexpr int kMaxAttempts = 5;

// An operator clicks a target that is in the clear: no nearer object over it in the image
// (bounding circles of the top faces, in the camera frame).
bool clearOfNearerObjects(const sim::CellTruth& truth, const sim::ObjectTruth& target) {
    const Pose baseInCamera = truth.cameraInBase.inverse();
    const Eigen::Vector3d t = baseInCamera * target.poseInBase.translation();
    if (t.z() <= 0.0) return false;
    const double rt = 0.5 * target.sizeMm.head<2>().norm() / t.z();
    for (const auto& o : truth.objects) {
        if (o.name == target.name) continue;
        const Eigen::Vector3d q = baseInCamera * o.poseInBase.translation();
        if (q.z() <= 0.0 || q.z() >= t.z() - 10.0) continue;  // not nearer the camera
        const double ro = 0.5 * o.sizeMm.head<2>().norm() / q.z();
        if ((q.head<2>() / q.z() - t.head<2>() / t.z()).norm() < rt + ro) return false;
    }
    return true;
}

std::optional<cv::Point2i> pixelOf(const sim::SimCell& cell, const Eigen::Vector3d& p) {
    const auto px = cell.project(p);
    if (!px) return std::nullopt;
    return cv::Point2i(static_cast<int>(std::lround(px->x())),
                       static_cast<int>(std::lround(px->y())));
}

}  // namespace

ScriptedOperator::ScriptedOperator(const AppOptions& options, const sim::Scene& scene,
                                   std::string targetName)
    : contour_(options.mode == RunMode::Contour),
      contourPx_(options.contourPx),
      scene_(scene),
      targetName_(std::move(targetName)) {}

Status ScriptedOperator::beforeFrame(const sim::SimCell& cell, const sim::CellTruth* truth,
                                     OperatorSession& session) {
    if (started_ || requested_) return Status::success();
    if (contour_) {
        ContourPoints points;
        points.hasEnd = true;
        if (contourPx_) {
            points.startPx = {contourPx_->x1, contourPx_->y1};
            points.endPx = {contourPx_->x2, contourPx_->y2};
        } else {
            const auto a = pixelOf(cell, scene_.defaults.contourStartMm);
            const auto b = pixelOf(cell, scene_.defaults.contourEndMm);
            if (!a || !b)
                return Status::failure("scene '" + scene_.name +
                                       "': the contour start or end is not in view at start");
            points.startPx = *a;
            points.endPx = *b;
        }
        session.setContourPoints(points);
        requested_ = true;
        return Status::success();
    }
    if (truth == nullptr) return Status::success();
    const sim::ObjectTruth* t = truth->find(targetName_);
    if (t == nullptr || !clearOfNearerObjects(*truth, *t)) return Status::success();
    if (auto px = pixelOf(cell, t->poseInBase.translation())) {
        session.selectTarget(*px);
        requested_ = true;
    }
    return Status::success();
}

Result<bool> ScriptedOperator::afterFrame(const TrackingResult& result, OperatorSession& session) {
    if (started_) return false;
    if (!requested_) return false;
    if (!result.problem.empty()) lastProblem_ = result.problem;
    const bool ready = contour_ ? result.contourPath.has_value()
                                : result.observation->status == TargetStatus::Locked;
    if (ready) {
        started_ = true;
        if (contour_) session.startContour();  // the path has depth: it starts on the next tick
        return true;
    }
    requested_ = false;  // try again on the next frame
    if (++attempts_ < kMaxAttempts) return false;
    if (contour_)
        return Result<bool>::failure(lastProblem_.empty() ? "contour points could not be measured"
                                                          : lastProblem_);
    return Result<bool>::failure("could not select '" + targetName_ + "': " + lastProblem_);
}

}  // namespace vgr::app
