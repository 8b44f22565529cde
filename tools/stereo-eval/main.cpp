// vgr-stereo-eval LEFT RIGHT GROUND_TRUTH [options]: runs the stereo matcher on a rectified
// pair (a Middlebury pair, a recorded one) and judges it against a ground-truth disparity map:
// bad-pixel rates > 1 px and > 2 px (unmatched pixels count as bad), the mean error on the
// matched pixels, the share matched and the time per frame of the stereo step.

#include "core/common/JsonReader.h"
#include "core/stereo/DisparityEvaluation.h"
#include "core/stereo/StereoMatcherSettingsJson.h"
#include "core/stereo/StereoPipeline.h"

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

using namespace vgr;
using namespace vgr::stereo;

namespace {

const char* kUsage =
    "usage: vgr-stereo-eval LEFT RIGHT GROUND_TRUTH [options]\n"
    "  LEFT, RIGHT          a rectified pair (any image OpenCV reads; colour is made grey)\n"
    "  GROUND_TRUTH         the left image's true disparity: PNG (value / --gt-scale, 0 =\n"
    "                       unknown) or PFM (infinity = unknown)\n"
    "options:\n"
    "  --gt-scale S         ground-truth values per pixel of disparity (default 1)\n"
    "  --matcher FILE       matcher settings as JSON (a cell file's stereo_matcher block)\n"
    "  --algorithm A        sgbm, hh, 3way or bm (after --matcher)\n"
    "  --num-disparities N  search range, a multiple of 16 (default 128)\n"
    "  --min-disparity N    smallest disparity searched (default 0)\n"
    "  --block-size N       odd block size (default 5)\n"
    "  --repeat N           frames timed (default 5); the median is printed\n"
    "  --save-disparity F   writes the disparity as 16-bit PNG, pixels x 16 (0 = unmatched)\n"
    "exit code: 0 done, 2 bad input\n";

int bad(const std::string& message) {
    std::fprintf(stderr, "vgr-stereo-eval: %s\n%s", message.c_str(), kUsage);
    return 2;
}

bool toInt(const char* text, int& out) {
    char* end = nullptr;
    const long v = std::strtol(text, &end, 10);
    if (*text == '\0' || *end != '\0') return false;
    out = static_cast<int>(v);
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> positional;
    StereoMatcherSettings settings;
    double gtScale = 1.0;
    int repeat = 5;
    std::string saveDisparity;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--help" || a == "-h") {
            std::printf("%s", kUsage);
            return 0;
        }
        if (a.rfind("--", 0) != 0) {
            positional.push_back(a);
            continue;
        }
        if (i + 1 >= argc) return bad(a + ": needs a value");
        const char* value = argv[++i];
        int n = 0;
        if (a == "--gt-scale") {
            char* end = nullptr;
            gtScale = std::strtod(value, &end);
            if (*end != '\0' || !(gtScale > 0.0)) return bad("--gt-scale: expected a number > 0");
        } else if (a == "--matcher") {
            auto text = readTextFile(value, "matcher settings");
            if (!text) return bad(text.error());
            auto doc = parseJsonText(text.value(), value);
            if (!doc) return bad(doc.error());
            JsonProblems problems(value);
            if (JsonReader::expectObject(doc.value(), "", problems)) {
                JsonReader r(doc.value(), "", problems);
                readMatcherSettings(r, settings);
                r.rejectUnknownKeys();
            }
            if (!problems.empty()) return bad(problems.joined());
        } else if (a == "--algorithm") {
            const auto& names = matcherAlgorithmNames();
            const auto it = std::find(names.begin(), names.end(), std::string(value));
            if (it == names.end()) return bad("--algorithm: expected sgbm, hh, 3way or bm");
            settings.algorithm = static_cast<MatcherAlgorithm>(it - names.begin());
        } else if (a == "--num-disparities" && toInt(value, n)) {
            settings.numDisparities = n;
        } else if (a == "--min-disparity" && toInt(value, n)) {
            settings.minDisparity = n;
        } else if (a == "--block-size" && toInt(value, n)) {
            settings.blockSize = n;
        } else if (a == "--repeat" && toInt(value, n) && n >= 1 && n <= 1000) {
            repeat = n;
        } else if (a == "--save-disparity") {
            saveDisparity = value;
        } else {
            return bad(a + " " + value + ": unknown option or bad value");
        }
    }
    if (positional.size() != 3) return bad("give LEFT, RIGHT and GROUND_TRUTH");
    const cv::Mat left = cv::imread(positional[0], cv::IMREAD_GRAYSCALE);
    if (left.empty()) return bad(positional[0] + ": not an image OpenCV reads");
    const cv::Mat right = cv::imread(positional[1], cv::IMREAD_GRAYSCALE);
    if (right.empty()) return bad(positional[1] + ": not an image OpenCV reads");
    if (left.size() != right.size()) return bad(positional[1] + ": not the left image's size");
    auto truth = readGroundTruthDisparity(positional[2], gtScale);
    if (!truth) return bad(truth.error());
    if (truth->size() != left.size())
        return bad(positional[2] + ": " + std::to_string(truth->cols) + "x" +
                   std::to_string(truth->rows) + ", the images are " + std::to_string(left.cols) +
                   "x" + std::to_string(left.rows));

    // The pair is rectified; the pinhole only scales the cloud, which is not judged here.
    Intrinsics pinhole;
    pinhole.width = left.cols;
    pinhole.height = left.rows;
    pinhole.cx = (left.cols - 1) / 2.0;
    pinhole.cy = (left.rows - 1) / 2.0;
    auto pipeline =
        StereoPipeline::create(StereoRectification::alreadyRectified(pinhole), settings);
    if (!pipeline) return bad(pipeline.error());
    StereoResult result;
    std::vector<double> times;
    for (int i = 0; i < repeat; ++i) {
        pipeline.value()->process(left, right, result);
        times.push_back(result.timing.totalMs());
    }
    std::sort(times.begin(), times.end());
    const DisparityFigures f = evaluateDisparity(result.disparity, result.valid, truth.value());
    const StereoMatcherSettings& s = pipeline.value()->settings();
    std::printf("pair %dx%d, matcher %s, disparities %d..%d, block %d, P1 %d, P2 %d\n", left.cols,
                left.rows, toString(s.algorithm).c_str(), s.minDisparity, s.maxDisparity(),
                s.blockSize, s.effectiveP1(), s.effectiveP2());
    std::printf("judged pixels %ld (known truth), matched %.1f %%\n", f.judged,
                100.0 * f.matchedShare());
    std::printf("bad > 1 px %.2f %%, bad > 2 px %.2f %% (unmatched count as bad)\n", 100.0 * f.bad1,
                100.0 * f.bad2);
    std::printf("mean error on matched pixels %.3f px\n", f.meanErrorPx);
    std::printf("time per frame %.1f ms (median of %d; fastest %.1f, slowest %.1f)\n",
                times[times.size() / 2], repeat, times.front(), times.back());
    if (!saveDisparity.empty()) {
        cv::Mat fixed;
        result.disparity.convertTo(fixed, CV_16U, 16.0);
        if (!cv::imwrite(saveDisparity, fixed)) return bad(saveDisparity + ": cannot be written");
    }
    return 0;
}
