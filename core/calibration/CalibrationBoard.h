#pragma once
// The calibration target: a printed chessboard (counted by its inner corners, as OpenCV does) or
// a ChArUco board (counted by its squares; its inner corners carry ids, so a partly visible
// board still gives corners that can be matched between views and cameras).

#include "core/common/Status.h"

#include <opencv2/core/types.hpp>

#include <string>
#include <vector>

namespace vgr::calib {

enum class BoardKind { Chessboard, Charuco };

struct CalibrationBoard {
    BoardKind kind = BoardKind::Chessboard;
    // Chessboard: inner corners per row (cols) and per column (rows). ChArUco: squares.
    int cols = 9;
    int rows = 6;
    double squareMm = 25.0;
    double markerMm = 0.0;  // ChArUco only: side of the ArUco marker inside a white square
    int dictionary = 0;     // ChArUco only: cv::aruco::PREDEFINED_DICTIONARY_NAME value

    // Corners the board has: cols x rows for a chessboard, (cols-1) x (rows-1) for ChArUco.
    int cornerCount() const;
    // The corner with this id on the board plane (z = 0), mm. Ids run row by row.
    cv::Point3f cornerPoint(int id) const;
    std::vector<cv::Point3f> cornerPoints(const std::vector<int>& ids) const;
    std::vector<cv::Point3f> allCornerPoints() const;
    // Extent of the printed pattern (outer squares included), mm.
    cv::Size2d patternSizeMm() const;
    std::string describe() const;  // "chessboard 9x6 inner corners, 25 mm squares"
};

// Checks the board's numbers; the message names `what` (e.g. "--board") and the problem.
Status validate(const CalibrationBoard& board, const std::string& what);
// "COLSxROWS", e.g. "9x6" (inner corners of a chessboard, or squares of a ChArUco board).
Result<cv::Size> parseBoardSize(const std::string& text);

}  // namespace vgr::calib
