// The cloud view shows the cloud on Mesa: pixels other than the background where the points
// project, the target in its highlight colour, depth as colour, and a reset that restores
// the view exactly.
#include "ui/CloudRenderer.h"
#include "ui/CloudView.h"

#include <QTest>
#include <QToolButton>

#include "FakeOperatorSession.h"
#include "ScreenshotDir.h"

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

// Left-drags across the view, as the operator rotates the cloud.
void dragRotate(CloudView* view, int dx) {
    QTest::mousePress(view, Qt::LeftButton, {}, QPoint(300, 200));
    for (int i = 1; i <= 5; ++i) {
        const QPointF at(300 + dx * i / 5.0, 200);
        QMouseEvent move(QEvent::MouseMove, at, view->mapToGlobal(at), Qt::NoButton, Qt::LeftButton,
                         Qt::NoModifier);
        QCoreApplication::sendEvent(view, &move);
    }
    QTest::mouseRelease(view, Qt::LeftButton, {}, QPoint(300 + dx, 200));
}

// What a view that has just been opened shows for `scene`: the automatic framing.
QImage freshRender(const CloudScene& scene, QSize size) {
    CloudView fresh;
    fresh.resize(size);
    fresh.show();
    if (!QTest::qWaitForWindowExposed(&fresh)) return {};
    fresh.setScene(scene);
    fresh.renderNow();
    return fresh.lastRender();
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
        QVERIFY(near(marked, *edgePx,
                     [](QRgb c) { return qRed(c) > 200 && qBlue(c) > 180 && qGreen(c) < 150; }));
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

    void newFramesKeepTheOperatorsView() {
        view->setScene(scene);
        view->renderNow();
        dragRotate(view, 100);
        view->renderNow();
        const Eigen::Vector3d probe(40.0, -30.0, 720.0);
        const auto before = view->renderer().project(probe);
        // The robot moves: the plate shifts in the camera frame, frame after frame.
        for (int i = 1; i <= 3; ++i) {
            test::SyntheticPlate moved;
            moved.plateCentreXMm = 30.0 * i;
            CloudScene next = scene;
            next.frame = test::makePlateFrame(scene.intrinsics, moved, 1 + i);
            view->setScene(next);
            view->renderNow();
        }
        const auto after = view->renderer().project(probe);
        QVERIFY(before && after);
        QVERIFY2(QLineF(*before, *after).length() < 1e-6,
                 qPrintable(QString("new frames moved the view: (%1, %2) -> (%3, %4)")
                                .arg(before->x())
                                .arg(before->y())
                                .arg(after->x())
                                .arg(after->y())));
    }

    void resetFramesTheCurrentCloud() {
        view->setScene(scene);
        view->renderNow();
        dragRotate(view, 120);
        // The camera came down to 300 mm above the table: a much nearer cloud.
        CloudScene nearer = scene;
        nearer.frame =
            test::makePlateFrame(scene.intrinsics, test::SyntheticPlate{380.0, 300.0}, 2);
        view->setScene(nearer);
        view->renderNow();
        const QImage rotated = view->lastRender();
        QTest::mouseClick(view->findChild<QToolButton*>(), Qt::LeftButton);  // "Reset view"
        view->renderNow();
        const QImage expected = freshRender(nearer, view->size());
        QVERIFY(!expected.isNull());
        QVERIFY(view->lastRender() != rotated);
        // The same picture a newly opened view gives for this cloud, which is framed on it.
        QCOMPARE(view->lastRender(), expected);
        const auto platePx = view->renderer().project({0.0, 0.0, 300.0});
        QVERIFY(platePx && QRectF(0, 0, 640, 480).contains(*platePx));
        QVERIFY(nonBackgroundFraction(view->lastRender()) > 0.1);
    }

    // The robot brings the camera from 780 mm down to 300 mm: a view the operator has not
    // touched follows, framing the nearer cloud as a new view would; a rotated one stays.
    void anUntouchedViewFollowsTheCameraIn() {
        view->setScene(scene);
        view->renderNow();
        CloudScene nearer = scene;
        nearer.frame =
            test::makePlateFrame(scene.intrinsics, test::SyntheticPlate{380.0, 300.0}, 2);
        view->setScene(nearer);
        view->renderNow();
        QCOMPARE(view->lastRender(), freshRender(nearer, view->size()));

        view->setScene(scene);
        view->renderNow();
        dragRotate(view, 80);
        view->renderNow();
        const auto before = view->renderer().project({40.0, -30.0, 720.0});
        view->setScene(nearer);
        view->renderNow();
        const auto after = view->renderer().project({40.0, -30.0, 720.0});
        QVERIFY(before && after);
        QVERIFY2(QLineF(*before, *after).length() < 1e-6, "a rotated view was re-framed");
    }

    void anotherCellIsFramedOnItsFirstCloud() {
        view->setScene(scene);
        view->renderNow();
        dragRotate(view, -90);
        CloudScene nearer = scene;
        nearer.frame =
            test::makePlateFrame(scene.intrinsics, test::SyntheticPlate{380.0, 300.0}, 2);
        // Another cell connects: the view frames its first cloud with points, even after an
        // empty one, and keeps the operator's view on the frames after that.
        view->frameNextCloud();
        view->setScene(CloudScene{});
        view->setScene(nearer);
        view->renderNow();
        QCOMPARE(view->lastRender(), freshRender(nearer, view->size()));
        dragRotate(view, 60);
        view->renderNow();
        const QImage rotated = view->lastRender();
        view->setScene(nearer);
        view->renderNow();
        QCOMPARE(view->lastRender(), rotated);
    }

    void aCameraOfOtherIntrinsicsIsFramedAtOnce() {
        view->setScene(scene);
        view->renderNow();
        dragRotate(view, 100);
        CloudScene other;
        other.intrinsics.width = 320;
        other.intrinsics.height = 240;
        other.intrinsics.fx = other.intrinsics.fy = 400.0;
        other.intrinsics.cx = 159.5;
        other.intrinsics.cy = 119.5;
        other.frame = test::makePlateFrame(other.intrinsics, test::SyntheticPlate{}, 7);
        view->setScene(other);
        view->renderNow();
        QCOMPARE(view->lastRender(), freshRender(other, view->size()));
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
#include "test_ui_cloud_view.moc"
