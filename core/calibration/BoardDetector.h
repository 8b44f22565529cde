#pragma once
// Finds the board's corners in one image, to sub-pixel accuracy. A chessboard is found whole or
// not at all; a ChArUco board gives whichever corners are framed by detected markers.

#include "core/calibration/CalibrationBoard.h"

#include <opencv2/core/mat.hpp>

#include <memory>
#include <string>
#include <vector>

namespace vgr::calib {

struct BoardDetection {
    std::vector<cv::Point2f> corners;  // pixels
    std::vector<int> ids;              // corner ids on the board, same order as `corners`
    std::string problem;               // why nothing usable was found (empty when found)
    bool found() const { return problem.empty() && !corners.empty(); }
};

class BoardDetector {
  public:
    explicit BoardDetector(const CalibrationBoard& board);
    ~BoardDetector();
    BoardDetector(BoardDetector&&) noexcept;
    BoardDetector& operator=(BoardDetector&&) noexcept;

    const CalibrationBoard& board() const { return board_; }
    // `image`: 8-bit grey or BGR.
    BoardDetection detect(const cv::Mat& image) const;
    // Fewest corners a view must give to constrain a camera pose.
    int minimumCorners() const;

  private:
    BoardDetection detectChessboard(const cv::Mat& grey) const;
    BoardDetection detectCharuco(const cv::Mat& grey) const;

    CalibrationBoard board_;
    struct Charuco;
    std::unique_ptr<Charuco> charuco_;
};

// Keeps only the corners both detections share, in the same id order (for stereo pairs and for
// ChArUco boards seen partly). Returns how many were kept.
std::size_t keepCommonCorners(BoardDetection& left, BoardDetection& right);

}  // namespace vgr::calib
