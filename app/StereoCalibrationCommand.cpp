#include "app/StereoCalibrationCommand.h"

#include "core/calibration/StereoCalibrationFile.h"
#include "core/calibration/StereoImageSet.h"

#include <opencv2/aruco/dictionary.hpp>

#include <cstdio>

namespace vgr::app {

calib::CalibrationBoard calibrationBoard(const BoardOptions& o) {
    calib::CalibrationBoard b;
    b.cols = o.cols;
    b.rows = o.rows;
    b.squareMm = o.squareMm;
    if (o.charucoMarkerMm) {
        b.kind = calib::BoardKind::Charuco;
        b.markerMm = *o.charucoMarkerMm;
        b.dictionary = cv::aruco::DICT_5X5_100;
    }
    return b;
}

namespace {

void printCamera(const char* name, const cv::Mat& K, const cv::Mat& D) {
    std::printf(
        "%s camera: fx %.2f  fy %.2f  cx %.2f  cy %.2f px;  k1 %.4f  k2 %.4f  p1 %.5f  "
        "p2 %.5f  k3 %.4f\n",
        name, K.at<double>(0, 0), K.at<double>(1, 1), K.at<double>(0, 2), K.at<double>(1, 2),
        D.at<double>(0), D.at<double>(1), D.at<double>(2), D.at<double>(3),
        D.total() > 4 ? D.at<double>(4) : 0.0);
}

}  // namespace

int runStereoCalibration(const StereoCalibrationOptions& options) {
    const calib::CalibrationBoard board = calibrationBoard(options.board);
    if (auto s = calib::validate(board, "--board"); !s) {
        std::fprintf(stderr, "vgr-operator: %s\n", s.message().c_str());
        return 1;
    }
    calib::StereoCalibrationOptions solveOptions;
    if (!options.fixIntrinsicsFrom.empty()) {
        const auto earlier = calib::readStereoCalibration(options.fixIntrinsicsFrom);
        if (!earlier) {
            std::fprintf(stderr, "vgr-operator: --fix-intrinsics: %s\n", earlier.error().c_str());
            return 1;
        }
        solveOptions.fixIntrinsics = true;
        solveOptions.K1 = earlier->K1;
        solveOptions.D1 = earlier->D1;
        solveOptions.K2 = earlier->K2;
        solveOptions.D2 = earlier->D2;
    }
    const auto pairs = calib::findImagePairs(options.imageDir);
    if (!pairs) {
        std::fprintf(stderr, "vgr-operator: --calibrate-stereo: %s\n", pairs.error().c_str());
        return 1;
    }
    std::printf("Board: %s; %zu image pairs in %s\n", board.describe().c_str(), pairs->pairs.size(),
                options.imageDir.c_str());
    const calib::BoardDetector detector(board);
    const auto samples = calib::detectBoardInPairs(pairs->pairs, detector);
    const auto result = calib::calibrateStereo(samples, detector, solveOptions);
    for (const auto& u : pairs->unpaired)
        std::printf("Not paired: %s: %s\n", u.name.c_str(), u.reason.c_str());
    if (!result) {
        std::fprintf(stderr, "vgr-operator: calibration failed: %s\n", result.error().c_str());
        return 1;
    }
    const calib::StereoCalibration& c = result.value();
    std::printf("\n%-24s %7s %9s %9s %13s %12s\n", "view", "corners", "left px", "right px",
                "epipolar rms", "epipolar max");
    for (const auto& v : c.views)
        std::printf("%-24s %7d %9.3f %9.3f %13.3f %12.3f\n", v.name.c_str(), v.corners, v.leftPx,
                    v.rightPx, v.epipolarRmsPx, v.epipolarMaxPx);
    if (!c.rejected.empty()) {
        std::printf("\nRejected %zu of %zu pairs:\n", c.rejected.size(), samples.size());
        for (const auto& r : c.rejected)
            std::printf("  %s: %s\n", r.name.c_str(), r.reason.c_str());
    }
    std::printf("\nStereo RMS %.4f px", c.rms);
    if (c.intrinsicsFixed)
        std::printf(" (intrinsics kept from %s)", options.fixIntrinsicsFrom.c_str());
    else
        std::printf(" (left camera alone %.4f px, right %.4f px)", c.leftRms, c.rightRms);
    std::printf("; epipolar RMS after rectification %.4f px\n", c.epipolarRmsPx);
    printCamera("Left ", c.K1, c.D1);
    printCamera("Right", c.K2, c.D2);
    std::printf("Baseline %.3f mm; T = (%.3f, %.3f, %.3f) mm\n", c.baselineMm(), c.T.at<double>(0),
                c.T.at<double>(1), c.T.at<double>(2));
    if (auto s = calib::writeStereoCalibration(c, options.outputPath); !s) {
        std::fprintf(stderr, "vgr-operator: %s\n", s.message().c_str());
        return 1;
    }
    std::printf("Wrote %s\n", options.outputPath.c_str());
    return 0;
}

}  // namespace vgr::app
