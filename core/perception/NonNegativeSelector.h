#pragma once
// The k-th smallest of a set of distances: the value std::nth_element would put at index k,
// found by a histogram of the values' leading bits and a selection inside the one bin that holds
// rank k. The bit patterns of non-negative floats sort as the floats do, so the bin is exact;
// on a plane fit's few thousand distances this is several times faster than nth_element over
// all of them (tests compare the two). Buffers are reused.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace vgr {

class NonNegativeSelector {
  public:
    // `values` is not modified. With a negative or NaN value among them (never for distances),
    // falls back to std::nth_element on a copy, with its result. Requires k < values.size().
    float kth(const std::vector<float>& values, std::size_t k);

  private:
    std::vector<std::uint32_t> histogram_;
    std::vector<float> bin_;
};

}  // namespace vgr
