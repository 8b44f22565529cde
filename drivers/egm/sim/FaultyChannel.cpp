#include "drivers/egm/sim/FaultyChannel.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace vgr::egm {

bool FaultSettings::any() const {
    return lossRate > 0 || burstEveryS > 0 || delayS > 0 || jitterS > 0 || duplicateRate > 0 ||
           reorderRate > 0 || truncateRate > 0 || bitFlipRate > 0 || oversizeRate > 0 ||
           wrongFieldsRate > 0;
}

bool parseFaultSettings(const std::string& text, FaultSettings& out, std::string& error) {
    FaultSettings f;
    std::stringstream items(text);
    std::string item;
    while (std::getline(items, item, ',')) {
        if (item.empty()) continue;
        const auto eq = item.find('=');
        if (eq == std::string::npos) {
            error = "fault '" + item + "': expected NAME=VALUE";
            return false;
        }
        const std::string name = item.substr(0, eq), value = item.substr(eq + 1);
        double v = 0.0;
        std::size_t used = 0;
        try {
            v = std::stod(value, &used);
        } catch (...) {
            used = 0;
        }
        if (used != value.size() || !std::isfinite(v) || v < 0.0) {
            error = "fault '" + item + "': the value must be a number >= 0";
            return false;
        }
        const bool isRate =
            name != "delay" && name != "jitter" && name != "burst-every" && name != "burst";
        if (isRate && v > 1.0) {
            error = "fault '" + item + "': a rate is a fraction from 0 to 1";
            return false;
        }
        if (name == "loss")
            f.lossRate = v;
        else if (name == "burst-every")
            f.burstEveryS = v;
        else if (name == "burst")
            f.burstLengthS = v;
        else if (name == "delay")
            f.delayS = v;
        else if (name == "jitter")
            f.jitterS = v;
        else if (name == "dup")
            f.duplicateRate = v;
        else if (name == "reorder")
            f.reorderRate = v;
        else if (name == "truncate")
            f.truncateRate = v;
        else if (name == "flip")
            f.bitFlipRate = v;
        else if (name == "oversize")
            f.oversizeRate = v;
        else if (name == "fields")
            f.wrongFieldsRate = v;
        else {
            error = "fault '" + name +
                    "' is unknown (loss, burst-every, burst, delay, jitter, dup, reorder, "
                    "truncate, flip, oversize, fields)";
            return false;
        }
    }
    out = f;
    return true;
}

FaultyChannel::FaultyChannel(FaultSettings settings, std::uint64_t seed)
    : settings_(settings), rng_(seed) {}

bool FaultyChannel::chance(double p) {
    return p > 0.0 && std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < p;
}

void FaultyChannel::enqueue(Bytes bytes, double dueS) {
    Queued q{dueS, order_++, std::move(bytes)};
    const auto at =
        std::upper_bound(queue_.begin(), queue_.end(), q, [](const auto& a, const auto& b) {
            return a.dueS < b.dueS || (a.dueS == b.dueS && a.order < b.order);
        });
    queue_.insert(at, std::move(q));
}

void FaultyChannel::submit(std::span<const std::uint8_t> datagram, double nowS,
                           const std::function<std::vector<Bytes>()>& wrongFields) {
    ++counters_.submitted;
    const bool inBurst = settings_.burstEveryS > 0.0 &&
                         std::fmod(nowS, settings_.burstEveryS) < settings_.burstLengthS;
    auto delay = [&] {
        return nowS + settings_.delayS +
               (settings_.jitterS > 0.0
                    ? std::uniform_real_distribution<double>(0.0, settings_.jitterS)(rng_)
                    : 0.0);
    };
    if (inBurst || chance(settings_.lossRate)) {
        ++counters_.lost;
    } else {
        Bytes bytes(datagram.begin(), datagram.end());
        if (heldBack_) {
            // The held-back datagram goes out right after this one: the pair arrives swapped.
            const double due = delay();
            enqueue(bytes, due);
            enqueue(std::move(*heldBack_), due);
            heldBack_.reset();
        } else if (chance(settings_.reorderRate)) {
            ++counters_.reordered;
            heldBack_ = bytes;
        } else {
            const double due = delay();
            if (chance(settings_.duplicateRate)) {
                ++counters_.duplicated;
                enqueue(bytes, due);
            }
            enqueue(std::move(bytes), due);
        }
    }
    const double due = delay();
    if (chance(settings_.truncateRate) && datagram.size() > 1) {
        ++counters_.truncated;
        const auto n = std::uniform_int_distribution<std::size_t>(0, datagram.size() - 1)(rng_);
        enqueue(Bytes(datagram.begin(), datagram.begin() + static_cast<std::ptrdiff_t>(n)), due);
    }
    if (chance(settings_.bitFlipRate) && !datagram.empty()) {
        ++counters_.bitFlipped;
        Bytes b(datagram.begin(), datagram.end());
        const int flips = std::uniform_int_distribution<int>(1, 8)(rng_);
        for (int i = 0; i < flips; ++i) {
            const auto bit = std::uniform_int_distribution<std::size_t>(0, b.size() * 8 - 1)(rng_);
            b[bit / 8] ^= static_cast<std::uint8_t>(1u << (bit % 8));
        }
        enqueue(std::move(b), due);
    }
    if (chance(settings_.oversizeRate)) {
        ++counters_.oversized;
        Bytes b(datagram.begin(), datagram.end());
        b.resize(std::uniform_int_distribution<std::size_t>(8000, 60000)(rng_),
                 static_cast<std::uint8_t>(rng_()));
        enqueue(std::move(b), due);
    }
    if (wrongFields && chance(settings_.wrongFieldsRate)) {
        auto variants = wrongFields();
        if (!variants.empty()) {
            ++counters_.wrongFields;
            const auto k = std::uniform_int_distribution<std::size_t>(0, variants.size() - 1)(rng_);
            enqueue(std::move(variants[k]), due);
        }
    }
}

void FaultyChannel::release(double nowS,
                            const std::function<void(std::span<const std::uint8_t>)>& send) {
    while (!queue_.empty() && queue_.front().dueS <= nowS) {
        Bytes b = std::move(queue_.front().bytes);
        queue_.pop_front();
        send(b);
    }
}

double FaultyChannel::nextDueS() const {
    return queue_.empty() ? std::numeric_limits<double>::infinity() : queue_.front().dueS;
}

}  // namespace vgr::egm
