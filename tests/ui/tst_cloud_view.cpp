// The cloud view shows the cloud on Mesa: pixels other than the background where the points
// project, the target in its highlight colour, depth as colour, and a reset that restores
// the view exactly.
#include "FakeOperatorSession.h"
#include "ScreenshotDir.h"
#include "ui/CloudRenderer.h"
#include "ui/CloudView.h"

#include <QTest>

using namespace vgr;
using vgr::ui::CloudRenderer;
using vgr::ui::CloudScene;
using vgr::ui::CloudView;

namespace {

bool isBackground(QRgb c) {
    const QColor bg = CloudRenderer::backgroundColor();
    return std::abs(qRed(c) - bg.red()) <= 3 && std::abs(qGreen(c) - bg.green()) <= 3 &&
           std::abs(qBlue(c) - bg.blue()) <= 3;
}

// Does the 3×3 neighbourhood of `p` hold a pixel satisfying `pred`? Points are 2 px wide and
// rounding of the projection can put the centre a pixel off.
template <class Pred>
bool near(const QImage& image, QPointF p, Pred pred) {
    const int cx = int(std::lround(p.x()));
    const int cy = int(std::lround(p.y()));
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            const int x = cx + dx;
            const int y = cy + dy;
            if (x >= 0 && y >= 0 && x < image.width() && y < image.height() &&
                pred(image.pixel(x, y)))
                return true;
        }
    return false;
}

double nonBackgroundFraction(const QImage& image) {
    qint64 count = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            if (!isBackground(image.pixel(x, y))) ++count;
    return double(count) / (double(image.width()) * image.height());
}

}  // namespace

class CloudViewTest : public QObject {
    Q_OBJECT
private:
    CloudView* view = nullptr;
    CloudScene scene;

private slots:
    void init() {
        view = new CloudView;
        view->resize(640, 480);
        view->show();
        QVERIFY(QTest::qWaitForWindowExposed(view));
        scene = {};
        scene.frame = test::makePlateFrame(scene.intrinsics, test::SyntheticPlate{}, 1);
    }
    void cleanup() { delete view; }

    void pointsAppearWhereTheyProject() {
        view->setScene(scene);
        view->renderNow();
        const QImage image = view->lastRender();
        QCOMPARE(image.size(), QSize(640, 480));
        QVERIFY(view->renderer().displayedPointCount() > 30000);
        // Every 37th pixel of the organized cloud: where it projects, something is drawn.
        const cv::Mat& cloud = scene.frame->cloud;
        int checked = 0;
        int drawn = 0;
        for (int i = 0; i < cloud.rows * cloud.cols; i += 37) {
            const cv::Vec3f& p = cloud.at<cv::Vec3f>(i / cloud.cols, i % cloud.cols);
            const auto px = view->renderer().project({p[0], p[1], p[2]});
            QVERIFY(px.has_value());
            if (px->x() < 2 || px->y() < 2 || px->x() > 637 || px->y() > 477) continue;
            ++checked;
            if (near(image, *px, [](QRgb c) { return !isBackground(c); })) ++drawn;
        }
        QVERIFY2(checked > 2000, qPrintable(QString("only %1 points on screen").arg(checked)));
        const double ratio = double(drawn) / checked;
        QVERIFY2(ratio > 0.97, qPrintable(QString("drawn at %1 of projected points").arg(ratio)));
        image.save(test::screenshotPath("cloud_view_plate.png"));
    }

    void emptySceneIsMostlyBackground() {
        view->setScene(CloudScene{});
        view->renderNow();
        const double empty = nonBackgroundFraction(view->lastRender());
        view->setScene(scene);
        view->renderNow();
        const double full = nonBackgroundFraction(view->lastRender());
        QVERIFY2(empty < 0.02, qPrintable(QString("empty scene covers %1").arg(empty)));
        QVERIFY2(full > 0.1, qPrintable(QString("plate scene covers %1").arg(full)));
    }

    void depthColoursAndTargetHighlight() {
        view->setScene(scene);
        view->renderNow();
        // Near (plate, 700 mm) is red, far (table, 800 mm) is blue.
        const auto platePx = view->renderer().project({0.0, 0.0, 700.0});
        const auto tablePx = view->renderer().project({-200.0, -150.0, 800.0});
        QVERIFY(platePx && tablePx);
        const QImage depthImage = view->lastRender();
        QVERIFY(near(depthImage, *platePx, [](QRgb c) { return qRed(c) > 180 && qBlue(c) < 90; }));
        QVERIFY(near(depthImage, *tablePx, [](QRgb c) { return qBlue(c) > 180 && qRed(c) < 90; }));

        // Mark the plate as the target: it turns magenta.
        const cv::Mat& cloud = scene.frame->cloud;
        scene.targetMask = cv::Mat::zeros(cloud.size(), CV_8UC1);
        for (int y = 0; y < cloud.rows; ++y)
            for (int x = 0; x < cloud.cols; ++x)
                if (cloud.at<cv::Vec3f>(y, x)[2] < 750.0f) scene.targetMask.at<uchar>(y, x) = 255;
        scene.plane = ui::TargetPlane{{0.0, 0.0, 700.0}, {0.0, 0.0, -1.0}, 110.0};
        view->setScene(scene);
        view->renderNow();
        QVERIFY(view->renderer().displayedTargetPointCount() > 2000);
        const QImage marked = view->lastRender();
        const auto edgePx = view->renderer().project({50.0, 50.0, 700.0});
        QVERIFY(edgePx);
        QVERIFY(near(marked, *edgePx, [](QRgb c) {
            return qRed(c) > 200 && qBlue(c) > 180 && qGreen(c) < 150;
        }));
        marked.save(test::screenshotPath("cloud_view_target.png"));
    }

    void rotateThenResetRestoresTheView() {
        view->setScene(scene);
        view->renderNow();
        const QImage initial = view->lastRender();
        QTest::mousePress(view, Qt::LeftButton, {}, QPoint(300, 200));
        for (int i = 1; i <= 5; ++i) {
            QMouseEvent move(QEvent::MouseMove, QPointF(300 + 20 * i, 200),
                             view->mapToGlobal(QPointF(300 + 20 * i, 200)), Qt::NoButton,
                             Qt::LeftButton, Qt::NoModifier);
            QCoreApplication::sendEvent(view, &move);
        }
        QTest::mouseRelease(view, Qt::LeftButton, {}, QPoint(400, 200));
        view->renderNow();
        QVERIFY(view->lastRender() != initial);
        view->resetView();
        view->renderNow();
        QCOMPARE(view->lastRender(), initial);
    }

    void rendersAreCoalesced() {
        view->setScene(scene);
        view->renderNow();
        const int before = view->renderCount();
        for (int i = 0; i < 20; ++i) view->setScene(scene);  // a burst of frames
        QTest::qWait(3 * CloudView::kMinRenderIntervalMs);
        const int renders = view->renderCount() - before;
        QVERIFY2(renders >= 1 && renders <= 2,
                 qPrintable(QString("%1 renders for a burst of 20 frames").arg(renders)));
    }
};

QTEST_MAIN(CloudViewTest)
#include "tst_cloud_view.moc"
