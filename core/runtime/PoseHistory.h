#pragma once
// A short history of the robot's tool pose, so a frame can be paired with the camera pose at its
// capture time (the camera moves with the robot; a frame 40 ms old was taken from elsewhere).
// Fixed capacity, no allocation after construction: safe in the control tick. Thread-safe: the
// control thread pushes while the tracker thread looks up capture-time poses.

#include "core/geometry/Pose.h"

#include <mutex>
#include <optional>
#include <vector>

namespace vgr {

class PoseHistory {
  public:
    explicit PoseHistory(std::size_t capacity = 512);

    void push(double timeS, const Pose& pose);  // times must not go backwards
    // Interpolated pose at `timeS` (linear in translation, slerp in rotation); clamped to the
    // newest sample when slightly in the future; empty when older than the history or empty.
    std::optional<Pose> at(double timeS) const;
    void clear();
    bool empty() const;

  private:
    struct Sample {
        double timeS = 0.0;
        Pose pose = Pose::Identity();
    };
    const Sample& fromNewest(std::size_t k) const;  // k = 0 is the newest
    mutable std::mutex mutex_;
    std::vector<Sample> ring_;
    std::size_t head_ = 0;  // index of the next write
    std::size_t count_ = 0;
};

}  // namespace vgr
