#pragma once
// Which board views a guided calibration keeps, and how well they cover what a calibration
// needs: the coverage model of ROS camera_calibration. Each view is reduced to four numbers in
// [0, 1]: where the board is across the image (X) and down it (Y), how much of the image it fills
// (size) and how far it is tilted from facing the camera (skew). A view is kept only when it
// differs from every kept view by a minimum distance (sum of the four differences), and coverage
// per number is the range the kept views span against the range a good calibration wants.

#include "core/calibration/BoardDetector.h"

#include <array>
#include <optional>
#include <vector>

namespace vgr::calib {

struct ViewParameters {
    double x = 0.0, y = 0.0, size = 0.0, skew = 0.0;
};

// The parameters of a detection in an image of `imageSize`; absent when fewer than four corners
// at distinct places of the board were seen.
std::optional<ViewParameters> viewParameters(const CalibrationBoard& board,
                                             const BoardDetection& detection,
                                             const cv::Size& imageSize);

class SampleCoverage {
  public:
    struct Settings {
        double minimumDistance = 0.2;
        // The span of X, Y, size and skew that counts as full coverage (ROS: 0.7, 0.7, 0.4, 0.5).
        std::array<double, 4> wantedRange{0.7, 0.7, 0.4, 0.5};
        int enoughSamples = 40;  // calibrate regardless of coverage from this many on
    };

    SampleCoverage() : SampleCoverage(Settings{}) {}
    explicit SampleCoverage(const Settings& settings) : settings_(settings) {}

    // True (and kept) when the view is new enough.
    bool offer(const ViewParameters& view);
    // Keeps the view whatever it is like (a sample loaded from a folder the operator chose).
    void add(const ViewParameters& view) { kept_.push_back(view); }
    void remove(std::size_t index);  // a sample the operator removed
    void clear() { kept_.clear(); }

    const std::vector<ViewParameters>& kept() const { return kept_; }
    // 0..1 per X, Y, size, skew.
    std::array<double, 4> progress() const;
    // Full coverage, or enough samples.
    bool readyToCalibrate() const;

  private:
    Settings settings_;
    std::vector<ViewParameters> kept_;
};

}  // namespace vgr::calib
