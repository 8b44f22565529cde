// Pre-processing, band-pass and blob analysis against hand-built inputs with known answers.

#include "core/perception/BlobAnalyzer.h"
#include "core/perception/CloudPreprocessor.h"
#include "core/perception/RunLengthLabeller.h"

#include <QtTest>

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <tuple>

using namespace vgr;

class PreprocessAndBlobsTest : public QObject {
    Q_OBJECT

  private slots:
    void invalidPointsBecomeNaN() {
        cv::Mat cloud(2, 3, CV_32FC3);
        const float inf = std::numeric_limits<float>::infinity();
        const float nan = std::numeric_limits<float>::quiet_NaN();
        cloud.at<cv::Vec3f>(0, 0) = {0, 0, 0};      // no depth
        cloud.at<cv::Vec3f>(0, 1) = {1, 2, 2500};   // deeper than zMax
        cloud.at<cv::Vec3f>(0, 2) = {1, 2, 600};    // valid
        cloud.at<cv::Vec3f>(1, 0) = {inf, 2, 600};  // infinite x
        cloud.at<cv::Vec3f>(1, 1) = {1, nan, 600};  // NaN y
        cloud.at<cv::Vec3f>(1, 2) = {1, 2, 2000};   // exactly zMax: valid
        cv::Mat out;
        QCOMPARE(preprocessCloud(cloud, 2000.0, out), 2);
        QVERIFY(std::isnan(out.at<cv::Vec3f>(0, 0)[2]));
        QVERIFY(std::isnan(out.at<cv::Vec3f>(0, 1)[0]));
        QCOMPARE(out.at<cv::Vec3f>(0, 2)[2], 600.0f);
        QVERIFY(std::isnan(out.at<cv::Vec3f>(1, 0)[2]));
        QVERIFY(std::isnan(out.at<cv::Vec3f>(1, 1)[2]));
        QCOMPARE(out.at<cv::Vec3f>(1, 2)[2], 2000.0f);
    }

    // The per-frame band-pass tests validity where it reads (NaN or infinite x, y or z, no
    // depth, beyond zMax); it must equal pre-processing followed by OpenCV's inRange on z.
    void bandPassEqualsPreprocessThenInRange() {
        std::mt19937 rng(7);
        std::uniform_real_distribution<float> z(0.0f, 2600.0f), xy(-300.0f, 300.0f), u(0.0f, 1.0f);
        cv::Mat cloud(120, 160, CV_32FC3);
        for (int r = 0; r < cloud.rows; ++r)
            for (int c = 0; c < cloud.cols; ++c) {
                cv::Vec3f p(xy(rng), xy(rng), z(rng));
                const float k = u(rng);
                if (k < 0.1f)
                    p = cv::Vec3f(0, 0, 0);
                else if (k < 0.12f)
                    p[0] = std::numeric_limits<float>::quiet_NaN();
                else if (k < 0.13f)
                    p[2] = std::numeric_limits<float>::infinity();
                else if (k < 0.14f)
                    p[2] = -p[2];
                else if (k < 0.15f)
                    p[1] = std::numeric_limits<float>::quiet_NaN();
                else if (k < 0.16f)
                    p[0] = -std::numeric_limits<float>::infinity();
                else if (k < 0.17f)
                    p[1] = std::numeric_limits<float>::infinity();
                else if (k < 0.18f)
                    p[2] = std::numeric_limits<float>::quiet_NaN();
                else if (k < 0.19f)
                    p = cv::Vec3f(p[0], p[1], 0.0f);  // no depth, but x and y set
                cloud.at<cv::Vec3f>(r, c) = p;
            }
        cv::Mat pre, zOnly;
        preprocessCloud(cloud, 2000.0, pre);
        cv::extractChannel(pre, zOnly, 2);
        // In the middle, reaching below zero (z = 0 is no depth), and clipped at zMax.
        for (const auto& [centre, lo, hi] :
             {std::tuple{700.0, 550.0, 850.0}, std::tuple{100.0, 0.0, 250.0},
              std::tuple{1950.0, 1800.0, 2000.0}}) {
            cv::Mat mask, reference;
            const int inBand = bandPassMask(cloud, 2000.0, centre, 150.0, mask);
            cv::inRange(zOnly, lo, hi, reference);  // NaN is outside any range
            QCOMPARE(cv::countNonZero(mask != reference), 0);
            QCOMPARE(inBand, cv::countNonZero(reference));
            QVERIFY(inBand > 500);
        }
    }

    void checkCloudNamesTheProblem() {
        const cv::Mat left(480, 640, CV_8UC1);
        QVERIFY(!checkCloud(cv::Mat(), left, "frame 3").ok());
        QVERIFY(QString::fromStdString(checkCloud(cv::Mat(), left, "frame 3").message())
                    .contains("frame 3"));
        const Status wrongType = checkCloud(cv::Mat(480, 640, CV_32FC1), left, "frame 3");
        QVERIFY(!wrongType.ok());
        const Status sizes = checkCloud(cv::Mat(240, 320, CV_32FC3), left, "frame 4");
        QVERIFY(!sizes.ok());
        QVERIFY(QString::fromStdString(sizes.message()).contains("640x480"));
        QVERIFY(checkCloud(cv::Mat(480, 640, CV_32FC3), left, "frame 5").ok());
        QVERIFY(checkCloud(cv::Mat(480, 640, CV_32FC3), cv::Mat(), "frame 5").ok());
    }

    void areaCentroidAndAxesOfARotatedRectangle() {
        cv::Mat mask(480, 640, CV_8UC1, cv::Scalar(0));
        const double angleDeg = 27.0;
        const cv::RotatedRect rect(cv::Point2f(300.5f, 200.5f), cv::Size2f(160, 60),
                                   static_cast<float>(angleDeg));
        cv::Point2f corners[4];
        rect.points(corners);
        std::vector<cv::Point> poly;
        for (auto& p : corners) poly.emplace_back(cvRound(p.x), cvRound(p.y));
        cv::fillConvexPoly(mask, poly, cv::Scalar(255));
        BlobAnalyzer analyzer;
        std::vector<Blob> blobs;
        QVERIFY(analyzer.analyze(mask, {150, 2000}, blobs).ok());
        QCOMPARE(blobs.size(), std::size_t(1));
        const Blob& b = blobs[0];
        QVERIFY(std::abs(b.areaPx - 160.0 * 60.0) < 0.03 * 160 * 60);
        QVERIFY(std::abs(b.centroidPx.x - 300.5) < 0.5);
        QVERIFY(std::abs(b.centroidPx.y - 200.5) < 0.5);
        QVERIFY2(std::abs(b.majorAxisRad * 180.0 / CV_PI - angleDeg) < 1.0,
                 qPrintable(QString::number(b.majorAxisRad * 180.0 / CV_PI)));
        QVERIFY(std::abs(b.majorLengthPx / b.minorLengthPx - 160.0 / 60.0) < 0.1);
    }

    void smallBlobsRemovedSmallHolesFilled() {
        cv::Mat mask(200, 300, CV_8UC1, cv::Scalar(0));
        cv::rectangle(mask, cv::Rect(20, 20, 100, 80), cv::Scalar(255), cv::FILLED);
        cv::rectangle(mask, cv::Rect(50, 50, 6, 6), cv::Scalar(0),
                      cv::FILLED);  // small hole: filled
        cv::rectangle(mask, cv::Rect(160, 20, 120, 120), cv::Scalar(255), cv::FILLED);
        cv::rectangle(mask, cv::Rect(180, 40, 60, 60), cv::Scalar(0),
                      cv::FILLED);  // large hole: kept
        cv::rectangle(mask, cv::Rect(5, 150, 8, 8), cv::Scalar(255), cv::FILLED);  // 64 px: removed
        BlobAnalyzer analyzer;
        std::vector<Blob> blobs;
        QVERIFY(analyzer.analyze(mask, {150, 500}, blobs).ok());
        QCOMPARE(blobs.size(), std::size_t(2));
        const Blob& small = blobs[0].bbox.x == 20 ? blobs[0] : blobs[1];
        const Blob& ring = blobs[0].bbox.x == 20 ? blobs[1] : blobs[0];
        QCOMPARE(small.areaPx, 100.0 * 80.0);
        QCOMPARE(small.filledHolePx, 36);
        QCOMPARE(ring.areaPx, 120.0 * 120.0 - 60.0 * 60.0);
        QCOMPARE(ring.filledHolePx, 0);
        cv::Mat filled;
        analyzer.filledBlobMask(small, filled);
        QCOMPARE(cv::countNonZero(filled), 8000);
    }

    void fourConnectedAndOrderedBottomLeftToTopRight() {
        cv::Mat mask(300, 300, CV_8UC1, cv::Scalar(0));
        cv::rectangle(mask, cv::Rect(200, 20, 40, 40), cv::Scalar(255), cv::FILLED);  // top right
        cv::rectangle(mask, cv::Rect(20, 200, 40, 40), cv::Scalar(255), cv::FILLED);  // bottom left
        cv::rectangle(mask, cv::Rect(120, 200, 40, 40), cv::Scalar(255),
                      cv::FILLED);  // bottom middle
        cv::rectangle(mask, cv::Rect(20, 20, 40, 40), cv::Scalar(255), cv::FILLED);  // top left
        // Touching the top-left square only at a corner: a separate blob with 4-connectivity.
        cv::rectangle(mask, cv::Rect(60, 60, 40, 40), cv::Scalar(255), cv::FILLED);
        BlobAnalyzer analyzer;
        std::vector<Blob> blobs;
        QVERIFY(analyzer.analyze(mask, {100, 0}, blobs).ok());
        QCOMPARE(blobs.size(), std::size_t(5));
        QCOMPARE(blobs[0].bbox.x, 20);  // bottom row, left
        QCOMPARE(blobs[0].bbox.y, 200);
        QCOMPARE(blobs[1].bbox.x, 120);  // bottom row, right
        QCOMPARE(blobs[2].bbox.x, 60);   // its bottom (row 99) is below the top squares' (59)
        QCOMPARE(blobs[3].bbox.x, 20);
        QCOMPARE(blobs[4].bbox.x, 200);
        for (int i = 0; i < 5; ++i) QCOMPARE(blobs[i].id, i + 1);
    }

    // The hand-written labeller must give OpenCV's partition, numbering and statistics.
    void runLengthLabellingEqualsOpenCv() {
        std::mt19937 rng(11);
        RunLengthLabeller labeller;
        for (int trial = 0; trial < 12; ++trial) {
            cv::Mat noise(240 + trial, 320 - trial, CV_32F), mask;
            cv::randu(noise, 0.0, 1.0);
            cv::GaussianBlur(noise, noise, cv::Size(0, 0),
                             1.0 + trial % 4);  // blobs of many shapes
            cv::threshold(noise, mask, 0.5, 255, cv::THRESH_BINARY);
            mask.convertTo(mask, CV_8U);
            if (trial == 0) mask.setTo(0);
            if (trial == 1) mask.setTo(255);
            cv::Mat ours, theirs, stats, centroids;
            std::vector<ComponentStats> ourStats;
            const int n = labeller.label(mask, ours, ourStats);
            const int m =
                cv::connectedComponentsWithStats(mask, theirs, stats, centroids, 4, CV_32S);
            QCOMPARE(n, m);
            QCOMPARE(cv::countNonZero(ours != theirs), 0);
            for (int l = 1; l < n; ++l) {
                QCOMPARE(ourStats[l].area, stats.at<int>(l, cv::CC_STAT_AREA));
                QCOMPARE(ourStats[l].bbox.x, stats.at<int>(l, cv::CC_STAT_LEFT));
                QCOMPARE(ourStats[l].bbox.y, stats.at<int>(l, cv::CC_STAT_TOP));
                QCOMPARE(ourStats[l].bbox.width, stats.at<int>(l, cv::CC_STAT_WIDTH));
                QCOMPARE(ourStats[l].bbox.height, stats.at<int>(l, cv::CC_STAT_HEIGHT));
            }
        }
    }

    void emptyAndWrongMasks() {
        BlobAnalyzer analyzer;
        std::vector<Blob> blobs;
        QVERIFY(!analyzer.analyze(cv::Mat(), {150, 0}, blobs).ok());
        QVERIFY(!analyzer.analyze(cv::Mat(10, 10, CV_32F), {150, 0}, blobs).ok());
        QVERIFY(analyzer.analyze(cv::Mat(10, 10, CV_8UC1, cv::Scalar(0)), {150, 0}, blobs).ok());
        QVERIFY(blobs.empty());
        // minAreaPx 0 still never reports a zero-area blob.
        QVERIFY(analyzer.analyze(cv::Mat(10, 10, CV_8UC1, cv::Scalar(0)), {0, 0}, blobs).ok());
        QVERIFY(blobs.empty());
    }
};

QTEST_GUILESS_MAIN(PreprocessAndBlobsTest)
#include "test_perception_preprocess_and_blobs.moc"
