#pragma once
// A one-slot, newest-wins mailbox between threads. Producers publish immutable snapshots; a
// consumer reads the newest or waits for one newer than what it has seen. It never queues, so a
// slow consumer drops stale values instead of falling behind. The lock is held only to swap a
// shared_ptr, never during compute.

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>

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

    void publish(Ptr value) {
        const SteadyTime now = std::chrono::steady_clock::now();
        {
            std::lock_guard lock(mutex_);
            value_ = std::move(value);
            ++version_;
            publishedAt_ = now;
        }
        changed_.notify_all();
    }

    Ptr latest() const {
        std::lock_guard lock(mutex_);
        return value_;
    }

    // The newest value and its version (0 = nothing published yet).
    std::pair<Ptr, std::uint64_t> latestWithVersion() const {
        std::lock_guard lock(mutex_);
        return {value_, version_};
    }

    // Waits until a value newer than `seenVersion` is published, or the timeout passes.
    std::pair<Ptr, std::uint64_t> waitNewer(std::uint64_t seenVersion,
                                            std::chrono::milliseconds timeout) const {
        Delivery d = waitNewerDelivery(seenVersion, timeout);
        return {std::move(d.value), d.version};
    }

    // The same wait, with the time the value was published.
    Delivery waitNewerDelivery(std::uint64_t seenVersion, std::chrono::milliseconds timeout) const {
        std::unique_lock lock(mutex_);
        changed_.wait_for(lock, timeout, [&] { return version_ > seenVersion || closed_; });
        return {value_, version_, publishedAt_};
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
        std::lock_guard lock(mutex_);
        value_.reset();
        closed_ = false;
    }

  private:
    mutable std::mutex mutex_;
    mutable std::condition_variable changed_;
    Ptr value_;
    std::uint64_t version_ = 0;
    SteadyTime publishedAt_;
    bool closed_ = false;
};

}  // namespace vgr
