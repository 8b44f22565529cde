#include "core/perception/YawRateFit.h"

#include <cmath>
#include <numbers>

namespace vgr {

namespace {

// The window: long enough for a slope out of a few tenths of a degree of noise at 15-30 frames
// per second, short enough to follow a change of rate (a turntable that starts or stops).
constexpr double kWindowS = 0.5;
constexpr std::size_t kMinSamples = 6;
constexpr double kMinSpanS = 0.2;
// A newer clean view is due within a few frames; a longer gap is a hide, and the rate before
// it is not the rate after it.
constexpr double kMaxAgeS = 0.15;
// Significance: the slope beyond this many of its standard errors.
constexpr double kSignificance = 3.0;

double wrapPi(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

}  // namespace

void YawRateFit::reset() {
    samples_.clear();
    cameraTurnRad_ = 0.0;
}

void YawRateFit::cameraTurned(double deltaRad) {
    if (std::isfinite(deltaRad)) cameraTurnRad_ += deltaRad;
}

void YawRateFit::add(double timeS, double yawRad) {
    if (!std::isfinite(timeS) || !std::isfinite(yawRad)) return;
    if (!samples_.empty() && timeS <= samples_.back().timeS) return;
    double own = yawRad - cameraTurnRad_;
    // Continuous with the previous sample: within half a turn of it.
    if (!samples_.empty()) own = samples_.back().yawRad + wrapPi(own - samples_.back().yawRad);
    samples_.push_back({timeS, own});
    while (samples_.front().timeS < timeS - kWindowS) samples_.pop_front();
}

std::optional<double> YawRateFit::rateRadS(double nowS) const {
    const std::size_t n = samples_.size();
    if (n < kMinSamples || !(nowS - samples_.back().timeS <= kMaxAgeS)) return std::nullopt;
    if (samples_.back().timeS - samples_.front().timeS < kMinSpanS) return std::nullopt;
    double meanT = 0.0, meanY = 0.0;
    for (const Sample& s : samples_) {
        meanT += s.timeS;
        meanY += s.yawRad;
    }
    meanT /= static_cast<double>(n);
    meanY /= static_cast<double>(n);
    double stt = 0.0, sty = 0.0;
    for (const Sample& s : samples_) {
        stt += (s.timeS - meanT) * (s.timeS - meanT);
        sty += (s.timeS - meanT) * (s.yawRad - meanY);
    }
    if (!(stt > 0.0)) return std::nullopt;
    const double slope = sty / stt;
    double residual2 = 0.0;
    for (const Sample& s : samples_) {
        const double r = s.yawRad - (meanY + slope * (s.timeS - meanT));
        residual2 += r * r;
    }
    const double slopeSigma = std::sqrt(residual2 / static_cast<double>(n - 2) / stt);
    if (!std::isfinite(slope) || std::abs(slope) <= kSignificance * slopeSigma) return std::nullopt;
    return slope;
}

}  // namespace vgr
