#pragma once
// Finds the left/right image pairs of a calibration folder. Accepted layouts:
//   DIR/left-0001.png + DIR/right-0001.png   (also left01.jpg / right01.jpg, left_1.bmp ...)
//   DIR/left/NAME + DIR/right/NAME           (the same file name in both sub-folders)
// Images: png, jpg, jpeg, bmp, tif, tiff, pgm, ppm.

#include "core/calibration/StereoCalibrator.h"
#include "core/common/Status.h"

#include <string>
#include <vector>

namespace vgr::calib {

struct ImagePair {
    std::string name;  // e.g. "left-0001.png", or "NAME" for sub-folders
    std::string leftPath, rightPath;
};

struct ImagePairList {
    std::vector<ImagePair> pairs;        // sorted by name
    std::vector<RejectedView> unpaired;  // an image without its partner
};

Result<ImagePairList> findImagePairs(const std::string& directory);

// Reads each pair and detects the board in both images (in order; `progress` gets 0..1).
std::vector<StereoSample> detectBoardInPairs(
    const std::vector<ImagePair>& pairs, const BoardDetector& detector,
    const std::function<void(double, const std::string&)>& progress = {});

}  // namespace vgr::calib
