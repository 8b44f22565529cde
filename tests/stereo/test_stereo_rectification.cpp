// The rectification from a stereo calibration: a right camera turned a little off its nominal
// place sees a textured plane; through the calibration's maps (written to and read from the
// YAML the calibration tools write) the pipeline measures the plane at its true depth, and
// without them it cannot.

#include "core/calibration/StereoCalibrationFile.h"
#include "core/stereo/StereoPipeline.h"

#include <QTemporaryDir>
#include <QtTest>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

using namespace vgr;
using namespace vgr::stereo;

namespace {

constexpr double kPlaneMm = 1000.0;
constexpr double kBaselineMm = 100.0;
const cv::Size kSize(320, 240);

cv::Matx33d cameraMatrix() { return {500, 0, 159.5, 0, 500, 119.5, 0, 0, 1}; }

// The right camera: turned 1 degree about y and 0.6 about x, `kBaselineMm` to the right.
cv::Mat rightRotation() {
    cv::Mat r;
    cv::Rodrigues(cv::Vec3d(0.6, 1.0, 0.0) * (CV_PI / 180.0), r);
    return r;
}

// The view of the plane z = kPlaneMm (left camera frame) with a 1 mm/px texture, from a camera
// x_cam = rotation * x_left + translation.
cv::Mat viewOfPlane(const cv::Mat& textureImage, const cv::Mat& rotation, const cv::Mat& t) {
    const cv::Matx33d k = cameraMatrix();
    cv::Mat r;
    rotation.convertTo(r, CV_64F);
    cv::Mat m(3, 3, CV_64F);
    r.col(0).copyTo(m.col(0));
    r.col(1).copyTo(m.col(1));
    cv::Mat third = r.col(2) * kPlaneMm + t;
    third.copyTo(m.col(2));
    // Texture pixel (s, t) is the plane point (s - W/2, t - H/2) mm.
    const cv::Matx33d toMm(1, 0, -textureImage.cols / 2.0, 0, 1, -textureImage.rows / 2.0, 0, 0, 1);
    const cv::Mat h = cv::Mat(k) * m * cv::Mat(toMm);
    cv::Mat out;
    cv::warpPerspective(textureImage, out, h, kSize, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    return out;
}

calib::StereoCalibration calibration() {
    calib::StereoCalibration c;
    c.imageSize = kSize;
    c.K1 = cv::Mat(cameraMatrix()).clone();
    c.K2 = c.K1.clone();
    c.D1 = cv::Mat::zeros(1, 5, CV_64F);
    c.D2 = cv::Mat::zeros(1, 5, CV_64F);
    c.R = rightRotation();
    c.T = -c.R * (cv::Mat_<double>(3, 1) << kBaselineMm, 0.0, 0.0);
    const cv::Mat tx =
        (cv::Mat_<double>(3, 3) << 0, -c.T.at<double>(2), c.T.at<double>(1), c.T.at<double>(2), 0,
         -c.T.at<double>(0), -c.T.at<double>(1), c.T.at<double>(0), 0);
    c.E = tx * c.R;
    c.F = c.K2.inv().t() * c.E * c.K1.inv();
    cv::stereoRectify(c.K1, c.D1, c.K2, c.D2, kSize, c.R, c.T, c.R1, c.R2, c.P1, c.P2, c.Q,
                      cv::CALIB_ZERO_DISPARITY, 0.0);
    calib::ViewError view;
    view.name = "synthetic";
    c.views.push_back(view);
    return c;
}

struct PlaneFigures {
    double validShare = 0.0;
    double medianDepthMm = 0.0;  // in the left camera frame
};

PlaneFigures measure(const StereoResult& r, const cv::Mat& r1) {
    PlaneFigures f;
    std::vector<double> z;
    const cv::Rect inner(90, 30, 200, 180);  // right of the search range, inside both views
    cv::Mat r64;
    r1.convertTo(r64, CV_64F);
    const cv::Matx33d back(cv::Mat(r64.t()));  // rectified -> left camera frame
    for (int v = inner.y; v < inner.br().y; ++v)
        for (int u = inner.x; u < inner.br().x; ++u) {
            if (!r.valid.at<std::uint8_t>(v, u)) continue;
            const cv::Vec3f p = r.cloud.at<cv::Vec3f>(v, u);
            z.push_back((back * cv::Vec3d(p[0], p[1], p[2]))[2]);
        }
    f.validShare = static_cast<double>(z.size()) / inner.area();
    if (!z.empty()) {
        std::nth_element(z.begin(), z.begin() + static_cast<long>(z.size() / 2), z.end());
        f.medianDepthMm = z[z.size() / 2];
    }
    return f;
}

}  // namespace

class StereoRectificationTest : public QObject {
    Q_OBJECT
  private slots:
    void theCalibrationsMapsRectifyAndTheDepthIsTrue() {
        cv::RNG rng(5);
        cv::Mat coarse(300, 400, CV_8U);  // blobs of 4 mm: 2 px in the images
        rng.fill(coarse, cv::RNG::UNIFORM, 0, 256);
        cv::Mat textureImage;
        cv::resize(coarse, textureImage, cv::Size(1600, 1200), 0, 0, cv::INTER_LINEAR);
        const calib::StereoCalibration c = calibration();
        const cv::Mat left =
            viewOfPlane(textureImage, cv::Mat::eye(3, 3, CV_64F), cv::Mat::zeros(3, 1, CV_64F));
        const cv::Mat right = viewOfPlane(textureImage, c.R, c.T);

        // Through the YAML file the calibration tools write.
        QTemporaryDir dir;
        const std::string path = dir.filePath("stereo.yaml").toStdString();
        QVERIFY(calib::writeStereoCalibration(c, path).ok());
        auto read = calib::readStereoCalibration(path);
        QVERIFY2(read.ok(), read.error().c_str());
        auto rectification = StereoRectification::fromCalibration(read.value());
        QVERIFY2(rectification.ok(), rectification.error().c_str());
        QVERIFY(rectification->hasMaps());
        const Intrinsics k = rectification->rectifiedIntrinsics();
        std::printf("rectified f %.1f, c (%.1f, %.1f), baseline %.2f mm\n", k.fx, k.cx, k.cy,
                    k.baselineMm);
        QVERIFY(std::abs(k.baselineMm - kBaselineMm) < 1e-6);

        StereoMatcherSettings s;
        s.numDisparities = 80;
        auto rectified = StereoPipeline::create(rectification.value(), s);
        QVERIFY(rectified.ok());
        StereoResult r;
        QVERIFY(rectified.value()->process(left, right, r).ok());
        const PlaneFigures withMaps = measure(r, read->R1);

        // The same pair taken as already rectified: rows 2 to 4 px apart, which SGBM can't match.
        Intrinsics raw;
        raw.width = kSize.width;
        raw.height = kSize.height;
        raw.fx = raw.fy = 500.0;
        raw.cx = 159.5;
        raw.cy = 119.5;
        raw.baselineMm = kBaselineMm;
        auto unrectified =
            StereoPipeline::create(StereoRectification::alreadyRectified(raw), s).value();
        StereoResult u;
        QVERIFY(unrectified->process(left, right, u).ok());
        const PlaneFigures without = measure(u, cv::Mat::eye(3, 3, CV_64F));

        std::printf(
            "rectified: valid %.3f, median depth %.2f mm (true %.0f); taken as "
            "rectified: valid %.3f, median depth %.2f mm\n",
            withMaps.validShare, withMaps.medianDepthMm, kPlaneMm, without.validShare,
            without.medianDepthMm);
        // Measured: all matched, median 995.4 mm: the true disparity is 51.65 px and SGBM's
        // sub-pixel estimate leans towards whole pixels (0.24 px here). Taken as rectified,
        // 4.4 % matched.
        QVERIFY(withMaps.validShare > 0.99);
        QVERIFY(std::abs(withMaps.medianDepthMm - kPlaneMm) < 0.006 * kPlaneMm);
        QVERIFY(without.validShare < 0.1);
    }

    void aCalibrationWithoutRectificationIsRefused() {
        calib::StereoCalibration c = calibration();
        c.P2.release();
        auto r = StereoRectification::fromCalibration(c);
        QVERIFY(!r);
        QCOMPARE(QString::fromStdString(r.error()),
                 QString("P2 is missing or not 3x4 (is the calibration rectified?)"));
        calib::StereoCalibration vertical = calibration();
        vertical.P2.at<double>(1, 3) = vertical.P2.at<double>(0, 3);
        vertical.P2.at<double>(0, 3) = 0.0;
        QVERIFY(StereoRectification::fromCalibration(vertical).error().find("vertical") !=
                std::string::npos);
    }
};

QTEST_APPLESS_MAIN(StereoRectificationTest)
#include "test_stereo_rectification.moc"
