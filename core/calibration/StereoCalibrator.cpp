#include "core/calibration/StereoCalibrator.h"

#include <opencv2/calib3d.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace vgr::calib {

namespace {

std::string pixels(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3f px", v);
    return text;
}

std::string sizeText(const cv::Size& s) {
    return std::to_string(s.width) + "x" + std::to_string(s.height);
}

void report(const StereoCalibrationOptions& options, double fraction, const std::string& what) {
    if (options.progress) options.progress(fraction, what);
}

// A chessboard has no ids of its own: findChessboardCorners may list the same board from either
// end. The direction from the first to the last corner tells the two orders apart, since a
// stereo pair sees the board the same way up.
void alignChessboardOrder(const CalibrationBoard& board, StereoSample& s) {
    if (board.kind != BoardKind::Chessboard || s.left.corners.size() < 2) return;
    const cv::Point2f dl = s.left.corners.back() - s.left.corners.front();
    const cv::Point2f dr = s.right.corners.back() - s.right.corners.front();
    if (dl.dot(dr) < 0.0f) std::reverse(s.right.corners.begin(), s.right.corners.end());
}

struct SolveInput {
    std::vector<std::vector<cv::Point3f>> objects;
    std::vector<std::vector<cv::Point2f>> left, right;
};

SolveInput solveInput(const CalibrationBoard& board, const std::vector<StereoSample>& samples) {
    SolveInput in;
    for (const auto& s : samples) {
        in.objects.push_back(board.cornerPoints(s.left.ids));
        in.left.push_back(s.left.corners);
        in.right.push_back(s.right.corners);
    }
    return in;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

Status solve(const CalibrationBoard& board, const std::vector<StereoSample>& samples,
             const StereoCalibrationOptions& options, double progressBase, double progressSpan,
             StereoCalibration& c, cv::Mat& perViewErrors) {
    const SolveInput in = solveInput(board, samples);
    const auto criteria =
        cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-9);
    int stereoFlags = 0;
    if (options.fixIntrinsics) {
        c.K1 = options.K1.clone();
        c.D1 = options.D1.clone();
        c.K2 = options.K2.clone();
        c.D2 = options.D2.clone();
        stereoFlags = cv::CALIB_FIX_INTRINSIC;
        c.intrinsicsFixed = true;
    } else {
        std::vector<cv::Mat> rvecs, tvecs;
        report(options, progressBase, "calibrating the left camera");
        c.leftRms = cv::calibrateCamera(in.objects, in.left, c.imageSize, c.K1, c.D1, rvecs, tvecs,
                                        0, criteria);
        report(options, progressBase + 0.3 * progressSpan, "calibrating the right camera");
        c.rightRms = cv::calibrateCamera(in.objects, in.right, c.imageSize, c.K2, c.D2, rvecs,
                                         tvecs, 0, criteria);
        stereoFlags = cv::CALIB_USE_INTRINSIC_GUESS;
    }
    report(options, progressBase + 0.6 * progressSpan, "calibrating the stereo pair");
    c.rms = cv::stereoCalibrate(in.objects, in.left, in.right, c.K1, c.D1, c.K2, c.D2, c.imageSize,
                                c.R, c.T, c.E, c.F, perViewErrors, stereoFlags, criteria);
    if (!std::isfinite(c.rms))
        return Status::failure("stereo calibration did not converge (RMS is not finite)");
    return Status::success();
}

}  // namespace

double StereoCalibration::baselineMm() const { return T.empty() ? 0.0 : cv::norm(T); }

PreparedSamples prepareSamples(const std::vector<StereoSample>& samples,
                               const BoardDetector& detector) {
    PreparedSamples out;
    const cv::Size firstSize = samples.empty() ? cv::Size() : samples.front().leftSize;
    for (const auto& sample : samples) {
        StereoSample s = sample;
        auto reject = [&](std::string reason) { out.rejected.push_back({s.name, reason}); };
        if (s.leftSize != firstSize || s.rightSize != firstSize) {
            reject("image size " + sizeText(s.leftSize) + " / " + sizeText(s.rightSize) +
                   " differs from the first pair's " + sizeText(firstSize));
            continue;
        }
        if (!s.left.found() || !s.right.found()) {
            std::string reason;
            if (!s.left.found()) reason = "left: " + s.left.problem;
            if (!s.right.found())
                reason += (reason.empty() ? "" : "; ") + std::string("right: ") + s.right.problem;
            reject(reason);
            continue;
        }
        alignChessboardOrder(detector.board(), s);
        const std::size_t common = keepCommonCorners(s.left, s.right);
        if (common < static_cast<std::size_t>(detector.minimumCorners())) {
            reject("only " + std::to_string(common) + " corners seen in both images (at least " +
                   std::to_string(detector.minimumCorners()) + " needed)");
            continue;
        }
        out.usable.push_back(std::move(s));
    }
    return out;
}

Result<StereoCalibration> calibrateStereo(const std::vector<StereoSample>& samples,
                                          const BoardDetector& detector,
                                          const StereoCalibrationOptions& options) {
    using R = Result<StereoCalibration>;
    const CalibrationBoard& board = detector.board();
    if (options.fixIntrinsics &&
        (options.K1.size() != cv::Size(3, 3) || options.K2.size() != cv::Size(3, 3) ||
         options.D1.empty() || options.D2.empty()))
        return R::failure("fixed intrinsics asked for, but K1, D1, K2 and D2 are not all given");
    PreparedSamples prepared = prepareSamples(samples, detector);
    StereoCalibration c;
    c.board = board;
    c.rejected = prepared.rejected;
    std::vector<StereoSample> kept = std::move(prepared.usable);
    auto tooFew = [&](const std::string& when) {
        std::string message = std::to_string(kept.size()) + " usable views " + when +
                              ", at least " + std::to_string(options.minimumViews) + " needed";
        for (const auto& r : c.rejected) message += "\n  rejected " + r.name + ": " + r.reason;
        return R::failure(message);
    };
    if (static_cast<int>(kept.size()) < options.minimumViews)
        return tooFew("of " + std::to_string(samples.size()));
    c.imageSize = kept.front().leftSize;

    cv::Mat perView;
    try {
        if (auto s = solve(board, kept, options, 0.0, 0.45, c, perView); !s)
            return R::failure(s.message());
        std::vector<double> worst;
        for (int i = 0; i < perView.rows; ++i)
            worst.push_back(std::max(perView.at<double>(i, 0), perView.at<double>(i, 1)));
        const double limit =
            std::max(options.outlierFloorPx, options.outlierFactor * median(worst));
        std::vector<StereoSample> inliers;
        for (std::size_t i = 0; i < kept.size(); ++i) {
            if (worst[i] > limit)
                c.rejected.push_back({kept[i].name, "reprojection error " + pixels(worst[i]) +
                                                        " above the outlier limit " +
                                                        pixels(limit)});
            else
                inliers.push_back(kept[i]);
        }
        if (inliers.size() != kept.size()) {
            kept = std::move(inliers);
            if (static_cast<int>(kept.size()) < options.minimumViews)
                return tooFew("after rejecting outliers");
            if (auto s = solve(board, kept, options, 0.45, 0.45, c, perView); !s)
                return R::failure(s.message());
        }
        report(options, 0.92, "rectifying");
        cv::stereoRectify(c.K1, c.D1, c.K2, c.D2, c.imageSize, c.R, c.T, c.R1, c.R2, c.P1, c.P2,
                          c.Q, cv::CALIB_ZERO_DISPARITY, 0.0);
    } catch (const cv::Exception& e) {
        return R::failure(std::string("OpenCV refused the calibration: ") + e.what());
    }

    double sumSquares = 0.0;
    std::size_t corners = 0;
    for (std::size_t i = 0; i < kept.size(); ++i) {
        ViewError v;
        v.name = kept[i].name;
        v.corners = static_cast<int>(kept[i].left.corners.size());
        v.leftPx = perView.at<double>(static_cast<int>(i), 0);
        v.rightPx = perView.at<double>(static_cast<int>(i), 1);
        const EpipolarError e = epipolarError(c, kept[i].left.corners, kept[i].right.corners);
        v.epipolarRmsPx = e.rmsPx;
        v.epipolarMaxPx = e.maxPx;
        sumSquares += e.rmsPx * e.rmsPx * v.corners;
        corners += static_cast<std::size_t>(v.corners);
        c.views.push_back(v);
    }
    c.epipolarRmsPx = corners ? std::sqrt(sumSquares / static_cast<double>(corners)) : 0.0;
    report(options, 1.0, "done");
    return c;
}

EpipolarError epipolarError(const StereoCalibration& c, const std::vector<cv::Point2f>& left,
                            const std::vector<cv::Point2f>& right) {
    EpipolarError e;
    if (left.empty() || left.size() != right.size()) return e;
    std::vector<cv::Point2f> l, r;
    cv::undistortPoints(left, l, c.K1, c.D1, c.R1, c.P1);
    cv::undistortPoints(right, r, c.K2, c.D2, c.R2, c.P2);
    double sum = 0.0;
    for (std::size_t i = 0; i < l.size(); ++i) {
        const double dy = static_cast<double>(l[i].y - r[i].y);
        sum += dy * dy;
        e.maxPx = std::max(e.maxPx, std::abs(dy));
    }
    e.rmsPx = std::sqrt(sum / static_cast<double>(l.size()));
    return e;
}

Result<double> measureSquareSizeMm(const StereoCalibration& c, const BoardDetection& left,
                                   const BoardDetection& right) {
    BoardDetection l = left, r = right;
    if (keepCommonCorners(l, r) < 2) return Result<double>::failure("fewer than 2 common corners");
    std::vector<cv::Point2f> ul, ur;
    cv::undistortPoints(l.corners, ul, c.K1, c.D1, c.R1, c.P1);
    cv::undistortPoints(r.corners, ur, c.K2, c.D2, c.R2, c.P2);
    cv::Mat points4;
    cv::triangulatePoints(c.P1, c.P2, ul, ur, points4);
    points4.convertTo(points4, CV_64F);
    std::map<int, cv::Point3d> byId;
    for (int i = 0; i < points4.cols; ++i) {
        const double w = points4.at<double>(3, i);
        byId[l.ids[static_cast<std::size_t>(i)]] = {points4.at<double>(0, i) / w,
                                                    points4.at<double>(1, i) / w,
                                                    points4.at<double>(2, i) / w};
    }
    const CalibrationBoard& board = c.board;
    const int perRow = board.kind == BoardKind::Chessboard ? board.cols : board.cols - 1;
    double sum = 0.0;
    int n = 0;
    for (const auto& [id, p] : byId) {
        // Right and lower neighbours on the board, when both were seen.
        for (int neighbour : {id % perRow + 1 < perRow ? id + 1 : -1, id + perRow}) {
            const auto it = byId.find(neighbour);
            if (neighbour < 0 || it == byId.end()) continue;
            sum += cv::norm(it->second - p);
            ++n;
        }
    }
    if (n == 0) return Result<double>::failure("no neighbouring corners seen in both images");
    return sum / n;
}

}  // namespace vgr::calib
