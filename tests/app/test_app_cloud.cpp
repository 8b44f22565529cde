// The cloud view on the simulated cell (on the simulated clock, so that load cannot stall the
// frames it compares): the cloud the camera measured is what is drawn
// (every valid point of the subsampling grid, none lost), and it covers the picture where its
// points project.
#include "ui/CloudRenderer.h"
#include "ui/CloudView.h"

#include <QTest>

#include "CellWindowFixture.h"
#include "ScreenshotDir.h"

#include <cmath>

using namespace vgr;

namespace {

bool isBackground(QRgb c) {
    const QColor bg = ui::CloudRenderer::backgroundColor();
    return std::abs(qRed(c) - bg.red()) <= 3 && std::abs(qGreen(c) - bg.green()) <= 3 &&
           std::abs(qBlue(c) - bg.blue()) <= 3;
}

bool isMeasured(const cv::Vec3f& p) { return std::isfinite(p[2]) && p[2] > 0.0f; }

}  // namespace

class AppCloudTest : public QObject {
    Q_OBJECT
  private slots:
    void cloudViewShowsTheMeasuredCloud() {
        test::CellWindowFixture app("sim:paper-tracking", true,
                                    test::CellWindowFixture::Clock::Simulated);
        QVERIFY2(app.ok(), app.error().c_str());
        const auto snap =
            app.waitFor([](const SessionSnapshot& s) { return s.frame != nullptr; }, 5.0);
        QVERIFY2(snap && snap->frame, "no frame from the simulated camera within 5 s");
        app.window().refresh();
        ui::CloudView& view = *app.window().cloudView();
        view.renderNow();
        QVERIFY(!view.lastRender().isNull());

        // What the view was given: count the valid points on the same grid it samples.
        const auto shown = app.session().snapshot();
        const cv::Mat& cloud = shown->frame->cloud;
        int validAll = 0;
        for (int y = 0; y < cloud.rows; ++y)
            for (int x = 0; x < cloud.cols; ++x)
                if (isMeasured(cloud.at<cv::Vec3f>(y, x))) ++validAll;
        const int stride = ui::CloudRenderer::displayStride(validAll);
        int validOnGrid = 0;
        for (int y = 0; y < cloud.rows; y += stride)
            for (int x = 0; x < cloud.cols; x += stride)
                if (isMeasured(cloud.at<cv::Vec3f>(y, x))) ++validOnGrid;
        qInfo("cloud %dx%d, %d valid points, %d on the display grid (stride %d), %d displayed",
              cloud.cols, cloud.rows, validAll, validOnGrid, stride,
              view.renderer().displayedPointCount());
        // The paper cell's table is plain (no stereo match) and the left band has no depth:
        // what is measured is the printed patterns and the plate, tens of thousands of points.
        QVERIFY2(validAll > 20000, "the simulated camera should measure its textured objects");
        // The frame shown may be one newer than the one counted; both are ~equal in size.
        QVERIFY(std::abs(view.renderer().displayedPointCount() - validOnGrid) < validOnGrid / 20);

        // The picture: the textured objects fill a good part of it (0.09 measured; 0.025 when
        // far stereo outliers set the framing), and sampled points land on cloud pixels.
        const QImage image = view.lastRender();
        image.save(test::screenshotPath("app_cloud_view.png"));
        qint64 painted = 0;
        for (int y = 0; y < image.height(); ++y)
            for (int x = 0; x < image.width(); ++x)
                if (!isBackground(image.pixel(x, y))) ++painted;
        const double fraction = double(painted) / (double(image.width()) * image.height());
        qInfo("non-background fraction %.3f", fraction);
        QVERIFY2(fraction > 0.06, "the cloud should fill a good part of its view");
        int onCloud = 0;
        int tried = 0;
        // A 30 px grid: where the moving cell's objects are at this frame varies from run to
        // run, and a coarser grid could fall mostly on the unmeasured table.
        for (int y = 20; y < cloud.rows; y += 30)
            for (int x = 170; x < cloud.cols; x += 30) {
                const cv::Vec3f& p = cloud.at<cv::Vec3f>(y - y % stride, x - x % stride);
                if (!isMeasured(p)) continue;
                const auto at = view.renderer().project(Eigen::Vector3d(p[0], p[1], p[2]));
                if (!at || !image.rect().contains(at->toPoint())) continue;
                ++tried;
                bool hit = false;
                for (int dy = -1; dy <= 1 && !hit; ++dy)
                    for (int dx = -1; dx <= 1 && !hit; ++dx) {
                        const QPoint q = at->toPoint() + QPoint(dx, dy);
                        hit = image.rect().contains(q) && !isBackground(image.pixel(q));
                    }
                if (hit) ++onCloud;
            }
        qInfo("%d of %d sampled points on cloud pixels", onCloud, tried);
        QVERIFY(tried >= 20);
        QVERIFY(onCloud >= tried * 9 / 10);
    }
};

QTEST_MAIN(AppCloudTest)
#include "test_app_cloud.moc"
