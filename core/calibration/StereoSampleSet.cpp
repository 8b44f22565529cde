#include "core/calibration/StereoSampleSet.h"

#include "core/calibration/StereoImageSet.h"

#include <opencv2/imgcodecs.hpp>

#include <cstdio>
#include <filesystem>

namespace vgr::calib {

PairDetection detectStereoPair(const CalibrationBoard& board, const cv::Mat& left,
                               const cv::Mat& right, const StereoCalibration* calibration) {
    const BoardDetector detector(board);
    PairDetection d;
    d.left = left;
    d.right = right;
    d.sample.leftSize = left.size();
    d.sample.rightSize = right.size();
    d.sample.left = detector.detect(left);
    d.sample.right =
        right.empty() ? BoardDetection{{}, {}, "no right image"} : detector.detect(right);
    if (!d.sample.left.found() || !d.sample.right.found()) return d;
    d.view = viewParameters(board, d.sample.left, left.size());
    if (!calibration || !d.view) return d;
    // The pair as calibration pairs it (common corners, the same corner order in both).
    const PreparedSamples prepared = prepareSamples({d.sample}, detector);
    if (prepared.usable.empty()) return d;
    const StereoSample& paired = prepared.usable.front();
    d.epipolar = epipolarError(*calibration, paired.left.corners, paired.right.corners);
    if (auto square = measureSquareSizeMm(*calibration, paired.left, paired.right))
        d.squareMm = square.value();
    return d;
}

StereoSampleSet::Verdict StereoSampleSet::offer(PairDetection detection) {
    if (!detection.view) return Verdict::NotInBothImages;
    if (!coverage_.offer(*detection.view)) return Verdict::TooSimilar;
    samples_.push_back(std::move(detection));
    return Verdict::Kept;
}

void StereoSampleSet::remove(std::size_t index) {
    if (index >= samples_.size()) return;
    samples_.erase(samples_.begin() + static_cast<std::ptrdiff_t>(index));
    coverage_.remove(index);
}

void StereoSampleSet::clear() {
    samples_.clear();
    coverage_.clear();
}

std::vector<StereoSample> StereoSampleSet::stereoSamples() const {
    std::vector<StereoSample> out;
    out.reserve(samples_.size());
    for (std::size_t i = 0; i < samples_.size(); ++i) {
        out.push_back(samples_[i].sample);
        if (out.back().name.empty()) {
            char name[32];
            std::snprintf(name, sizeof name, "left-%04zu.png", i + 1);
            out.back().name = name;
        }
    }
    return out;
}

Status StereoSampleSet::saveImages(const std::string& directory) const {
    namespace fs = std::filesystem;
    if (!fs::is_directory(directory)) return Status::failure(directory + ": not a folder");
    for (std::size_t i = 0; i < samples_.size(); ++i) {
        char left[32], right[32];
        std::snprintf(left, sizeof left, "left-%04zu.png", i + 1);
        std::snprintf(right, sizeof right, "right-%04zu.png", i + 1);
        const fs::path dir(directory);
        if (!cv::imwrite((dir / left).string(), samples_[i].left) ||
            !cv::imwrite((dir / right).string(), samples_[i].right))
            return Status::failure((dir / left).string() + ": cannot write the sample's images");
    }
    return Status::success();
}

Result<std::vector<std::string>> StereoSampleSet::load(const std::string& directory,
                                                       const CalibrationBoard& board) {
    using R = Result<std::vector<std::string>>;
    const auto pairs = findImagePairs(directory);
    if (!pairs) return R::failure(pairs.error());
    std::vector<std::string> leftOut;
    for (const auto& u : pairs->unpaired) leftOut.push_back(u.name + ": " + u.reason);
    clear();
    for (const auto& pair : pairs->pairs) {
        const cv::Mat left = cv::imread(pair.leftPath, cv::IMREAD_GRAYSCALE);
        const cv::Mat right = cv::imread(pair.rightPath, cv::IMREAD_GRAYSCALE);
        if (left.empty() || right.empty()) {
            leftOut.push_back(pair.name + ": cannot read the images");
            continue;
        }
        PairDetection d = detectStereoPair(board, left, right, nullptr);
        d.sample.name = pair.name;
        if (!d.view) {
            leftOut.push_back(pair.name + ": the board is not seen in both images");
            continue;
        }
        coverage_.add(*d.view);
        samples_.push_back(std::move(d));
    }
    return leftOut;
}

}  // namespace vgr::calib
