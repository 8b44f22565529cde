#pragma once
// The samples of a guided stereo calibration: each pair of images in which the board was found
// in both, kept only when its pose is new (SampleCoverage), with the images themselves so that
// they can be shown, saved and calibrated again. Saved in the layout --calibrate-stereo reads
// (left-NNNN.png, right-NNNN.png), and loaded back from any folder it reads.

#include "core/calibration/SampleCoverage.h"
#include "core/calibration/StereoCalibrator.h"
#include "core/common/Status.h"

#include <optional>
#include <string>
#include <vector>

namespace vgr::calib {

// One stereo pair as it was examined: what was found, and (when a calibration is known) the
// live checks of it.
struct PairDetection {
    StereoSample sample;
    cv::Mat left, right;                 // the images (8-bit grey)
    std::optional<ViewParameters> view;  // absent unless the board was found in both
    std::optional<EpipolarError> epipolar;
    std::optional<double> squareMm;  // the board's square size as triangulated
    bool seenInBoth() const { return view.has_value(); }
};

// Detects the board in both images; with `calibration`, also measures the epipolar error and
// the square size. Pure: runs on any thread.
PairDetection detectStereoPair(const CalibrationBoard& board, const cv::Mat& left,
                               const cv::Mat& right, const StereoCalibration* calibration);

class StereoSampleSet {
  public:
    enum class Verdict { Kept, TooSimilar, NotInBothImages };

    explicit StereoSampleSet(SampleCoverage::Settings settings = {}) : coverage_(settings) {}

    Verdict offer(PairDetection detection);
    void remove(std::size_t index);
    void clear();

    const std::vector<PairDetection>& samples() const { return samples_; }
    const SampleCoverage& coverage() const { return coverage_; }
    std::vector<StereoSample> stereoSamples() const;

    // Writes left-NNNN.png and right-NNNN.png (from 0001) into `directory`, which must exist.
    Status saveImages(const std::string& directory) const;
    // Reads every pair of a folder --calibrate-stereo reads and keeps each in which the board
    // is seen in both images, alike or not; says which pairs were left out and why.
    Result<std::vector<std::string>> load(const std::string& directory,
                                          const CalibrationBoard& board);

  private:
    SampleCoverage coverage_;
    std::vector<PairDetection> samples_;
};

}  // namespace vgr::calib
