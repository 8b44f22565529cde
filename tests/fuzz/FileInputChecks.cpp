// Fuzz checks of the binary and YAML inputs: PCD frames, stereo and hand-eye calibration files.

#include "core/calibration/HandEyeCalibrationFile.h"
#include "core/calibration/StereoCalibrationFile.h"
#include "core/recording/PcdFile.h"

#include "FuzzTargets.h"
#include "FuzzVerdicts.h"
#include <opencv2/core.hpp>

#include <sstream>

namespace vgr::fuzz {

namespace {

std::string finiteMatrix(const cv::Mat& m, const char* what) {
    if (m.empty()) return {};
    return cv::checkRange(m) ? std::string() : std::string("accepted a non-finite ") + what;
}

}  // namespace

std::string checkPcd(const std::uint8_t* data, std::size_t size) {
    std::istringstream in(asText(data, size), std::ios::binary);
    const auto cloud = readOrganizedPcd(in, kSourceName);
    if (!cloud) return judgeRefusal(cloud.error());
    const cv::Mat& c = cloud.value();
    if (c.type() != CV_32FC3 || c.rows < 2 || c.cols < 1)
        return "accepted a cloud that is not an organized CV_32FC3 image";
    // NaN is PCL's "no measurement" and allowed; an infinity is not.
    for (int r = 0; r < c.rows; ++r) {
        const float* p = c.ptr<float>(r);
        for (int k = 0; k < 3 * c.cols; ++k)
            if (std::isinf(p[k])) return "accepted an infinite coordinate";
    }
    return {};
}

std::string checkStereoCalibrationYaml(const std::uint8_t* data, std::size_t size) {
    const auto calibration = calib::parseStereoCalibration(asText(data, size), kSourceName);
    if (!calibration) return judgeRefusal(calibration.error());
    const calib::StereoCalibration& c = calibration.value();
    for (const cv::Mat* m :
         {&c.K1, &c.D1, &c.K2, &c.D2, &c.R, &c.T, &c.E, &c.F, &c.R1, &c.R2, &c.P1, &c.P2, &c.Q})
        if (auto p = finiteMatrix(*m, "calibration matrix"); !p.empty()) return p;
    if (auto p = finite(c.rms, "RMS"); !p.empty()) return p;
    for (const calib::ViewError& v : c.views)
        if (auto p =
                finite(v.leftPx + v.rightPx + v.epipolarRmsPx + v.epipolarMaxPx, "per-view error");
            !p.empty())
            return p;
    if (c.imageSize.width <= 0 || c.imageSize.height <= 0) return "accepted an empty image size";
    return {};
}

std::string checkHandEyeCalibrationYaml(const std::uint8_t* data, std::size_t size) {
    const auto mount = calib::parseCameraMount(asText(data, size), kSourceName);
    if (!mount) return judgeRefusal(mount.error());
    return finite(mount.value().matrix(), "camera mount");
}

}  // namespace vgr::fuzz
