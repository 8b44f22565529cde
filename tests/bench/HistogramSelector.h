#pragma once
// The k-th smallest of a set of distances: the value std::nth_element would put at index k,
// found by a histogram of the values' leading bits and a selection inside the one bin that holds
// rank k (the bit patterns of non-negative floats sort as the floats do, so the bin is exact).
// The plane fit used it before std::nth_element; the benchmark keeps it as the baseline of its
// "plane-fit median" row, and checks that both give the same value. Buffers are reused.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace vgr::bench {

class HistogramSelector {
  public:
    // `values` is not modified. With a negative or NaN value among them (never for distances),
    // falls back to std::nth_element on a copy, with its result. Requires k < values.size().
    float kth(const std::vector<float>& values, std::size_t k);

  private:
    std::vector<std::uint32_t> histogram_;
    std::vector<float> bin_;
};

}  // namespace vgr::bench
