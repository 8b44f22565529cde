// The per-frame blob analysis works on runs: holes are found among the gaps between runs and
// filled by joining runs, the labels are painted from runs, and only the pixels labelled in the
// previous frame are cleared. This test holds it to the straightforward path on whole images,
// written here with OpenCV: fill the small holes of the mask, label the filled mask, measure
// each blob pixel by pixel. Labels, areas, filled pixels, boxes and order must be equal,
// centroids and axes equal to rounding; on the simulated paper scene, on rendered synthetic
// clouds, and on random masks, with one analyzer reused across all of them.

#include "core/perception/BlobAnalyzer.h"
#include "core/perception/CloudPreprocessor.h"
#include "core/perception/RowRuns.h"
#include "drivers/sim/Scene.h"
#include "drivers/sim/SimCell.h"

#include <QtTest>

#include "SyntheticScene.h"
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

using namespace vgr;

namespace {

struct Reference {
    cv::Mat labels;  // CV_32S of the filled mask, OpenCV's numbering
    std::vector<Blob> blobs;
};

// The paper's steps on whole images, as one would first write them with OpenCV.
Reference straightforwardBlobs(const cv::Mat& mask, const BlobSettings& settings) {
    cv::Mat filled = mask != 0;
    if (settings.holeFillPx > 0) {
        cv::Mat holeLabels, holeStats, holeCentroids;
        const cv::Mat background = mask == 0;
        const int n = cv::connectedComponentsWithStats(background, holeLabels, holeStats,
                                                       holeCentroids, 4, CV_32S);
        std::vector<char> fill(static_cast<std::size_t>(n), 0);
        for (int l = 1; l < n; ++l) {
            const int x = holeStats.at<int>(l, cv::CC_STAT_LEFT),
                      y = holeStats.at<int>(l, cv::CC_STAT_TOP);
            const int w = holeStats.at<int>(l, cv::CC_STAT_WIDTH),
                      h = holeStats.at<int>(l, cv::CC_STAT_HEIGHT);
            const bool touchesBorder = x == 0 || y == 0 || x + w == mask.cols || y + h == mask.rows;
            fill[l] =
                !touchesBorder && holeStats.at<int>(l, cv::CC_STAT_AREA) <= settings.holeFillPx;
        }
        for (int r = 0; r < mask.rows; ++r)
            for (int c = 0; c < mask.cols; ++c)
                if (fill[holeLabels.at<int>(r, c)]) filled.at<std::uint8_t>(r, c) = 255;
    }
    Reference ref;
    cv::Mat stats, centroids;
    const int n = cv::connectedComponentsWithStats(filled, ref.labels, stats, centroids, 4, CV_32S);
    struct Sums {
        double x = 0, y = 0, xx = 0, yy = 0, xy = 0;
        int filledPx = 0;
        cv::Point bottomLeft{-1, -1};
    };
    std::vector<Sums> sums(static_cast<std::size_t>(n));
    for (int r = 0; r < mask.rows; ++r)
        for (int c = 0; c < mask.cols; ++c) {
            const int l = ref.labels.at<int>(r, c);
            if (l == 0) continue;
            Sums& s = sums[l];
            s.x += c;
            s.y += r;
            s.xx += double(c) * c;
            s.yy += double(r) * r;
            s.xy += double(r) * c;
            if (mask.at<std::uint8_t>(r, c) == 0) ++s.filledPx;
            if (r > s.bottomLeft.y) s.bottomLeft = cv::Point(c, r);  // first pixel of a lower row
        }
    std::vector<std::pair<cv::Point, Blob>> keyed;
    for (int l = 1; l < n; ++l) {
        const int area = stats.at<int>(l, cv::CC_STAT_AREA);
        if (area - sums[l].filledPx < std::max(settings.minAreaPx, 1)) continue;
        Blob b;
        b.label = l;
        b.bbox =
            cv::Rect(stats.at<int>(l, cv::CC_STAT_LEFT), stats.at<int>(l, cv::CC_STAT_TOP),
                     stats.at<int>(l, cv::CC_STAT_WIDTH), stats.at<int>(l, cv::CC_STAT_HEIGHT));
        b.areaPx = area;
        b.filledHolePx = sums[l].filledPx;
        const Sums& s = sums[l];
        const double cx = s.x / area, cy = s.y / area;
        b.centroidPx = {cx, cy};
        const double a = s.xx / area - cx * cx + 1.0 / 12.0, c = s.yy / area - cy * cy + 1.0 / 12.0;
        const double bxy = s.xy / area - cx * cy;
        b.majorAxisRad = 0.5 * std::atan2(2.0 * bxy, a - c);
        const double common = std::sqrt(4.0 * bxy * bxy + (a - c) * (a - c));
        b.majorLengthPx = 4.0 * std::sqrt(0.5 * (a + c + common));
        b.minorLengthPx = 4.0 * std::sqrt(std::max(0.5 * (a + c - common), 0.0));
        keyed.emplace_back(s.bottomLeft, b);
    }
    std::sort(keyed.begin(), keyed.end(), [](const auto& p, const auto& q) {
        return p.first.y != q.first.y ? p.first.y > q.first.y : p.first.x < q.first.x;
    });
    for (std::size_t i = 0; i < keyed.size(); ++i) {
        ref.blobs.push_back(keyed[i].second);
        ref.blobs.back().id = static_cast<int>(i) + 1;
    }
    return ref;
}

// Empty when equal, else what differs first.
QString compareWithStraightforward(BlobAnalyzer& analyzer, const cv::Mat& mask,
                                   const BlobSettings& settings) {
    std::vector<Blob> blobs;
    if (Status s = analyzer.analyze(mask, settings, blobs); !s)
        return QString::fromStdString(s.message());
    const Reference ref = straightforwardBlobs(mask, settings);
    const int differing = cv::countNonZero(analyzer.labels() != ref.labels);
    if (differing != 0) return QString("%1 label pixels differ").arg(differing);
    if (blobs.size() != ref.blobs.size())
        return QString("%1 blobs, straightforward %2").arg(blobs.size()).arg(ref.blobs.size());
    // Both sum the same integers in double, in another order: equal to rounding.
    auto near = [](double a, double b) {
        return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b));
    };
    for (std::size_t i = 0; i < blobs.size(); ++i) {
        const Blob& a = blobs[i];
        const Blob& b = ref.blobs[i];
        if (a.id != b.id || a.label != b.label || a.bbox != b.bbox || a.areaPx != b.areaPx ||
            a.filledHolePx != b.filledHolePx)
            return QString(
                       "blob %1: label %2/%3 area %4/%5 filled %6/%7 bbox %8,%9 %10x%11 / %12,%13 "
                       "%14x%15")
                .arg(i)
                .arg(a.label)
                .arg(b.label)
                .arg(a.areaPx)
                .arg(b.areaPx)
                .arg(a.filledHolePx)
                .arg(b.filledHolePx)
                .arg(a.bbox.x)
                .arg(a.bbox.y)
                .arg(a.bbox.width)
                .arg(a.bbox.height)
                .arg(b.bbox.x)
                .arg(b.bbox.y)
                .arg(b.bbox.width)
                .arg(b.bbox.height);
        if (!near(a.centroidPx.x, b.centroidPx.x) || !near(a.centroidPx.y, b.centroidPx.y) ||
            !near(a.majorLengthPx, b.majorLengthPx) || !near(a.minorLengthPx, b.minorLengthPx))
            return QString("blob %1: centroid (%2, %3) / (%4, %5)")
                .arg(i)
                .arg(a.centroidPx.x, 0, 'g', 17)
                .arg(a.centroidPx.y, 0, 'g', 17)
                .arg(b.centroidPx.x, 0, 'g', 17)
                .arg(b.centroidPx.y, 0, 'g', 17);
        // The axis of a nearly round blob is ill-conditioned; compare it where it is defined.
        if (a.elongation() > 1.01 && std::abs(a.majorAxisRad - b.majorAxisRad) > 1e-7)
            return QString("blob %1: axis %2 / %3").arg(i).arg(a.majorAxisRad).arg(b.majorAxisRad);
    }
    return {};
}

cv::Mat randomMask(std::mt19937& rng, cv::Size size, double sigma, double level) {
    cv::Mat noise(size, CV_32F), mask;
    cv::randu(noise, 0.0, 1.0);
    cv::GaussianBlur(noise, noise, cv::Size(0, 0), sigma);
    cv::threshold(noise, mask, level, 255, cv::THRESH_BINARY);
    mask.convertTo(mask, CV_8U);
    // Scattered single-pixel holes and specks, and a value other than 255 that counts as in band.
    std::uniform_int_distribution<int> row(0, size.height - 1), col(0, size.width - 1);
    for (int i = 0; i < size.area() / 200; ++i) mask.at<std::uint8_t>(row(rng), col(rng)) ^= 255;
    for (int i = 0; i < 5; ++i) mask.at<std::uint8_t>(row(rng), col(rng)) = 7;
    return mask;
}

}  // namespace

class BlobPathEqualityTest : public QObject {
    Q_OBJECT

  private slots:
    void encodedRunsAreTheMaskRuns() {
        std::mt19937 rng(3);
        RowRuns runs;
        for (int trial = 0; trial < 6; ++trial) {
            const cv::Mat mask =
                randomMask(rng, cv::Size(37 + 50 * trial, 23 + 20 * trial), 1.0 + trial, 0.5);
            runs.encode(mask);
            cv::Mat painted(mask.size(), CV_8UC1, cv::Scalar(0));
            for (const Run& r : runs.runs) {
                QVERIFY(r.begin < r.end);
                painted(cv::Rect(r.begin, r.row, r.end - r.begin, 1)).setTo(255);
            }
            for (std::size_t i = 1; i < runs.runs.size(); ++i)  // maximal and in raster order
                if (runs.runs[i].row == runs.runs[i - 1].row)
                    QVERIFY(runs.runs[i].begin > runs.runs[i - 1].end);
                else
                    QVERIFY(runs.runs[i].row > runs.runs[i - 1].row);
            QCOMPARE(cv::countNonZero(painted != (mask != 0)), 0);
            QCOMPARE(runs.pixelCount(), cv::countNonZero(mask));
            QCOMPARE(runs.rowFirst.back(), static_cast<int>(runs.runs.size()));
        }
    }

    void equalOnRandomMasks() {
        std::mt19937 rng(17);
        BlobAnalyzer analyzer;  // reused: labels are cleared only where the last call wrote
        const BlobSettings settings[] = {{150, 2000}, {20, 50}, {1, 0}, {0, 1}};
        for (int trial = 0; trial < 24; ++trial) {
            const cv::Size size(trial % 5 == 4 ? 97 : 320, trial % 7 == 6 ? 61 : 240);
            const cv::Mat mask =
                randomMask(rng, size, 0.8 + 0.5 * (trial % 6), trial % 3 == 0 ? 0.45 : 0.5);
            const BlobSettings& s = settings[trial % 4];
            const QString diff = compareWithStraightforward(analyzer, mask, s);
            QVERIFY2(diff.isEmpty(), qPrintable(QString("trial %1: ").arg(trial) + diff));
        }
    }

    void equalOnEdgeCases() {
        BlobAnalyzer analyzer;
        const BlobSettings s{1, 2000};
        std::vector<cv::Mat> masks;
        masks.push_back(cv::Mat(40, 50, CV_8UC1, cv::Scalar(0)));
        masks.push_back(cv::Mat(40, 50, CV_8UC1, cv::Scalar(255)));
        masks.push_back(cv::Mat(1, 64, CV_8UC1, cv::Scalar(255)));
        masks.push_back(cv::Mat(64, 1, CV_8UC1, cv::Scalar(255)));
        cv::Mat ring(30, 30, CV_8UC1, cv::Scalar(0));
        cv::rectangle(ring, cv::Rect(5, 5, 20, 20), cv::Scalar(255), 2);  // hole of 16x16 inside
        masks.push_back(ring);
        cv::Mat corner = ring.clone();
        cv::rectangle(corner, cv::Rect(0, 0, 10, 10), cv::Scalar(255), cv::FILLED);
        corner.at<std::uint8_t>(0, 0) = 0;  // a border pixel enclosed but on the border: not a hole
        masks.push_back(corner);
        cv::Mat diagonal(20, 20, CV_8UC1, cv::Scalar(0));  // a hole met by its blob only at corners
        cv::rectangle(diagonal, cv::Rect(4, 4, 9, 9), cv::Scalar(255), cv::FILLED);
        diagonal.at<std::uint8_t>(8, 8) = 0;
        diagonal.at<std::uint8_t>(7, 7) = diagonal.at<std::uint8_t>(9, 9) = 0;
        masks.push_back(diagonal);
        cv::Mat plus(9, 9, CV_8UC1, cv::Scalar(0));  // four arms joined only by the filled centre
        plus.at<std::uint8_t>(3, 4) = plus.at<std::uint8_t>(5, 4) = plus.at<std::uint8_t>(4, 3) =
            plus.at<std::uint8_t>(4, 5) = 255;
        masks.push_back(plus);
        for (std::size_t i = 0; i < masks.size(); ++i) {
            const QString diff = compareWithStraightforward(analyzer, masks[i], s);
            QVERIFY2(diff.isEmpty(), qPrintable(QString("mask %1: ").arg(i) + diff));
        }
        std::vector<Blob> blobs;
        QVERIFY(analyzer.analyze(plus, s, blobs).ok());
        QCOMPARE(blobs.size(), std::size_t(1));  // filling the centre joins the arms
        QCOMPARE(blobs[0].filledHolePx, 1);
    }

    // Rendered plates with depth noise, holes and outliers, band-passed as the tracker does.
    void equalOnSyntheticClouds() {
        BlobAnalyzer analyzer;
        cv::Mat mask;
        for (int trial = 0; trial < 6; ++trial) {
            test::SyntheticScene s;
            test::Plate a, b;
            a.centreMm = {-60.0 + 10 * trial, 20.0, 600.0};
            a.yawRad = 0.3 * trial;
            a.pitchRad = 0.05 * trial;
            b.centreMm = {90.0, -30.0 * trial, 560.0 + 15 * trial};
            b.rollRad = -0.1;
            s.plates = {a, b};
            s.depthNoiseMm = 0.5 * trial;
            s.outlierRate = 0.002 * trial;
            s.seed = 5u + static_cast<unsigned>(trial);
            for (int h = 0; h < 8; ++h)
                s.holes.push_back({cv::Point2i(250 + 30 * h, 180 + 12 * h), 1 + h % 5});
            const test::RenderedScene r = test::render(s);
            bandPassMask(r.frame.cloud, 2000.0, 590.0, 30.0, mask);
            const QString diff = compareWithStraightforward(analyzer, mask, {150, 2000});
            QVERIFY2(diff.isEmpty(), qPrintable(QString("scene %1: ").arg(trial) + diff));
        }
    }

    // The benchmark's frames: the paper scene, band-passed around the target and narrowed.
    void equalOnThePaperScene() {
        auto scene = sim::loadBuiltinScene("paper-tracking");
        QVERIFY2(scene.ok(), scene ? "" : scene.error().c_str());
        sim::SimCell cell(scene.value(), 1);
        QVERIFY(cell.camera()->start().ok());
        BlobAnalyzer analyzer;
        cv::Mat mask;
        int frames = 0, blobsSeen = 0;
        for (double t = 0.2; t < 8.0; t += 0.3) {
            const auto advanced = cell.advanceTo(t);
            if (advanced.empty()) continue;
            const auto& f = advanced.back();
            const auto truth = cell.truthOfFrame(f->sequence);
            QVERIFY(truth.has_value() && truth->find("target") != nullptr);
            const double z =
                (truth->cameraInBase.inverse() * truth->find("target")->poseInBase.translation())
                    .z();
            for (double half : {30.0, 8.0}) {
                bandPassMask(f->cloud, 2000.0, z, half, mask);
                const QString diff = compareWithStraightforward(analyzer, mask, {150, 2000});
                QVERIFY2(diff.isEmpty(),
                         qPrintable(QString("t = %1 s, band +-%2: ").arg(t).arg(half) + diff));
                std::vector<Blob> blobs;
                analyzer.analyze(mask, {150, 2000}, blobs);
                blobsSeen += static_cast<int>(blobs.size());
            }
            ++frames;
        }
        QVERIFY(frames >= 10);
        QVERIFY(blobsSeen >= 2 * frames);  // the target and its neighbours: a real comparison
    }
};

QTEST_GUILESS_MAIN(BlobPathEqualityTest)
#include "test_perception_blob_path_equality.moc"
