// The Stereo tab on the simulated cell, with real widgets: on the matched paper scene (the
// cloud matched by the stereo pipeline on the rendered pair) it shows a coloured disparity
// with matched pixels, the right image and the figures; a parameter changed in the tab reaches
// the running matcher; Save writes the stereo_matcher block into the cell file, which reads
// back with it. On a ray-cast scene the tab says the camera has no stereo matcher.

#include "app/CellFile.h"
#include "app/CellFileSave.h"
#include "ui/DisparityImage.h"
#include "ui/FittedImage.h"
#include "ui/StereoMatcherForm.h"
#include "ui/StereoTab.h"

#include <QDeadlineTimer>
#include <QFile>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>

#include "CellWindowFixture.h"
#include "ScreenshotDir.h"
#include "tests/SanitizerScale.h"

#include <cmath>
#include <functional>

using namespace vgr;

namespace {

// A cell file on the matched paper scene, with a key the save must keep.
QString writeMatchedCell(const QTemporaryDir& dir) {
    const QString scene = QStringLiteral(VGR_SCENES_DIR "/matched/paper-tracking.json");
    const QString path = dir.filePath("matched-cell.json");
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly)) return {};
    file.write(QStringLiteral("{\n  \"name\": \"matched-paper\",\n  \"camera\": {\"uri\": "
                              "\"sim:%1\"},\n  \"robot\": {\"uri\": \"sim:%1\"},\n  \"gains\": "
                              "\"default\"\n}\n")
                   .arg(scene)
                   .toUtf8());
    return path;
}

ui::StereoTab& showStereoTab(test::CellWindowFixture& app) {
    ui::StereoTab& tab = *app.window().stereoTab();
    app.window().sideTabs()->setCurrentWidget(&tab);
    return tab;
}

// Refreshes the window until the tab has shown a view that satisfies `done`.
bool waitForTab(test::CellWindowFixture& app, const std::function<bool()>& done, double s) {
    // An upper bound on the real-time clock, times the sanitizer's factor: never a figure.
    const auto deadline = QDeadlineTimer(static_cast<qint64>(s * 1000.0 * test::realTimeScale()));
    while (!deadline.hasExpired()) {
        app.pump(0.05);
        app.window().refresh();
        if (done()) return true;
    }
    return false;
}

}  // namespace

class AppStereoTabTest : public QObject {
    Q_OBJECT
  private slots:
    void matchedSceneShowsDisparityFiguresAndSavesItsParameters() {
        QTemporaryDir dir;
        const QString cellPath = writeMatchedCell(dir);
        QVERIFY(!cellPath.isEmpty());
        test::CellWindowFixture app("cell:" + cellPath.toStdString());
        QVERIFY2(app.ok(), app.error().c_str());
        ui::StereoTab& tab = showStereoTab(app);
        QVERIFY(tab.hasMatcher());

        // The disparity of a matched frame: the scene's printed patterns and plates match.
        QVERIFY2(waitForTab(
                     app, [&] { return tab.figures().frameSequence > 0; }, 30.0),
                 "no matched frame reached the Stereo tab");
        const QImage disparity = tab.disparityView()->image();
        QCOMPARE(disparity.size(), QSize(640, 480));
        QVERIFY(!tab.rightView()->image().isNull());
        // Measured 22-23 % of the image matched on the first frame: the plates. The leftmost
        // 256 columns cannot be, and the texture threshold leaves the plain table unmatched.
        const double share = tab.figures().matchedShare;
        qInfo("matched share %.3f, stereo step %.1f ms, full frame %.1f/s at 1/%d", share,
              tab.figures().stereoStepMs, tab.figures().fullFrameRateHz,
              tab.figures().fullFrameScale);
        QVERIFY2(share > 0.15 && share < 0.45, qPrintable(tab.figuresText()));
        int coloured = 0;
        for (int y = 0; y < disparity.height(); y += 4)
            for (int x = 0; x < disparity.width(); x += 4)
                if (disparity.pixel(x, y) != qRgb(0, 0, 0)) ++coloured;
        QVERIFY2(coloured > 0.12 * (160 * 120), "the disparity image has no coloured pixels");
        QVERIFY(tab.figures().stereoStepMs > 0.0);
        QVERIFY2(tab.figuresText().contains("SGBM, 160 disparities from 96, block 5"),
                 qPrintable(tab.figuresText()));

        // A plate clicked: the share matched at the target joins the figures. The leftmost
        // 256 columns (96 + 160 disparities) cannot be matched: the plate nearest the image's
        // centre, where the newest view has a disparity.
        std::optional<QPoint> px;
        double bestDistance = 1e9;
        const auto view = app.cellSession().camera()->stereoMatching()->newestStereoView();
        QVERIFY(view);
        for (const auto& object : app.cell().scene().objects) {
            const auto at = app.pixelOf(app.objectInBase(object.name));
            if (!at || at->x() < 300 || at->x() >= 640 || at->y() < 0 || at->y() >= 480) continue;
            if (view->disparity.at<float>(at->y(), at->x()) <= 0.0f) continue;
            const double d = std::hypot(at->x() - 320.0, at->y() - 240.0);
            if (d < bestDistance) {
                bestDistance = d;
                px = at;
            }
        }
        QVERIFY2(px, "no plate with a disparity in the matched part of the image");
        app.session().selectTarget({px->x(), px->y()});
        // The figure of a focused view whose frame is that of the target's outline (a view
        // behind the selection is unfocused and is not judged by it).
        QVERIFY2(waitForTab(
                     app,
                     [&] {
                         return tab.figures().matchedShareTarget.has_value() &&
                                tab.figures().fullFrameScale == 4;
                     },
                     20.0),
                 qPrintable(QString::fromStdString(app.session().snapshot()->statusText)));
        // Measured 0.85-0.86, also under two busy loops: the plate carries a printed texture;
        // the texture threshold drops the blocks inside its plainest cells.
        const double atTarget = *tab.figures().matchedShareTarget;
        qInfo("matched at the target %.3f: %s", atTarget, qPrintable(tab.figuresText()));
        QVERIFY2(atTarget > 0.8, qPrintable(tab.figuresText()));
        // Focused on the target: the full frame at 1/4 resolution, at the rate the matcher
        // runs on the steady clock (measured 1.9 per second with 390 ms steps while a build
        // loaded the machine; the camera gives 30).
        QCOMPARE(tab.figures().fullFrameScale, 4);
        QVERIFY2(tab.figures().fullFrameRateHz > 0.5 && tab.figures().fullFrameRateHz <= 31.0,
                 qPrintable(tab.figuresText()));

        // A parameter changed in the tab reaches the running matcher.
        StereoMatching* matching = app.cellSession().camera()->stereoMatching();
        QVERIFY(matching);
        QSpinBox* block = tab.form()->spinBox("blockSize");
        QVERIFY(block);
        block->setValue(7);
        QSpinBox* uniqueness = tab.form()->spinBox("uniquenessRatio");
        uniqueness->setValue(12);
        QVERIFY2(waitForTab(
                     app,
                     [&] {
                         const auto view = matching->newestStereoView();
                         return view && view->matcher.blockSize == 7 &&
                                view->matcher.uniquenessRatio == 12;
                     },
                     20.0),
                 "the matcher never ran with the tab's block size");
        QVERIFY2(waitForTab(
                     app, [&] { return tab.figuresText().contains("block 7"); }, 10.0),
                 qPrintable(tab.figuresText()));

        // Settings OpenCV would refuse are named and never sent.
        QSpinBox* p1 = tab.form()->spinBox("P1");
        QSpinBox* p2 = tab.form()->spinBox("P2");
        p1->setValue(3000);
        p2->setValue(1000);
        QVERIFY2(tab.form()->problem().startsWith("P2"), qPrintable(tab.form()->problem()));
        p2->setValue(0);
        p1->setValue(0);
        QVERIFY(tab.form()->problem().isEmpty());

        // Save: the block goes into the cell file, the rest stays, and it reads back.
        QTest::mouseClick(tab.saveButton(), Qt::LeftButton);
        QVERIFY2(waitForTab(
                     app, [&] { return tab.saveMessage().startsWith("Saved"); }, 10.0),
                 qPrintable(tab.saveMessage()));
        const auto saved = app::loadCellFile(cellPath.toStdString());
        QVERIFY2(saved, saved ? "" : saved.error().c_str());
        QCOMPARE(QString::fromStdString(saved->name), QString("matched-paper"));
        QVERIFY(saved->stereoMatcher);
        QCOMPARE(saved->stereoMatcher->blockSize, 7);
        QCOMPARE(saved->stereoMatcher->uniquenessRatio, 12);
        QCOMPARE(saved->stereoMatcher->minDisparity, 96);
        QCOMPARE(saved->stereoMatcher->numDisparities, 160);
        app.window().grab().save(test::screenshotPath("app_stereo_tab.png"));
    }

    void theSavedBlockIsWhatTheCellRunsOnWhenOpenedAgain() {
        QTemporaryDir dir;
        const QString cellPath = writeMatchedCell(dir);
        QVERIFY(app::saveStereoMatcherIntoCellFile(cellPath.toStdString(),
                                                   [] {
                                                       stereo::StereoMatcherSettings s;
                                                       s.minDisparity = 96;
                                                       s.numDisparities = 160;
                                                       s.blockSize = 9;
                                                       return s;
                                                   }())
                    .ok());
        test::CellWindowFixture app("cell:" + cellPath.toStdString());
        QVERIFY2(app.ok(), app.error().c_str());
        ui::StereoTab& tab = showStereoTab(app);
        QCOMPARE(tab.form()->spinBox("blockSize")->value(), 9);
        QVERIFY(waitForTab(
            app, [&] { return tab.figuresText().contains("block 9"); }, 30.0));
    }

    void aRayCastCameraSaysItHasNoMatcher() {
        test::CellWindowFixture app("sim:paper-tracking");
        QVERIFY2(app.ok(), app.error().c_str());
        ui::StereoTab& tab = showStereoTab(app);
        QVERIFY(!tab.hasMatcher());
        QVERIFY(waitForTab(
            app, [&] { return app.session().snapshot()->frame != nullptr; }, 5.0));
        auto* text = tab.findChild<QLabel*>("NoMatcherText");
        QVERIFY(text && text->isVisible());
        QVERIFY(tab.noMatcherText().contains("no stereo matcher"));
        QVERIFY(!tab.disparityView()->isVisible());
        QVERIFY(!tab.saveButton()->isVisible());
        // The scene renders its right image: it is shown.
        auto* right = tab.findChild<ui::FittedImage*>("NoMatcherRightImage");
        QVERIFY(right);
        QVERIFY(waitForTab(
            app, [&] { return !right->image().isNull(); }, 5.0));
        app.window().grab().save(test::screenshotPath("app_stereo_tab_no_matcher.png"));
    }
};

QTEST_MAIN(AppStereoTabTest)
#include "test_app_stereo_tab.moc"
