#include "core/calibration/CalibrationBoard.h"

#include <cmath>
#include <cstdio>
#include <regex>

namespace vgr::calib {

int CalibrationBoard::cornerCount() const {
    return kind == BoardKind::Chessboard ? cols * rows : (cols - 1) * (rows - 1);
}

cv::Point3f CalibrationBoard::cornerPoint(int id) const {
    const int perRow = kind == BoardKind::Chessboard ? cols : cols - 1;
    // A ChArUco board's first inner corner is one square in from its outer edge; a chessboard's
    // corners are counted from its first inner corner. Both put that corner at the origin.
    const double x = static_cast<double>(id % perRow) * squareMm;
    const double y = static_cast<double>(id / perRow) * squareMm;
    return {static_cast<float>(x), static_cast<float>(y), 0.0f};
}

std::vector<cv::Point3f> CalibrationBoard::cornerPoints(const std::vector<int>& ids) const {
    std::vector<cv::Point3f> points;
    points.reserve(ids.size());
    for (int id : ids) points.push_back(cornerPoint(id));
    return points;
}

std::vector<cv::Point3f> CalibrationBoard::allCornerPoints() const {
    std::vector<cv::Point3f> points;
    points.reserve(static_cast<std::size_t>(cornerCount()));
    for (int id = 0; id < cornerCount(); ++id) points.push_back(cornerPoint(id));
    return points;
}

cv::Size2d CalibrationBoard::patternSizeMm() const {
    if (kind == BoardKind::Chessboard) return {(cols + 1) * squareMm, (rows + 1) * squareMm};
    return {cols * squareMm, rows * squareMm};
}

std::string CalibrationBoard::describe() const {
    char text[160];
    if (kind == BoardKind::Chessboard)
        std::snprintf(text, sizeof text, "chessboard %dx%d inner corners, %.3g mm squares", cols,
                      rows, squareMm);
    else
        std::snprintf(text, sizeof text, "ChArUco %dx%d squares, %.3g mm squares, %.3g mm markers",
                      cols, rows, squareMm, markerMm);
    return text;
}

Status validate(const CalibrationBoard& board, const std::string& what) {
    const int minimum = board.kind == BoardKind::Chessboard ? 2 : 3;
    if (board.cols < minimum || board.rows < minimum || board.cols > 100 || board.rows > 100)
        return Status::failure(what + ": " + std::to_string(board.cols) + "x" +
                               std::to_string(board.rows) + " is not a usable board (each side " +
                               std::to_string(minimum) + " to 100)");
    // A square board has no orientation: its corner order could flip by 90 degrees per view.
    if (board.kind == BoardKind::Chessboard && board.cols == board.rows)
        return Status::failure(what + ": a square chessboard (" + std::to_string(board.cols) + "x" +
                               std::to_string(board.rows) +
                               ") is ambiguous in orientation; use one with COLS != ROWS");
    if (!(std::isfinite(board.squareMm) && board.squareMm > 0.0 && board.squareMm <= 1000.0))
        return Status::failure(what + ": square size " + std::to_string(board.squareMm) +
                               " mm is out of range (above 0, at most 1000)");
    if (board.kind == BoardKind::Charuco &&
        !(std::isfinite(board.markerMm) && board.markerMm > 0.0 && board.markerMm < board.squareMm))
        return Status::failure(what + ": ChArUco marker size " + std::to_string(board.markerMm) +
                               " mm must be above 0 and below the square size");
    return Status::success();
}

Result<cv::Size> parseBoardSize(const std::string& text) {
    static const std::regex pattern(R"(^\s*(\d{1,3})\s*[xX]\s*(\d{1,3})\s*$)");
    std::smatch m;
    if (!std::regex_match(text, m, pattern))
        return Result<cv::Size>::failure("'" + text + "': expected COLSxROWS, e.g. 9x6");
    return cv::Size(std::stoi(m[1].str()), std::stoi(m[2].str()));
}

}  // namespace vgr::calib
