#pragma once
// A printed high-contrast pattern: a grid of random grey blocks drawn from a seed, so objects
// with the same seed look identical, as the paper's printed plates do. Neighbouring blocks that
// happen to be close in grey give low local contrast, where stereo matching finds no depth.

#include <cstdint>
#include <vector>

namespace vgr::sim {

class PrintedPattern {
  public:
    // Covers `lengthMm` x `widthMm` centred on the origin, in square blocks of `blockMm`.
    PrintedPattern(int seed, double lengthMm, double widthMm, double blockMm = 3.0);

    // Reflectance in [0, 1] at (x, y) mm from the centre; outside the print it repeats.
    float albedo(double xMm, double yMm) const {
        long ix = static_cast<long>((xMm + halfLength_) * inverseBlock_);
        long iy = static_cast<long>((yMm + halfWidth_) * inverseBlock_);
        ix = ((ix % columns_) + columns_) % columns_;
        iy = ((iy % rows_) + rows_) % rows_;
        return blocks_[static_cast<std::size_t>(iy * columns_ + ix)];
    }

  private:
    double halfLength_;
    double halfWidth_;
    double inverseBlock_;
    long columns_;
    long rows_;
    std::vector<float> blocks_;
};

}  // namespace vgr::sim
