#include "core/calibration/BoardDetector.h"

#include <opencv2/aruco/charuco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <map>

namespace vgr::calib {

struct BoardDetector::Charuco {
    cv::Ptr<cv::aruco::Dictionary> dictionary;
    cv::Ptr<cv::aruco::CharucoBoard> board;
    cv::Ptr<cv::aruco::DetectorParameters> parameters;
};

BoardDetector::BoardDetector(const CalibrationBoard& board) : board_(board) {
    if (board_.kind == BoardKind::Charuco) {
        charuco_ = std::make_unique<Charuco>();
        charuco_->dictionary = cv::aruco::getPredefinedDictionary(board_.dictionary);
        charuco_->board = cv::aruco::CharucoBoard::create(
            board_.cols, board_.rows, static_cast<float>(board_.squareMm),
            static_cast<float>(board_.markerMm), charuco_->dictionary);
        charuco_->parameters = cv::aruco::DetectorParameters::create();
        charuco_->parameters->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
    }
}

BoardDetector::~BoardDetector() = default;
BoardDetector::BoardDetector(BoardDetector&&) noexcept = default;
BoardDetector& BoardDetector::operator=(BoardDetector&&) noexcept = default;

int BoardDetector::minimumCorners() const {
    // A whole chessboard or, for ChArUco, enough corners that a bad id cannot dominate.
    return board_.kind == BoardKind::Chessboard ? board_.cornerCount()
                                                : std::max(6, board_.cornerCount() / 4);
}

BoardDetection BoardDetector::detect(const cv::Mat& image) const {
    if (image.empty()) return BoardDetection{{}, {}, "empty image"};
    cv::Mat grey;
    if (image.channels() == 1)
        grey = image;
    else
        cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
    if (grey.depth() != CV_8U) grey.convertTo(grey, CV_8U);
    return board_.kind == BoardKind::Chessboard ? detectChessboard(grey) : detectCharuco(grey);
}

BoardDetection BoardDetector::detectChessboard(const cv::Mat& grey) const {
    BoardDetection d;
    const cv::Size pattern(board_.cols, board_.rows);
    const bool found = cv::findChessboardCorners(
        grey, pattern, d.corners, cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE);
    if (!found) {
        d.corners.clear();
        d.problem = "no " + std::to_string(board_.cols) + "x" + std::to_string(board_.rows) +
                    " chessboard found";
        return d;
    }
    // The refinement window must stay inside one square; squares in the image are at least
    // about as wide as the distance between neighbouring corners.
    double spacing = 1e9;
    for (int r = 0; r < board_.rows; ++r)
        for (int c = 0; c + 1 < board_.cols; ++c) {
            const auto& a = d.corners[static_cast<std::size_t>(r * board_.cols + c)];
            const auto& b = d.corners[static_cast<std::size_t>(r * board_.cols + c + 1)];
            spacing = std::min(spacing, static_cast<double>(cv::norm(a - b)));
        }
    const int half = std::clamp(static_cast<int>(spacing * 0.4), 2, 11);
    cv::cornerSubPix(grey, d.corners, cv::Size(half, half), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 50, 0.001));
    d.ids.resize(d.corners.size());
    for (std::size_t i = 0; i < d.ids.size(); ++i) d.ids[i] = static_cast<int>(i);
    return d;
}

BoardDetection BoardDetector::detectCharuco(const cv::Mat& grey) const {
    BoardDetection d;
    std::vector<int> markerIds;
    std::vector<std::vector<cv::Point2f>> markerCorners;
    cv::aruco::detectMarkers(grey, charuco_->dictionary, markerCorners, markerIds,
                             charuco_->parameters);
    if (markerIds.empty()) {
        d.problem = "no ChArUco markers found";
        return d;
    }
    cv::Mat corners, ids;
    cv::aruco::interpolateCornersCharuco(markerCorners, markerIds, grey, charuco_->board, corners,
                                         ids);
    if (ids.empty() || ids.total() < static_cast<std::size_t>(minimumCorners())) {
        d.problem = "only " + std::to_string(ids.total()) + " ChArUco corners found (at least " +
                    std::to_string(minimumCorners()) + " needed)";
        return d;
    }
    d.corners.assign(corners.begin<cv::Point2f>(), corners.end<cv::Point2f>());
    d.ids.assign(ids.begin<int>(), ids.end<int>());
    return d;
}

std::size_t keepCommonCorners(BoardDetection& left, BoardDetection& right) {
    std::map<int, cv::Point2f> rightById;
    for (std::size_t i = 0; i < right.ids.size(); ++i) rightById[right.ids[i]] = right.corners[i];
    BoardDetection l, r;
    for (std::size_t i = 0; i < left.ids.size(); ++i) {
        const auto it = rightById.find(left.ids[i]);
        if (it == rightById.end()) continue;
        l.ids.push_back(left.ids[i]);
        l.corners.push_back(left.corners[i]);
        r.ids.push_back(it->first);
        r.corners.push_back(it->second);
    }
    left.corners = std::move(l.corners);
    left.ids = std::move(l.ids);
    right.corners = std::move(r.corners);
    right.ids = std::move(r.ids);
    return left.ids.size();
}

}  // namespace vgr::calib
