// Contour following on the whole application: in the real window on the simulated cell (scene
// contour-car, on the simulated clock, so a busy machine slows the cell down instead of
// changing the figures), the operator switches to contour mode, clicks the start and the end
// point on the image view (zoomed, so the click mapping is really exercised), sees the path
// drawn, re-picks a point before starting, and presses Start. The robot approaches the start,
// follows the bonnet and windscreen to the end and stops there; the ground truth of the cell
// says where the image centre really is on the car when it stops.
#include "ui/ImageView.h"
#include "ui/ModeBar.h"
#include "ui/PickAnchor.h"

#include <QAbstractButton>
#include <QElapsedTimer>
#include <QPushButton>
#include <QTest>

#include "CellWindowFixture.h"
#include "ScreenshotDir.h"

#include <algorithm>
#include <cmath>

using namespace vgr;

namespace {

// The widget pixel whose centre shows image pixel `px` (the inverse of ImageView::pixelAt at
// a magnification of at least 1, which the test sets).
QPoint widgetPixelFor(const ui::ImageView& view, QPoint px) {
    const QPointF w = view.imageToWidget(QPointF(px) + QPointF(0.5, 0.5));
    return QPoint(int(std::floor(w.x())), int(std::floor(w.y())));
}

QAbstractButton* modeButton(ui::ModeBar& bar, const QString& text) {
    for (auto* b : bar.findChildren<QAbstractButton*>())
        if (b->text() == text) return b;
    return nullptr;
}

// The true point of the car under the image centre now (base frame, mm), or nullopt when the
// optical axis sees nothing.
std::optional<Eigen::Vector3d> surfaceUnderImageCentre(sim::SimCell& cell,
                                                       const SessionSnapshot& s) {
    if (!s.frame) return std::nullopt;
    const auto truth = cell.truthOfFrame(s.frame->sequence);
    if (!truth || truth->centreDepthMm <= 0.0) return std::nullopt;
    return truth->cameraInBase * Eigen::Vector3d(0.0, 0.0, truth->centreDepthMm);
}

double planDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::hypot(a.x() - b.x(), a.y() - b.y());
}

// The fraction of `samples` points along the widget segment a→b (its middle 80 %) that have a
// near-white pixel within 1 px: the dashed path line, against a textured image.
double whiteAlong(const QImage& image, QPointF a, QPointF b, int samples = 60) {
    int hits = 0;
    for (int i = 0; i < samples; ++i) {
        const QPointF p = a + (b - a) * (0.1 + 0.8 * i / (samples - 1));
        bool white = false;
        for (int dy = -1; dy <= 1 && !white; ++dy)
            for (int dx = -1; dx <= 1 && !white; ++dx) {
                const QPoint q(int(std::lround(p.x())) + dx, int(std::lround(p.y())) + dy);
                if (!image.rect().contains(q)) continue;
                const QColor c = image.pixelColor(q);
                white = c.red() > 225 && c.green() > 225 && c.blue() > 225;
            }
        if (white) ++hits;
    }
    return double(hits) / samples;
}

// Is there a pixel within `radius` of `at` for which `pred` holds?
template <class Pred>
bool colourNear(const QImage& image, QPoint at, int radius, Pred pred) {
    for (int dy = -radius; dy <= radius; ++dy)
        for (int dx = -radius; dx <= radius; ++dx) {
            const QPoint q = at + QPoint(dx, dy);
            if (image.rect().contains(q) && pred(image.pixelColor(q))) return true;
        }
    return false;
}

}  // namespace

class AppContourTest : public QObject {
    Q_OBJECT
  private slots:
    void pickRepickAndRunTheContourToItsEnd() {
        QElapsedTimer wall;
        wall.start();
        test::CellWindowFixture app("sim:contour-car", true,
                                    test::CellWindowFixture::Clock::Simulated);
        QVERIFY2(app.ok(), app.error().c_str());
        const sim::SceneDefaults& defaults = app.cell().scene().defaults;
        QVERIFY2(defaults.hasContour, "contour-car names no contour start and end");
        QVERIFY(app.waitFor([](const SessionSnapshot& s) { return s.frame != nullptr; }, 5.0));
        app.pump(0.2);  // the first image is on screen

        // The scene's contour points, where they are in the first image (about (320, 90) and
        // (320, 403)).
        const auto startPx = app.pixelOf(defaults.contourStartMm);
        const auto endPx = app.pixelOf(defaults.contourEndMm);
        QVERIFY2(startPx && endPx, "the contour points are not in the first image");
        qInfo("contour start pixel (%d, %d), end pixel (%d, %d)", startPx->x(), startPx->y(),
              endPx->x(), endPx->y());

        // Contour mode, by the mode bar's button.
        ui::MainWindow& window = app.window();
        QAbstractButton* contourButton = modeButton(*window.modeBar(), QObject::tr("Contour"));
        QVERIFY(contourButton != nullptr);
        QTest::mouseClick(contourButton, Qt::LeftButton);
        QCOMPARE(window.modeBar()->pickMode(), ui::PickMode::Contour);

        // The operator has zoomed in a little and panned: clicks must still land on the pixel.
        ui::ImageView* view = window.imageView();
        view->setView(1.25, QPointF(330.0, 250.0));
        const auto clickAt = [view](QPoint px) {
            const QPoint w = widgetPixelFor(*view, px);
            if (!view->rect().contains(w) || view->pixelAt(w) != px) return false;
            QTest::mouseClick(view, Qt::LeftButton, {}, w);
            return true;
        };

        // First a careless start, 40 px off, then the end: the path is set.
        const QPoint wrongStart = *startPx + QPoint(0, 40);
        QVERIFY2(clickAt(wrongStart), "the start pixel does not map onto the zoomed view");
        QVERIFY(window.hasPendingContour());
        QCOMPARE(window.pendingContour().hasEnd, false);
        QVERIFY2(clickAt(*endPx), "the end pixel does not map onto the zoomed view");
        QCOMPARE(window.pendingContour().startPx, cv::Point2i(wrongStart.x(), wrongStart.y()));
        QCOMPARE(window.pendingContour().endPx, cv::Point2i(endPx->x(), endPx->y()));
        QVERIFY(window.pendingContour().hasEnd);

        // Re-pick before starting: a third click moves the point it is nearer to (the start);
        // the end stays where it was.
        QVERIFY(clickAt(*startPx));
        QCOMPARE(window.pendingContour().startPx, cv::Point2i(startPx->x(), startPx->y()));
        QCOMPARE(window.pendingContour().endPx, cv::Point2i(endPx->x(), endPx->y()));
        // The runtime got the re-picked points.
        const auto picked = app.waitFor(
            [&](const SessionSnapshot& s) {
                return s.contour && s.contour->hasEnd &&
                       s.contour->startPx == cv::Point2i(startPx->x(), startPx->y());
            },
            1.0);
        QVERIFY2(picked && picked->contour && picked->contour->hasEnd &&
                     picked->contour->endPx == cv::Point2i(endPx->x(), endPx->y()),
                 "the session did not receive the re-picked contour points");

        // The view draws the path: the overlay holds both points, a dashed white line runs
        // between them, the green start and red end markers sit where they were clicked.
        window.refresh();
        QVERIFY(view->overlay().contourStart && view->overlay().contourEnd);
        QCOMPARE(*view->overlay().contourStart, QPointF(*startPx));
        QCOMPARE(*view->overlay().contourEnd, QPointF(*endPx));
        const QImage shown = view->grab().toImage();
        const QPointF a = view->imageToWidget(QPointF(*startPx));
        const QPointF b = view->imageToWidget(QPointF(*endPx));
        const double onLine = whiteAlong(shown, a, b);
        const double beside = whiteAlong(shown, a + QPointF(25, 0), b + QPointF(25, 0));
        qInfo("near-white along the path line %.2f, 25 px beside it %.2f", onLine, beside);
        QVERIFY2(onLine > 0.5 && onLine > beside + 0.3, "no path line between start and end");
        QVERIFY(colourNear(shown, a.toPoint(), 8, [](const QColor& c) {
            return c.green() > c.red() + 60 && c.green() > c.blue() + 40;
        }));
        QVERIFY(colourNear(shown, b.toPoint(), 8, [](const QColor& c) {
            return c.red() > c.green() + 80 && c.red() > c.blue() + 80;
        }));
        window.grab().save(test::screenshotPath("app_contour_picked.png"));

        const Eigen::Vector3d cameraAtPick = app.cameraInBase();
        // The tracker measures the picked points on its next frame; then Start runs the path.
        app.pump(0.5);
        QTest::mouseClick(window.modeBar()->startButton(), Qt::LeftButton);
        const auto started = app.waitFor(
            [](const SessionSnapshot& s) {
                return s.mode == OperatorMode::ContourApproach ||
                       s.mode == OperatorMode::ContourRunning;
            },
            1.0);
        QVERIFY2(started && (started->mode == OperatorMode::ContourApproach ||
                             started->mode == OperatorMode::ContourRunning),
                 started ? started->statusText.c_str() : "no snapshot");
        const double startedAtS = wall.elapsed() / 1000.0;

        // Approach, then about 330 mm at 50 mm/s; the runtime says when the end is reached.
        // A line every 2 simulated seconds says how it goes (ground truth distance to the end,
        // camera rate, watchdog holds), so a failure explains itself. The 14 s allowed are for
        // motion: time the watchdog held the robot for stale camera data is added, up to 45 s
        // in all, and reported (none on the simulated clock).
        bool sawRunning = false;
        double nextReportS = 0.0, fpsSum = 0.0;
        int fpsSamples = 0;
        const std::uint64_t holdsAtStart = app.session().snapshot()->watchdogHolds;
        double heldS = 0.0;
        const double runningFromS = app.now();
        const auto finished = app.waitFor(
            [&](const SessionSnapshot& s) {
                if (s.mode == OperatorMode::ContourRunning) sawRunning = true;
                fpsSum += s.stats.cameraFps;
                ++fpsSamples;
                const double t = app.now() - runningFromS;
                heldS = static_cast<double>(s.watchdogHolds - holdsAtStart) /
                        std::max(1.0, s.stats.controlRateHz);
                if (t >= nextReportS) {
                    nextReportS += 2.0;
                    const auto on = surfaceUnderImageCentre(app.cell(), s);
                    qInfo(
                        "%4.1f s %s: %.0f mm from the end, %.0f mm/s, camera %.1f fps, "
                        "latency %.0f ms, held %.1f s, clamped %llu",
                        t, s.statusText.c_str(),
                        on ? planDistance(*on, defaults.contourEndMm) : -1.0,
                        s.robot.toolVelocity.head<3>().norm(), s.stats.cameraFps,
                        s.stats.cameraToCommandLatencyMs, heldS,
                        static_cast<unsigned long long>(s.clampedCommands));
                }
                const bool over = s.mode != OperatorMode::ContourApproach &&
                                  s.mode != OperatorMode::ContourRunning;
                return over || t - heldS > 14.0;
            },
            45.0);
        QVERIFY(finished);
        window.refresh();
        window.grab().save(test::screenshotPath("app_contour_finished.png"));
        const double meanFps = fpsSamples > 0 ? fpsSum / fpsSamples : 0.0;
        qInfo(
            "contour: started at %.1f s, %s at %.1f s: %s; camera %.1f fps on average "
            "(scene %.0f fps), %llu watchdog holds",
            startedAtS, toString(finished->mode), wall.elapsed() / 1000.0,
            finished->statusText.c_str(), meanFps, app.cell().scene().camera.fps,
            static_cast<unsigned long long>(finished->watchdogHolds));
        QVERIFY2(sawRunning, "the contour never left its approach");

        // The robot has turned and moved the camera: the start and end markers moved with the
        // car, onto where its picked points are in the image on screen (the true camera pose
        // of that frame), not left on the pixels clicked.
        window.refresh();
        const auto drawn = app.session().snapshot();  // the one the window just drew
        const auto shownTruth = app.cell().truthOfFrame(drawn->frame->sequence);
        QVERIFY(shownTruth && view->overlay().contourStart);
        const double cameraMovedMm = (shownTruth->cameraInBase.translation() - cameraAtPick).norm();
        const auto markerError = [&](const Eigen::Vector3d& pointInBase, QPointF marker) {
            const auto px =
                ui::projectIntoImage(pointInBase, drawn->intrinsics, shownTruth->cameraInBase);
            return px ? QLineF(marker, QPointF(px->x(), px->y())).length() : 1e9;
        };
        const double startOffPx =
            markerError(defaults.contourStartMm, *view->overlay().contourStart);
        const double clickedOffPx = markerError(defaults.contourStartMm, QPointF(*startPx));
        qInfo(
            "camera moved %.0f mm since the pick; start marker %.1f px from the start point in "
            "the shown image (the clicked pixel is %.0f px from it)",
            cameraMovedMm, startOffPx, clickedOffPx);
        QVERIFY(cameraMovedMm > 50.0);
        QVERIFY2(startOffPx < 6.0, "the start marker did not follow the car");
        if (view->overlay().contourEnd) {
            const double endOffPx = markerError(defaults.contourEndMm, *view->overlay().contourEnd);
            qInfo("end marker %.1f px from the end point", endOffPx);
            QVERIFY2(endOffPx < 6.0, "the end marker did not follow the car");
        }

        // (Not QCOMPARE on modes: QTest would free the static text of vgr::toString.)
        const bool reachedEnd = finished->mode == OperatorMode::Idle &&
                                finished->statusText.find("reached the end") != std::string::npos;
        QVERIFY2(reachedEnd,
                 qPrintable(QStringLiteral("%1: %2 (camera %3 fps of %4; robot held %5 s)")
                                .arg(toString(finished->mode),
                                     QString::fromStdString(finished->statusText))
                                .arg(meanFps, 0, 'f', 1)
                                .arg(app.cell().scene().camera.fps)
                                .arg(heldS, 0, 'f', 1)));

        // Stopped, and stopped at the end: the car's surface under the image centre is near the
        // scene's end point (plan view) and at its height, far from the start: 1.2-1.3 mm in
        // two runs on the simulated clock at load 7 (1.0-2.0 mm in 14 real-time runs at 30 fps).
        const auto atRest = app.waitFor(
            [](const SessionSnapshot& s) { return s.robot.toolVelocity.head<3>().norm() < 1.0; },
            1.5);
        QVERIFY2(atRest && atRest->robot.toolVelocity.head<3>().norm() < 1.0,
                 "the robot is still moving 1.5 s after the contour finished");
        app.pump(0.3);  // a frame taken at rest
        const auto surface = surfaceUnderImageCentre(app.cell(), *app.session().snapshot());
        QVERIFY2(surface, "the image centre sees nothing at the end of the contour");
        const double toEnd = planDistance(*surface, defaults.contourEndMm);
        const double fromStart = planDistance(*surface, defaults.contourStartMm);
        qInfo(
            "at rest: image centre on (%.1f, %.1f, %.1f) mm; %.1f mm from the end point "
            "(plan), %.1f mm from the start; whole test %.1f s",
            surface->x(), surface->y(), surface->z(), toEnd, fromStart, wall.elapsed() / 1000.0);
        const double endBound = 2.5;
        qInfo("distance to the end bound %.1f mm", endBound);
        QVERIFY(fromStart > 150.0);
        QVERIFY(toEnd < endBound);
        QVERIFY(std::abs(surface->z() - defaults.contourEndMm.z()) < 20.0);
    }
};

QTEST_MAIN(AppContourTest)
#include "test_app_contour.moc"
