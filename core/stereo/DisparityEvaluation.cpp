#include "core/stereo/DisparityEvaluation.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <filesystem>
#include <limits>

namespace vgr::stereo {

DisparityFigures evaluateDisparity(const cv::Mat& disparityPx, const cv::Mat& valid,
                                   const cv::Mat& truthPx, const cv::Mat& judge) {
    DisparityFigures f;
    long bad1 = 0, bad2 = 0;
    double errorSum = 0.0;
    for (int v = 0; v < truthPx.rows; ++v) {
        const float* t = truthPx.ptr<float>(v);
        const float* d = disparityPx.ptr<float>(v);
        const std::uint8_t* ok = valid.ptr<std::uint8_t>(v);
        const std::uint8_t* in = judge.empty() ? nullptr : judge.ptr<std::uint8_t>(v);
        for (int u = 0; u < truthPx.cols; ++u) {
            if (!(t[u] > 0.0f) || !std::isfinite(t[u]) || (in && !in[u])) continue;
            ++f.judged;
            if (!ok[u]) {
                ++bad1;
                ++bad2;
                continue;
            }
            ++f.matched;
            const double e = std::abs(static_cast<double>(d[u]) - t[u]);
            errorSum += e;
            if (e > 1.0) ++bad1;
            if (e > 2.0) ++bad2;
        }
    }
    if (f.judged > 0) {
        f.bad1 = double(bad1) / double(f.judged);
        f.bad2 = double(bad2) / double(f.judged);
    }
    if (f.matched > 0) f.meanErrorPx = errorSum / double(f.matched);
    return f;
}

Result<cv::Mat> readGroundTruthDisparity(const std::string& path, double scale) {
    using R = Result<cv::Mat>;
    if (!(scale > 0.0)) return R::failure(path + ": the ground-truth scale must be > 0");
    if (!std::filesystem::is_regular_file(path)) return R::failure(path + ": no such file");
    const cv::Mat raw = cv::imread(path, cv::IMREAD_UNCHANGED);
    if (raw.empty()) return R::failure(path + ": not an image OpenCV reads (PNG or PFM)");
    if (raw.channels() != 1)
        return R::failure(path + ": has " + std::to_string(raw.channels()) +
                          " channels; a disparity map has one");
    cv::Mat truth;
    raw.convertTo(truth, CV_32F, 1.0 / scale);
    // Unknown: PNG's 0, PFM's infinity (Middlebury 2014) and NaN.
    cv::Mat unknown = truth != truth;  // NaN
    unknown |= truth == std::numeric_limits<float>::infinity();
    truth.setTo(0.0f, unknown);
    return truth;
}

}  // namespace vgr::stereo
