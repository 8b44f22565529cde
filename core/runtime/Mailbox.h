#pragma once
// A newest-wins mailbox between threads. Producers publish immutable snapshots; a consumer
// reads the newest or waits for one newer than what it has seen. It never grows: a slow consumer
// drops stale values instead of falling ever further behind. It may keep the last few values
// (`keep`, fixed when it is made) for a consumer that takes each in turn (waitNext): one that
// stalls for a moment (a frame's perception, a descheduled CPU) then catches up without losing
// any. The lock is held only to swap a shared_ptr, never during compute.

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

namespace vgr {

template <class T>
class Mailbox {
  public:
    using Ptr = std::shared_ptr<const T>;
    using SteadyTime = std::chrono::steady_clock::time_point;

    // A value as a consumer takes it: with its version and when it was published (the steady
    // clock), so the consumer can tell how long it lay here.
    struct Delivery {
        Ptr value;
        std::uint64_t version = 0;
        SteadyTime publishedAt;
    };

    // Keeps the newest `keep` values (at least one).
    explicit Mailbox(std::size_t keep = 1) : kept_(std::max<std::size_t>(keep, 1)) {}

    void publish(Ptr value) {
        const SteadyTime now = std::chrono::steady_clock::now();
        Ptr dropped;  // the value that falls out is released outside the lock
        {
            std::lock_guard lock(mutex_);
            ++version_;
            Delivery& slot = slotOf(version_);
            dropped = std::move(slot.value);
            slot = {std::move(value), version_, now};
        }
        changed_.notify_all();
    }

    Ptr latest() const {
        std::lock_guard lock(mutex_);
        return newest().value;
    }

    // The newest value and its version (0 = nothing published yet).
    std::pair<Ptr, std::uint64_t> latestWithVersion() const {
        std::lock_guard lock(mutex_);
        return {newest().value, version_};
    }

    // Waits until a value newer than `seenVersion` is published, or the timeout passes.
    std::pair<Ptr, std::uint64_t> waitNewer(std::uint64_t seenVersion,
                                            std::chrono::milliseconds timeout) const {
        std::unique_lock lock(mutex_);
        changed_.wait_for(lock, timeout, [&] { return version_ > seenVersion || closed_; });
        return {newest().value, version_};
    }

    // Waits for the value after `seenVersion`: the oldest kept one newer than it (the newest
    // when the mailbox keeps one). A gap between `seenVersion` and the returned version is
    // what fell out of the mailbox before the consumer came. Without anything newer within the
    // timeout, the newest (version <= seenVersion).
    Delivery waitNext(std::uint64_t seenVersion, std::chrono::milliseconds timeout) const {
        std::unique_lock lock(mutex_);
        changed_.wait_for(lock, timeout, [&] { return version_ > seenVersion || closed_; });
        if (version_ <= seenVersion) return newest();
        const std::uint64_t oldestKept = version_ >= kept_.size() ? version_ - kept_.size() + 1 : 1;
        return kept_[std::max(seenVersion + 1, oldestKept) % kept_.size()];
    }

    // Wakes every waiter, for shutdown.
    void close() {
        {
            std::lock_guard lock(mutex_);
            closed_ = true;
        }
        changed_.notify_all();
    }

    void reset() {
        std::vector<Ptr> released;  // released outside the lock
        released.reserve(kept_.size());
        {
            std::lock_guard lock(mutex_);
            for (Delivery& slot : kept_) released.push_back(std::move(slot.value));
            closed_ = false;
        }
    }

  private:
    Delivery& slotOf(std::uint64_t version) { return kept_[version % kept_.size()]; }
    const Delivery& newest() const { return kept_[version_ % kept_.size()]; }

    mutable std::mutex mutex_;
    mutable std::condition_variable changed_;
    std::vector<Delivery> kept_;  // a ring: version v in slot v % size
    std::uint64_t version_ = 0;
    bool closed_ = false;
};

}  // namespace vgr
