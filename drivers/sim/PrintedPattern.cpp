#include "drivers/sim/PrintedPattern.h"

#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>

namespace vgr::sim {

PrintedPattern::PrintedPattern(int seed, double lengthMm, double widthMm, double blockMm)
    : halfLength_(0.5 * lengthMm),
      halfWidth_(0.5 * widthMm),
      inverseBlock_(1.0 / blockMm),
      columns_(std::max(1L, static_cast<long>(std::ceil(lengthMm / blockMm)))),
      rows_(std::max(1L, static_cast<long>(std::ceil(widthMm / blockMm)))) {
    // The pattern depends on the seed only, through cv::RNG, which gives the same sequence on
    // every platform.
    cv::RNG rng(0x5eed0000ULL + static_cast<std::uint64_t>(seed));
    blocks_.resize(static_cast<std::size_t>(columns_ * rows_));
    for (auto& b : blocks_) b = static_cast<float>(rng.uniform(0.06, 0.94));
}

}  // namespace vgr::sim
