#include "core/perception/RowRuns.h"

#include <algorithm>
#include <cstring>

namespace vgr {

namespace {

// Column of the first byte at or after `c` that differs from `value` (0 or nonzero), or `cols`.
// Masks are mostly long stretches of 0 or of 255: eight bytes are compared at a time.
int skipWhile(const std::uint8_t* row, int c, int cols, bool foreground) {
    const std::uint64_t all = foreground ? ~std::uint64_t{0} : 0;
    // A word can be skipped whole only when every byte is exactly 0 (background) or exactly
    // 255 (foreground); other nonzero bytes are foreground too and are checked one by one.
    while (c + 8 <= cols) {
        std::uint64_t w;
        std::memcpy(&w, row + c, sizeof w);
        if (w != all) break;
        c += 8;
    }
    while (c < cols && (row[c] != 0) == foreground) ++c;
    return c;
}

}  // namespace

void RowRuns::reset(cv::Size imageSize) {
    size = imageSize;
    runs.clear();
    rowFirst.assign(static_cast<std::size_t>(std::max(imageSize.height, 0)) + 1, 0);
}

void RowRuns::appendRow(int row, const std::uint8_t* maskRow) {
    beginRow(row);
    const int cols = size.width;
    int c = 0;
    while (c < cols) {
        c = skipWhile(maskRow, c, cols, false);
        if (c == cols) break;
        const int begin = c;
        c = skipWhile(maskRow, c, cols, true);
        runs.push_back({row, begin, c});
    }
    endRow(row);
}

void RowRuns::encode(const cv::Mat& mask) {
    CV_Assert(mask.type() == CV_8UC1);
    reset(mask.size());
    for (int r = 0; r < mask.rows; ++r) appendRow(r, mask.ptr<std::uint8_t>(r));
}

int RowRuns::pixelCount() const {
    int n = 0;
    for (const Run& r : runs) n += r.end - r.begin;
    return n;
}

}  // namespace vgr
