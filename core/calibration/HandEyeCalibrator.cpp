#include "core/calibration/HandEyeCalibrator.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include <cmath>
#include <cstdio>

namespace vgr::calib {

namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;

cv::HandEyeCalibrationMethod toOpenCv(HandEyeMethod m) {
    switch (m) {
        case HandEyeMethod::Tsai:
            return cv::CALIB_HAND_EYE_TSAI;
        case HandEyeMethod::Park:
            return cv::CALIB_HAND_EYE_PARK;
        case HandEyeMethod::Horaud:
            return cv::CALIB_HAND_EYE_HORAUD;
        case HandEyeMethod::Andreff:
            return cv::CALIB_HAND_EYE_ANDREFF;
        case HandEyeMethod::Daniilidis:
            return cv::CALIB_HAND_EYE_DANIILIDIS;
    }
    return cv::CALIB_HAND_EYE_TSAI;
}

void split(const Pose& p, cv::Mat& r, cv::Mat& t) {
    const Eigen::Matrix3d rotation = p.linear();
    const Eigen::Vector3d translation = p.translation();
    cv::eigen2cv(rotation, r);
    cv::eigen2cv(translation, t);
}

Eigen::Matrix3d nearestRotation(const Eigen::Matrix3d& m) {
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
    d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
    return svd.matrixU() * d * svd.matrixV().transpose();
}

std::string text(double v, const char* format = "%.1f") {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, format, v);
    return buffer;
}

void judge(const std::vector<HandEyeSample>& samples, const CalibrationBoard& board,
           const cv::Mat& K, const cv::Mat& D, HandEyeSolution& s) {
    const Pose& X = s.cameraInFlange;
    double sumT = 0.0, sumR = 0.0, distance = 0.0;
    int pairs = 0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
        distance += samples[i].boardInCamera.translation().norm();
        for (std::size_t j = i + 1; j < samples.size(); ++j) {
            const Pose A = samples[j].flangeInBase.inverse() * samples[i].flangeInBase;
            const Pose B = samples[j].boardInCamera * samples[i].boardInCamera.inverse();
            const Pose mismatch = (A * X).inverse() * (X * B);
            sumT += mismatch.translation().squaredNorm();
            const double angle = Eigen::AngleAxisd(mismatch.linear()).angle();
            sumR += angle * angle;
            ++pairs;
        }
    }
    s.residualMm = std::sqrt(sumT / pairs);
    const double residualRad = std::sqrt(sumR / pairs);
    s.residualDeg = residualRad * kDeg;
    s.residualAtBoardMm = s.residualMm + residualRad * distance / samples.size();

    Eigen::Matrix3d rotationSum = Eigen::Matrix3d::Zero();
    Eigen::Vector3d translationSum = Eigen::Vector3d::Zero();
    for (const auto& sample : samples) {
        const Pose boardInBase = sample.flangeInBase * X * sample.boardInCamera;
        rotationSum += boardInBase.linear();
        translationSum += boardInBase.translation();
    }
    s.boardInBase = Pose::Identity();
    s.boardInBase.linear() = nearestRotation(rotationSum);
    s.boardInBase.translation() = translationSum / samples.size();

    if (K.empty()) return;
    double sumSquares = 0.0;
    std::size_t corners = 0;
    for (const auto& sample : samples) {
        if (sample.corners.empty()) continue;
        const Pose predicted = (sample.flangeInBase * X).inverse() * s.boardInBase;
        cv::Mat r, t, rvec;
        split(predicted, r, t);
        cv::Rodrigues(r, rvec);
        std::vector<cv::Point2f> projected;
        cv::projectPoints(board.cornerPoints(sample.ids), rvec, t, K, D, projected);
        for (std::size_t k = 0; k < projected.size(); ++k) {
            const cv::Point2f d = projected[k] - sample.corners[k];
            sumSquares += d.dot(d);
        }
        corners += projected.size();
    }
    if (corners) s.reprojectionPx = std::sqrt(sumSquares / static_cast<double>(corners));
}

}  // namespace

const char* toString(HandEyeMethod method) {
    switch (method) {
        case HandEyeMethod::Tsai:
            return "Tsai";
        case HandEyeMethod::Park:
            return "Park";
        case HandEyeMethod::Horaud:
            return "Horaud";
        case HandEyeMethod::Andreff:
            return "Andreff";
        case HandEyeMethod::Daniilidis:
            return "Daniilidis";
    }
    return "?";
}

bool HandEyeResult::choose(HandEyeMethod method) {
    for (std::size_t i = 0; i < solutions.size(); ++i)
        if (solutions[i].method == method && solutions[i].ok()) {
            best = static_cast<int>(i);
            return true;
        }
    return false;
}

Status checkPoseDiversity(const std::vector<HandEyeSample>& samples,
                          const HandEyeOptions& options) {
    if (static_cast<int>(samples.size()) < options.minimumSamples)
        return Status::failure(std::to_string(samples.size()) + " samples, at least " +
                               std::to_string(options.minimumSamples) + " needed");
    for (const auto& s : samples)
        if (!isFinite(s.flangeInBase) || !isFinite(s.boardInCamera))
            return Status::failure("a sample holds a pose that is not finite");
    // The axes of the flange's rotations between samples; X is determined only when they span
    // at least two directions (Tsai & Lenz). The scatter matrix of the unit axes tells: its
    // second eigenvalue relative to the first is the squared sine of their spread.
    Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
    double largest = 0.0;
    int counted = 0;
    for (std::size_t i = 0; i < samples.size(); ++i)
        for (std::size_t j = i + 1; j < samples.size(); ++j) {
            const Eigen::AngleAxisd motion(samples[i].flangeInBase.linear().transpose() *
                                           samples[j].flangeInBase.linear());
            largest = std::max(largest, motion.angle());
            if (motion.angle() * kDeg < options.minimumRotationDeg) continue;
            scatter += motion.axis() * motion.axis().transpose();
            ++counted;
        }
    if (counted == 0)
        return Status::failure("the flange turns by at most " + text(largest * kDeg) +
                               " degrees between samples; hand-eye calibration needs rotations "
                               "of at least " +
                               text(options.minimumRotationDeg) +
                               " degrees (tilt the camera about the board)");
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter);
    const Eigen::Vector3d values = eigen.eigenvalues();  // ascending
    const double spread = std::sqrt(std::max(0.0, values(1) / values(2)));
    if (spread < options.minimumAxisSpread) {
        const Eigen::Vector3d axis = eigen.eigenvectors().col(2);
        return Status::failure(
            "the flange rotations are all about one axis (flange frame (" + text(axis.x(), "%.2f") +
            ", " + text(axis.y(), "%.2f") + ", " + text(axis.z(), "%.2f") + "), spread " +
            text(std::asin(std::min(1.0, spread)) * kDeg) +
            " degrees): the camera mount's offset along that axis cannot be found. Add samples "
            "tilted about a second axis");
    }
    return Status::success();
}

Result<HandEyeResult> calibrateHandEye(const std::vector<HandEyeSample>& samples,
                                       const CalibrationBoard& board, const cv::Mat& K,
                                       const cv::Mat& D, const HandEyeOptions& options) {
    using R = Result<HandEyeResult>;
    if (auto s = checkPoseDiversity(samples, options); !s)
        return R::failure("hand-eye calibration refused: " + s.message());
    std::vector<cv::Mat> rFlange, tFlange, rBoard, tBoard;
    for (const auto& s : samples) {
        // Fresh matrices each: eigen2cv writes into an existing buffer of the right size.
        cv::Mat rf, tf, rb, tb;
        split(s.flangeInBase, rf, tf);
        split(s.boardInCamera, rb, tb);
        // In metres: Andreff's linear system is ill-conditioned with translations in mm
        // (OpenCV then reports a null determinant).
        tf /= 1000.0;
        tb /= 1000.0;
        rFlange.push_back(rf);
        tFlange.push_back(tf);
        rBoard.push_back(rb);
        tBoard.push_back(tb);
    }
    HandEyeResult result;
    double bestScore = std::numeric_limits<double>::infinity();
    for (HandEyeMethod method : kHandEyeMethods) {
        HandEyeSolution s;
        s.method = method;
        try {
            cv::Mat r, t;
            cv::calibrateHandEye(rFlange, tFlange, rBoard, tBoard, r, t, toOpenCv(method));
            Eigen::Matrix3d rotation;
            Eigen::Vector3d translation;
            cv::cv2eigen(r, rotation);
            cv::cv2eigen(t, translation);
            s.cameraInFlange = Pose::Identity();
            s.cameraInFlange.linear() = nearestRotation(rotation);
            s.cameraInFlange.translation() = translation * 1000.0;
            if (!isFinite(s.cameraInFlange)) s.problem = "no finite solution";
        } catch (const cv::Exception& e) {
            s.problem = e.err;
        }
        if (s.ok()) {
            judge(samples, board, K, D, s);
            if (s.residualAtBoardMm < bestScore) {
                bestScore = s.residualAtBoardMm;
                result.best = static_cast<int>(result.solutions.size());
            }
        }
        result.solutions.push_back(s);
    }
    if (!std::isfinite(bestScore)) return R::failure("every hand-eye method failed");
    return result;
}

HandEyeSolution evaluateMount(const std::vector<HandEyeSample>& samples, const Pose& X,
                              const CalibrationBoard& board, const cv::Mat& K, const cv::Mat& D) {
    HandEyeSolution s;
    s.cameraInFlange = X;
    if (samples.size() < 2)
        s.problem = "at least 2 samples are needed";
    else
        judge(samples, board, K, D, s);
    return s;
}

Result<Pose> boardPoseFromCorners(const CalibrationBoard& board,
                                  const std::vector<cv::Point2f>& corners,
                                  const std::vector<int>& ids, const cv::Mat& K, const cv::Mat& D) {
    if (corners.size() < 4 || corners.size() != ids.size())
        return Result<Pose>::failure("at least 4 corners with ids are needed for the board pose");
    cv::Mat rvec, tvec;
    if (!cv::solvePnP(board.cornerPoints(ids), corners, K, D, rvec, tvec, false,
                      cv::SOLVEPNP_ITERATIVE))
        return Result<Pose>::failure("solvePnP found no board pose");
    cv::Mat r;
    cv::Rodrigues(rvec, r);
    Eigen::Matrix3d rotation;
    Eigen::Vector3d translation;
    cv::cv2eigen(r, rotation);
    cv::cv2eigen(tvec, translation);
    Pose p = Pose::Identity();
    p.linear() = rotation;
    p.translation() = translation;
    return p;
}

}  // namespace vgr::calib
