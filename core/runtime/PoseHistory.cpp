#include "core/runtime/PoseHistory.h"

#include <Eigen/Geometry>

namespace vgr {

PoseHistory::PoseHistory(std::size_t capacity) : ring_(capacity < 2 ? 2 : capacity) {}

void PoseHistory::push(double timeS, const Pose& pose) {
    std::lock_guard lock(mutex_);
    if (count_ > 0 && timeS < fromNewest(0).timeS) return;
    ring_[head_] = Sample{timeS, pose};
    head_ = (head_ + 1) % ring_.size();
    if (count_ < ring_.size()) ++count_;
}

const PoseHistory::Sample& PoseHistory::fromNewest(std::size_t k) const {
    return ring_[(head_ + ring_.size() - 1 - k) % ring_.size()];
}

std::optional<Pose> PoseHistory::at(double timeS) const {
    std::lock_guard lock(mutex_);
    if (count_ == 0) return std::nullopt;
    const Sample& newest = fromNewest(0);
    if (timeS >= newest.timeS) return newest.pose;
    for (std::size_t k = 1; k < count_; ++k) {
        const Sample& older = fromNewest(k);
        if (older.timeS > timeS) continue;
        const Sample& newer = fromNewest(k - 1);
        const double span = newer.timeS - older.timeS;
        const double a = span > 0.0 ? (timeS - older.timeS) / span : 1.0;
        Pose p = Pose::Identity();
        p.translation() = (1.0 - a) * older.pose.translation() + a * newer.pose.translation();
        const Eigen::Quaterniond q0(older.pose.linear()), q1(newer.pose.linear());
        p.linear() = q0.slerp(a, q1).toRotationMatrix();
        return p;
    }
    return std::nullopt;
}

bool PoseHistory::empty() const {
    std::lock_guard lock(mutex_);
    return count_ == 0;
}

void PoseHistory::clear() {
    std::lock_guard lock(mutex_);
    head_ = 0;
    count_ = 0;
}

}  // namespace vgr
