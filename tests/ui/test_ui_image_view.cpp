// The image view maps widget pixels to image pixels exactly, under zoom and pan, and its wheel
// zoom keeps the point under the cursor fixed.
#include "ui/ImageView.h"

#include <QSignalSpy>
#include <QTest>

using vgr::ui::ImageView;

class ImageViewTest : public QObject {
    Q_OBJECT
  private:
    ImageView* view = nullptr;

  private slots:
    void init() {
        view = new ImageView;
        // Widget exactly the image size: at zoom 1 one widget pixel is one image pixel.
        view->resize(640, 480);
        QImage image(640, 480, QImage::Format_Grayscale8);
        image.fill(100);
        view->setImage(image);
        view->show();
        QVERIFY(QTest::qWaitForWindowExposed(view));
    }
    void cleanup() { delete view; }

    void clickAtFitMapsOneToOne() {
        QSignalSpy spy(view, &ImageView::pixelClicked);
        QTest::mouseClick(view, Qt::LeftButton, {}, QPoint(123, 45));
        QCOMPARE(spy.count(), 1);
        QCOMPARE(spy.at(0).at(0).toPoint(), QPoint(123, 45));
    }

    void clickUnderZoomAndPan() {
        // Zoom 2, image point (100, 80) at the widget centre (320, 240): widget (340, 250) is
        // 20 and 10 widget pixels off the centre = 10 and 5 image pixels.
        view->setView(2.0, QPointF(100.0, 80.0));
        QSignalSpy spy(view, &ImageView::pixelClicked);
        QTest::mouseClick(view, Qt::LeftButton, {}, QPoint(340, 250));
        QCOMPARE(spy.count(), 1);
        QCOMPARE(spy.at(0).at(0).toPoint(), QPoint(110, 85));
        // Zoom 4: widget (1, 1) is 319 and 239 widget pixels left and up of the centre pixel
        // = 79.75 and 59.75 image px. (QPoint(0, 0) would mean "the widget centre" to QTest.)
        view->setView(4.0, QPointF(300.0, 200.0));
        QTest::mouseClick(view, Qt::LeftButton, {}, QPoint(1, 1));
        QCOMPARE(spy.at(1).at(0).toPoint(), QPoint(220, 140));
    }

    void rightDragPans() {
        view->setView(2.0, QPointF(320.0, 240.0));
        QTest::mousePress(view, Qt::RightButton, {}, QPoint(300, 200));
        QMouseEvent move(QEvent::MouseMove, QPointF(340, 260), view->mapToGlobal(QPointF(340, 260)),
                         Qt::NoButton, Qt::RightButton, Qt::NoModifier);
        QCoreApplication::sendEvent(view, &move);
        QTest::mouseRelease(view, Qt::RightButton, {}, QPoint(340, 260));
        // Dragged by (40, 60) widget px at scale 2: the centre moved by (-20, -30) image px.
        QCOMPARE(view->viewCentre(), QPointF(300.0, 210.0));
        QSignalSpy spy(view, &ImageView::pixelClicked);
        QTest::mouseClick(view, Qt::LeftButton, {}, QPoint(320, 240));
        QCOMPARE(spy.at(0).at(0).toPoint(), QPoint(300, 210));
    }

    void wheelZoomKeepsCursorPoint() {
        const QPointF cursor(500, 100);
        const QPointF before = view->widgetToImage(cursor);
        QWheelEvent wheel(cursor, view->mapToGlobal(cursor), QPoint(), QPoint(0, 240), Qt::NoButton,
                          Qt::NoModifier, Qt::NoScrollPhase, false);
        QCoreApplication::sendEvent(view, &wheel);
        QVERIFY(std::abs(view->zoom() - 1.5625) < 1e-9);  // two notches of 1.25
        const QPointF after = view->widgetToImage(cursor);
        QVERIFY2(std::abs(after.x() - before.x()) < 1e-6 && std::abs(after.y() - before.y()) < 1e-6,
                 "the image point under the cursor moved");
    }

    void clickOutsideImageIsIgnored() {
        view->resize(800, 480);  // 80 px of background either side at zoom 1
        QTRY_COMPARE(view->width(), 800);
        QSignalSpy spy(view, &ImageView::pixelClicked);
        QTest::mouseClick(view, Qt::LeftButton, {}, QPoint(20, 240));
        QCOMPARE(spy.count(), 0);
        QTest::mouseClick(view, Qt::LeftButton, {}, QPoint(80, 0));
        QCOMPARE(spy.count(), 1);
        QCOMPARE(spy.at(0).at(0).toPoint(), QPoint(0, 0));
    }

    void dragIsNotAClick() {
        QSignalSpy spy(view, &ImageView::pixelClicked);
        QTest::mousePress(view, Qt::LeftButton, {}, QPoint(100, 100));
        QMouseEvent move(QEvent::MouseMove, QPointF(130, 100), view->mapToGlobal(QPointF(130, 100)),
                         Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
        QCoreApplication::sendEvent(view, &move);
        QTest::mouseRelease(view, Qt::LeftButton, {}, QPoint(130, 100));
        QCOMPARE(spy.count(), 0);
    }
};

QTEST_MAIN(ImageViewTest)
#include "test_ui_image_view.moc"
