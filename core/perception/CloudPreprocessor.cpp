#include "core/perception/CloudPreprocessor.h"

#include <algorithm>
#include <limits>

namespace vgr {

Status checkCloud(const cv::Mat& cloud, const cv::Mat& left, const std::string& where) {
    if (cloud.empty()) return Status::failure(where + ": the point cloud is empty");
    if (cloud.type() != CV_32FC3)
        return Status::failure(where +
                               ": the point cloud must be CV_32FC3 (x, y, z in mm), got type " +
                               std::to_string(cloud.type()));
    if (cloud.dims != 2)
        return Status::failure(where + ": the point cloud must be 2-D (organized)");
    if (!left.empty() && left.size() != cloud.size())
        return Status::failure(where + ": the left image is " + std::to_string(left.cols) + "x" +
                               std::to_string(left.rows) + " but the point cloud is " +
                               std::to_string(cloud.cols) + "x" + std::to_string(cloud.rows));
    return Status::success();
}

int preprocessCloud(const cv::Mat& cloud, double zMaxMm, cv::Mat& out) {
    out.create(cloud.size(), CV_32FC3);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    int valid = 0;
    for (int r = 0; r < cloud.rows; ++r) {
        const cv::Vec3f* in = cloud.ptr<cv::Vec3f>(r);
        cv::Vec3f* o = out.ptr<cv::Vec3f>(r);
        for (int c = 0; c < cloud.cols; ++c) {
            if (pointIsValid(in[c], zMaxMm)) {
                o[c] = in[c];
                ++valid;
            } else {
                o[c] = cv::Vec3f(nan, nan, nan);
            }
        }
    }
    return valid;
}

int bandPassMask(const cv::Mat& cloud, double zMaxMm, double centreMm, double halfWidthMm,
                 cv::Mat& mask) {
    mask.create(cloud.size(), CV_8UC1);
    // The band is clipped to (0, zMax], so the interval test covers "valid" and "in band" for z;
    // NaN compares false and falls out. x and y are checked for finiteness only for points in
    // the band (rare garbage), which keeps the loop at the speed of reading the cloud.
    // vgr-bench's "band-pass" rows keep the proof: one cv::inRange over x, y and z gives the same
    // mask in about twice the time on the simulator's frames, and about the same on a noisy frame
    // (30 % of the points without depth at random); a branch-free version of this loop was
    // slower on both.
    const float lo = static_cast<float>(std::max(centreMm - halfWidthMm, 0.0));
    const float hi = static_cast<float>(std::min(centreMm + halfWidthMm, zMaxMm));
    int inBand = 0;
    for (int r = 0; r < cloud.rows; ++r) {
        const float* in = cloud.ptr<float>(r);
        std::uint8_t* m = mask.ptr<std::uint8_t>(r);
        for (int c = 0; c < cloud.cols; ++c) {
            const float z = in[3 * c + 2];
            bool keep = z > 0.0f && z >= lo && z <= hi;
            if (keep) keep = std::isfinite(in[3 * c]) && std::isfinite(in[3 * c + 1]);
            m[c] = keep ? 255 : 0;
            inBand += keep ? 1 : 0;
        }
    }
    return inBand;
}

}  // namespace vgr
