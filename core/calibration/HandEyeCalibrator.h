#pragma once
// Camera-to-flange (hand-eye) calibration: from samples that pair the flange pose in the robot
// base with the board pose in the camera, solve X = camera in flange with each of OpenCV's five
// methods, side by side. Each solution is judged by the AX = XB mismatch over all sample pairs
// (mm and degrees) and by the board corners reprojected through the whole chain (base -> flange
// -> camera -> image), px. The best is the one with the smallest mismatch; the caller may pick
// another. Poses that cannot determine X (rotations about one axis only, or too small) are
// refused with a message saying what to add.

#include "core/calibration/CalibrationBoard.h"
#include "core/common/Status.h"
#include "core/geometry/Pose.h"

#include <opencv2/core/mat.hpp>

#include <optional>
#include <string>
#include <vector>

namespace vgr::calib {

enum class HandEyeMethod { Tsai, Park, Horaud, Andreff, Daniilidis };
inline constexpr HandEyeMethod kHandEyeMethods[] = {HandEyeMethod::Tsai, HandEyeMethod::Park,
                                                    HandEyeMethod::Horaud, HandEyeMethod::Andreff,
                                                    HandEyeMethod::Daniilidis};
const char* toString(HandEyeMethod method);

struct HandEyeSample {
    Pose flangeInBase = Pose::Identity();   // from the robot, mm
    Pose boardInCamera = Pose::Identity();  // solvePnP on the left image, or triangulated, mm
    // The board corners seen in the left image, for the reprojection figure (may be empty).
    std::vector<cv::Point2f> corners;
    std::vector<int> ids;
};

struct HandEyeSolution {
    HandEyeMethod method = HandEyeMethod::Tsai;
    Pose cameraInFlange = Pose::Identity();
    Pose boardInBase = Pose::Identity();  // the board's pose implied by X, averaged over samples
    double residualMm = 0.0;   // RMS translation mismatch of AX against XB over all pairs
    double residualDeg = 0.0;  // RMS rotation mismatch
    // Both mismatches as a displacement at the board: mm + rad * mean board distance.
    double residualAtBoardMm = 0.0;
    std::optional<double> reprojectionPx;  // absent without corners and intrinsics
    std::string problem;  // the method failed: then none of the figures above was measured
    bool ok() const { return problem.empty(); }
};

struct HandEyeResult {
    std::vector<HandEyeSolution> solutions;  // one per method, in kHandEyeMethods order
    int best = 0;                            // index of the smallest residualAtBoardMm
    const HandEyeSolution& chosen() const { return solutions[static_cast<std::size_t>(best)]; }
    // Chooses another method; false if it failed.
    bool choose(HandEyeMethod method);
};

struct HandEyeOptions {
    int minimumSamples = 5;
    // Smallest rotation between two samples that counts, and the spread the rotation axes must
    // have (sine of the angle a second axis must stand off the first).
    double minimumRotationDeg = 5.0;
    double minimumAxisSpread = 0.15;
};

// Checks that the samples can determine X; the message says what is missing.
Status checkPoseDiversity(const std::vector<HandEyeSample>& samples,
                          const HandEyeOptions& options = {});

// `board`, `cameraMatrix` and `distortion` are for the reprojection figure; pass empty matrices
// to skip it.
Result<HandEyeResult> calibrateHandEye(const std::vector<HandEyeSample>& samples,
                                       const CalibrationBoard& board, const cv::Mat& cameraMatrix,
                                       const cv::Mat& distortion,
                                       const HandEyeOptions& options = {});

// The figures of a given mount against samples (e.g. to check a stored mount on new samples).
HandEyeSolution evaluateMount(const std::vector<HandEyeSample>& samples, const Pose& cameraInFlange,
                              const CalibrationBoard& board, const cv::Mat& cameraMatrix,
                              const cv::Mat& distortion);

// The board's pose in the camera from its corners in one image (cv::solvePnP, iterative).
Result<Pose> boardPoseFromCorners(const CalibrationBoard& board,
                                  const std::vector<cv::Point2f>& corners,
                                  const std::vector<int>& ids, const cv::Mat& cameraMatrix,
                                  const cv::Mat& distortion);

}  // namespace vgr::calib
