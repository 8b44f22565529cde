#pragma once
// One direction of a bad network between the EGM controller and the sensor: loses, delays,
// duplicates and reorders datagrams, and adds corrupted ones (truncated, bit-flipped,
// oversized, valid protobuf with wrong or missing fields). The virtual controller puts one on
// each direction; with default settings it passes every datagram through untouched.
// Single-threaded (the controller's thread owns it); deterministic for a seed.

#include <cstdint>
#include <deque>
#include <functional>
#include <optional>
#include <random>
#include <span>
#include <string>
#include <vector>

namespace vgr::egm {

struct FaultSettings {
    double lossRate = 0.0;        // each datagram independently
    double burstEveryS = 0.0;     // every this long (0: never) ...
    double burstLengthS = 0.100;  // ... everything is lost for this long
    double delayS = 0.0;          // each datagram is delayed by delay + uniform(0, jitter)
    double jitterS = 0.0;
    double duplicateRate = 0.0;  // sent twice
    double reorderRate = 0.0;    // held back behind the next datagram
    // Extra datagrams, each after a valid one with this probability:
    double truncateRate = 0.0;     // a prefix of it
    double bitFlipRate = 0.0;      // it with 1-8 random bits flipped
    double oversizeRate = 0.0;     // it padded to 8-60 kB
    double wrongFieldsRate = 0.0;  // a valid protobuf message with wrong or missing fields
    bool any() const;
};

// "loss=0.1,delay=0.005,jitter=0.015,dup=0.05,reorder=0.05,truncate=0.1,flip=0.1,
// oversize=0.05,fields=0.1,burst-every=2,burst=0.1", or why not.
bool parseFaultSettings(const std::string& text, FaultSettings& out, std::string& error);

class FaultyChannel {
  public:
    using Bytes = std::vector<std::uint8_t>;
    FaultyChannel(FaultSettings settings, std::uint64_t seed);

    // A datagram to send at `nowS`; `wrongFields` makes the malformed-but-valid-protobuf
    // variants of it (the caller knows the message type).
    void submit(std::span<const std::uint8_t> datagram, double nowS,
                const std::function<std::vector<Bytes>()>& wrongFields = {});
    // Hands every datagram due at `nowS` to `send`, in order.
    void release(double nowS, const std::function<void(std::span<const std::uint8_t>)>& send);
    // When the next queued datagram is due (+inf if none).
    double nextDueS() const;

    struct Counters {
        std::uint64_t submitted = 0, lost = 0, duplicated = 0, reordered = 0, truncated = 0,
                      bitFlipped = 0, oversized = 0, wrongFields = 0;
    };
    const Counters& counters() const { return counters_; }

  private:
    struct Queued {
        double dueS;
        std::uint64_t order;
        Bytes bytes;
    };
    bool chance(double p);
    void enqueue(Bytes bytes, double dueS);

    FaultSettings settings_;
    std::mt19937_64 rng_;
    std::deque<Queued> queue_;  // sorted by (dueS, order)
    std::uint64_t order_ = 0;
    std::optional<Bytes> heldBack_;
    Counters counters_;
};

}  // namespace vgr::egm
