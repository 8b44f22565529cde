// The guided calibration's coverage model (as ROS camera_calibration's): view parameters of
// board detections, a view kept only when new, coverage per X, Y, size and skew.

#include "core/calibration/SampleCoverage.h"

#include <QtTest>

#include <opencv2/calib3d.hpp>

using namespace vgr::calib;

namespace {

CalibrationBoard board() {
    CalibrationBoard b;
    b.cols = 9;
    b.rows = 6;
    b.squareMm = 30.0;
    return b;
}

// The board's corners seen by a 640x480 pinhole camera: board centre at (x, y, z) mm in the
// camera frame, turned by `tiltDeg` about the camera's y axis (or the x = y diagonal).
BoardDetection view(double x, double y, double z, double tiltDeg, bool diagonal = false) {
    const cv::Matx33d k(600, 0, 319.5, 0, 600, 239.5, 0, 0, 1);
    const double a = tiltDeg * CV_PI / 180.0;
    cv::Mat rvec = diagonal
                       ? (cv::Mat_<double>(3, 1) << a / std::sqrt(2.0), a / std::sqrt(2.0), 0.0)
                       : (cv::Mat_<double>(3, 1) << 0.0, a, 0.0);
    cv::Mat r;
    cv::Rodrigues(rvec, r);
    const cv::Vec3d centre(4 * 30.0, 2.5 * 30.0, 0.0);
    const cv::Mat t = (cv::Mat_<double>(3, 1) << x, y, z) - r * cv::Mat(centre);
    BoardDetection d;
    cv::projectPoints(board().allCornerPoints(), rvec, t, k, cv::noArray(), d.corners);
    for (int i = 0; i < board().cornerCount(); ++i) d.ids.push_back(i);
    return d;
}

}  // namespace

class CoverageTest : public QObject {
    Q_OBJECT
  private slots:
    void parametersFollowTheBoard() {
        const cv::Size image(640, 480);
        const auto centre = viewParameters(board(), view(0, 0, 600, 0), image);
        QVERIFY(centre);
        QVERIFY(std::abs(centre->x - 0.5) < 0.01 && std::abs(centre->y - 0.5) < 0.01);
        QVERIFY(centre->skew < 0.01);
        const auto left = viewParameters(board(), view(-190, 0, 600, 0), image);
        QVERIFY(left->x < 0.1);
        const auto near = viewParameters(board(), view(0, 0, 400, 0), image);
        QVERIFY(near->size > 1.4 * centre->size);
        const auto tilted = viewParameters(board(), view(0, 0, 600, 35), image);
        std::printf("centre size %.3f, near size %.3f, 35 deg skew %.3f\n", centre->size,
                    near->size, tilted->skew);
        QVERIFY(tilted->skew > 0.1);
        // Too few corners: absent, not zero.
        BoardDetection few = view(0, 0, 600, 0);
        few.corners.resize(3);
        few.ids.resize(3);
        QVERIFY(!viewParameters(board(), few, image));
    }

    void onlyNewViewsAreKeptUntilCoverageIsFull() {
        const cv::Size image(640, 480);
        SampleCoverage coverage;
        QVERIFY(coverage.offer(*viewParameters(board(), view(0, 0, 600, 0), image)));
        // The same pose a little later (1 mm off): not new.
        QVERIFY(!coverage.offer(*viewParameters(board(), view(1, 0, 600, 0), image)));
        QVERIFY(!coverage.readyToCalibrate());
        for (double x : {-200.0, 200.0})
            for (double y : {-150.0, 150.0}) {
                QVERIFY(coverage.offer(*viewParameters(board(), view(x, y, 700, 0), image)));
            }
        auto p = coverage.progress();
        QVERIFY(p[0] >= 1.0 && p[1] >= 1.0);  // X and Y spanned, size and skew not yet
        QVERIFY(p[3] < 1.0);
        QVERIFY(!coverage.readyToCalibrate());
        QVERIFY(coverage.offer(*viewParameters(board(), view(0, 0, 280, 0), image)));
        QVERIFY(coverage.offer(*viewParameters(board(), view(0, 0, 500, 60, true), image)));
        p = coverage.progress();
        std::printf("coverage X %.2f Y %.2f size %.2f skew %.2f with %zu samples\n", p[0], p[1],
                    p[2], p[3], coverage.kept().size());
        QVERIFY(coverage.readyToCalibrate());
        // Removing the tilted view takes its skew away again.
        coverage.remove(coverage.kept().size() - 1);
        QVERIFY(coverage.progress()[3] < 1.0);
        QVERIFY(!coverage.readyToCalibrate());
    }
};

QTEST_GUILESS_MAIN(CoverageTest)
#include "test_calibration_coverage.moc"
