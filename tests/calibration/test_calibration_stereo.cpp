// Stereo calibration on the real chessboard pairs of Debian's opencv-doc, checked against a
// direct cv::stereoCalibrate on independently detected corners; the calibration file's round
// trip and its validation messages; pair discovery; outlier rejection; partial ChArUco boards.

#include "core/calibration/BoardDetector.h"
#include "core/calibration/StereoCalibrationFile.h"
#include "core/calibration/StereoCalibrator.h"
#include "core/calibration/StereoImageSet.h"

#include <QTemporaryDir>
#include <QtTest>

#include <opencv2/aruco/charuco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>

using namespace vgr::calib;

namespace {

std::string opencvDocData() {
    const QByteArray dir = qgetenv("VGR_OPENCV_DOC_DATA");
    return dir.isEmpty() ? "/usr/share/doc/opencv-doc/examples/data" : dir.toStdString();
}

CalibrationBoard docBoard() {
    CalibrationBoard b;
    b.cols = 9;
    b.rows = 6;
    b.squareMm = 25.0;  // the sample's squares are not documented; any scale checks the same
    return b;
}

double relative(double a, double b) { return std::abs(a - b) / std::abs(b); }

struct Direct {
    cv::Mat K1, D1, K2, D2, R, T;
    double rms = 0.0;
};

struct Reference {
    std::vector<std::vector<cv::Point3f>> objects;
    std::vector<std::vector<cv::Point2f>> left, right;
    Direct calibrate(const cv::Size& size) const {
        Direct d;
        cv::Mat E, F;
        d.rms = cv::stereoCalibrate(objects, left, right, d.K1, d.D1, d.K2, d.D2, size, d.R, d.T, E,
                                    F, 0);
        return d;
    }
};

// Largest distance, px, between where two lens models put the same ray, over the image.
double distortionDifferencePx(const cv::Mat& K, const cv::Mat& Da, const cv::Mat& Db,
                              const cv::Size& size) {
    std::vector<cv::Point3f> rays;
    for (int v = 0; v <= size.height; v += size.height / 8)
        for (int u = 0; u <= size.width; u += size.width / 8)
            rays.emplace_back(static_cast<float>((u - K.at<double>(0, 2)) / K.at<double>(0, 0)),
                              static_cast<float>((v - K.at<double>(1, 2)) / K.at<double>(1, 1)),
                              1.0f);
    std::vector<cv::Point2f> a, b;
    const cv::Mat zero = cv::Mat::zeros(3, 1, CV_64F);
    cv::projectPoints(rays, zero, zero, K, Da, a);
    cv::projectPoints(rays, zero, zero, K, Db, b);
    double worst = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i)
        worst = std::max(worst, double(cv::norm(a[i] - b[i])));
    return worst;
}

struct Agreement {
    double focal = 0.0;     // largest relative difference of fx, fy of either camera
    double baseline = 0.0;  // relative
    double rotationDeg = 0.0;
    double distortionPx = 0.0;  // over the image, with the pipeline's K
};

Agreement compare(const StereoCalibration& c, const Direct& d, const char* what) {
    Agreement a;
    for (auto [ours, theirs] : {std::pair{c.K1, d.K1}, std::pair{c.K2, d.K2}})
        for (int i : {0, 1})
            a.focal = std::max(a.focal, relative(ours.at<double>(i, i), theirs.at<double>(i, i)));
    a.baseline = relative(cv::norm(c.T), cv::norm(d.T));
    cv::Mat rv;
    cv::Rodrigues(c.R * d.R.t(), rv);
    a.rotationDeg = cv::norm(rv) * 180.0 / CV_PI;
    a.distortionPx = std::max(distortionDifferencePx(c.K1, c.D1, d.D1, c.imageSize),
                              distortionDifferencePx(c.K2, c.D2, d.D2, c.imageSize));
    std::printf(
        "direct cv::stereoCalibrate on %s: RMS %.4f px; fx1 %.2f vs %.2f, fx2 %.2f vs "
        "%.2f; largest focal difference %.5f %%; baseline %.3f vs %.3f mm (%.5f %%); R "
        "differs by %.4f deg; lens models differ by up to %.3f px\n",
        what, d.rms, c.K1.at<double>(0, 0), d.K1.at<double>(0, 0), c.K2.at<double>(0, 0),
        d.K2.at<double>(0, 0), 100 * a.focal, cv::norm(c.T), cv::norm(d.T), 100 * a.baseline,
        a.rotationDeg, a.distortionPx);
    return a;
}

void writeText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

std::string readText(const std::string& path) {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

class StereoCalibrationTest : public QObject {
    Q_OBJECT

  private slots:
    void initTestCase() {
        auto pairs = findImagePairs(opencvDocData());
        if (!pairs)
            QFAIL(qPrintable(QString::fromStdString(pairs.error()) +
                             " (install opencv-doc: packaging/install-deps.sh)"));
        pairs_ = pairs->pairs;
        detector_ = std::make_unique<BoardDetector>(docBoard());
        samples_ = detectBoardInPairs(pairs_, *detector_);
    }

    void findsTheThirteenDocPairs() {
        // left01..left14 without 10; left.jpg / right.jpg carry no number and are not pairs.
        QCOMPARE(pairs_.size(), std::size_t(13));
        QCOMPARE(pairs_.front().name, std::string("left01.jpg"));
        QVERIFY(std::filesystem::path(pairs_.front().rightPath).filename() == "right01.jpg");
        QCOMPARE(pairs_.back().name, std::string("left14.jpg"));
    }

    void realPairsAgreeWithDirectStereoCalibrate() {
        auto result = calibrateStereo(samples_, *detector_);
        QVERIFY2(result.ok(), result.error().c_str());
        const StereoCalibration& c = result.value();
        std::printf(
            "real pairs: %zu kept, %zu rejected; RMS %.4f px (left %.4f, right %.4f), "
            "epipolar RMS %.4f px, baseline %.3f mm (25 mm squares)\n",
            c.views.size(), c.rejected.size(), c.rms, c.leftRms, c.rightRms, c.epipolarRmsPx,
            c.baselineMm());
        for (const auto& r : c.rejected)
            std::printf("  rejected %s: %s\n", r.name.c_str(), r.reason.c_str());
        QCOMPARE(c.views.size() + c.rejected.size(), std::size_t(13));
        // Measured 0.2506 px; the issue asks for below 0.5 px.
        QVERIFY2(c.rms < 0.3, qPrintable(QString("RMS %1 px").arg(c.rms)));

        // 1. The check: one direct cv::stereoCalibrate call on the same corners (it
        // calibrates each camera itself when given no flags), on the views the pipeline kept.
        Reference same;
        const PreparedSamples prepared = prepareSamples(samples_, *detector_);
        for (const auto& v : c.views)
            for (const auto& s : prepared.usable)
                if (s.name == v.name) {
                    same.objects.push_back(docBoard().cornerPoints(s.left.ids));
                    same.left.push_back(s.left.corners);
                    same.right.push_back(s.right.corners);
                }
        QCOMPARE(same.objects.size(), c.views.size());
        const Agreement a = compare(c, same.calibrate(c.imageSize), "same corners");
        // The issue asks for 1 % on focal lengths and baseline; both paths reach the same optimum
        // (measured: below 0.00001 % on both), so the bound is 0.01 %.
        QVERIFY2(a.focal < 1e-4, "focal length differs by 0.01 % or more");
        QVERIFY2(a.baseline < 1e-4, "baseline differs by 0.01 % or more");
        QVERIFY2(a.rotationDeg < 0.001, "rotation differs by 0.001 degrees or more");
        QVERIFY2(a.distortionPx < 0.01, "lens models differ by 0.01 px or more");

        // 2. Independent corners: the test's own detection with the refinement of OpenCV's
        // stereo_calib sample (11x11 window, 30 iterations, 0.01 px).
        Reference own;
        for (const auto& v : c.views) {
            const auto pair = std::find_if(pairs_.begin(), pairs_.end(),
                                           [&](const ImagePair& p) { return p.name == v.name; });
            QVERIFY(pair != pairs_.end());
            std::vector<cv::Point2f> l, r;
            const cv::Mat li = cv::imread(pair->leftPath, cv::IMREAD_GRAYSCALE);
            const cv::Mat ri = cv::imread(pair->rightPath, cv::IMREAD_GRAYSCALE);
            const int flags = cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE;
            QVERIFY(cv::findChessboardCorners(li, {9, 6}, l, flags));
            QVERIFY(cv::findChessboardCorners(ri, {9, 6}, r, flags));
            const auto criteria =
                cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 30, 0.01);
            cv::cornerSubPix(li, l, {11, 11}, {-1, -1}, criteria);
            cv::cornerSubPix(ri, r, {11, 11}, {-1, -1}, criteria);
            own.left.push_back(l);
            own.right.push_back(r);
            own.objects.push_back(docBoard().allCornerPoints());
        }
        const Agreement b = compare(c, own.calibrate(c.imageSize), "own corners");
        // Measured: focal 0.37 %, baseline 0.24 % (the coarser refinement moves the corners).
        QVERIFY2(b.focal < 0.006, "focal length differs by 0.6 % or more");
        QVERIFY2(b.baseline < 0.005, "baseline differs by 0.5 % or more");
        // Rectification leaves the corners of a pair on the same rows.
        // Measured 0.256 px.
        QVERIFY2(c.epipolarRmsPx < 0.3,
                 qPrintable(QString("epipolar RMS %1 px").arg(c.epipolarRmsPx)));
        result_ = c;
    }

    void fileRoundTripKeepsEveryField() {
        QVERIFY(!result_.K1.empty());
        QTemporaryDir dir;
        const std::string path = dir.filePath("stereo.yaml").toStdString();
        const vgr::Status written = writeStereoCalibration(result_, path);
        QVERIFY2(written.ok(), written.message().c_str());
        auto read = readStereoCalibration(path);
        QVERIFY2(read.ok(), read.error().c_str());
        for (const auto& [a, b] : std::vector<std::pair<cv::Mat, cv::Mat>>{{result_.K1, read->K1},
                                                                           {result_.D1, read->D1},
                                                                           {result_.K2, read->K2},
                                                                           {result_.D2, read->D2},
                                                                           {result_.R, read->R},
                                                                           {result_.T, read->T},
                                                                           {result_.R1, read->R1},
                                                                           {result_.R2, read->R2},
                                                                           {result_.P1, read->P1},
                                                                           {result_.P2, read->P2},
                                                                           {result_.Q, read->Q}})
            QVERIFY(cv::norm(a, b, cv::NORM_INF) < 1e-9);
        QCOMPARE(read->imageSize, result_.imageSize);
        QCOMPARE(read->views.size(), result_.views.size());
        QCOMPARE(read->views.front().name, result_.views.front().name);
        QVERIFY(std::abs(read->views.back().epipolarRmsPx - result_.views.back().epipolarRmsPx) <
                1e-9);
        QVERIFY(std::abs(read->rms - result_.rms) < 1e-12);
        QCOMPARE(read->board.cols, 9);
        // A plain cv::FileStorage reader sees the names stereoCalibrate users expect.
        cv::FileStorage fs(path, cv::FileStorage::READ);
        cv::Mat q;
        fs["Q"] >> q;
        QCOMPARE(q.size(), cv::Size(4, 4));
    }

    void badFilesAreRefusedWithFileFieldAndProblem() {
        QVERIFY(!result_.K1.empty());
        QTemporaryDir dir;
        const std::string path = dir.filePath("stereo.yaml").toStdString();
        QVERIFY(writeStereoCalibration(result_, path).ok());
        const std::string good = readText(path);
        auto expectProblem = [&](const std::string& from, const std::string& to,
                                 const std::string& expected) {
            std::string text = good;
            const auto at = text.find(from);
            QVERIFY2(at != std::string::npos, from.c_str());
            text.replace(at, from.size(), to);
            const std::string bad = dir.filePath("bad.yaml").toStdString();
            writeText(bad, text);
            const auto read = readStereoCalibration(bad);
            QVERIFY(!read.ok());
            std::printf("refused: %s\n", read.error().c_str());
            QVERIFY2(read.error().rfind(bad + ": " + expected, 0) == 0, read.error().c_str());
        };
        expectProblem("K1: !!opencv-matrix\n   rows: 3\n   cols: 3",
                      "K1: !!opencv-matrix\n   rows: 1\n   cols: 9", "K1: is 1x9, expected 3x3");
        expectProblem("image_width: 640", "image_width: -640", "image_width: ");
        expectProblem("\nQ: !!opencv-matrix", "\nQQ: !!opencv-matrix", "Q: missing");
        expectProblem("D2: !!opencv-matrix\n   rows: 1\n   cols: 5",
                      "D2: !!opencv-matrix\n   rows: 1\n   cols: 3", "D2: ");
        // A non-rotation: scale the first element of R.
        {
            cv::FileStorage in(path, cv::FileStorage::READ);
            StereoCalibration copy = result_;
            copy.R = result_.R.clone();
            copy.R.at<double>(0, 0) *= 1.5;
            const std::string bad = dir.filePath("bad-r.yaml").toStdString();
            QVERIFY(writeStereoCalibration(copy, bad).ok());
            const auto read = readStereoCalibration(bad);
            QVERIFY(!read.ok());
            QVERIFY2(read.error().rfind(bad + ": R: not a rotation matrix", 0) == 0,
                     read.error().c_str());
        }
        const auto missing = readStereoCalibration(dir.filePath("none.yaml").toStdString());
        QVERIFY(!missing.ok());
        QVERIFY2(missing.error().find("none.yaml: cannot be opened") != std::string::npos,
                 missing.error().c_str());
    }

    // OpenCV 4.6's YAML parser loops forever on a '-' line after a document end ('...'), found
    // by fuzzing: the reader refuses such a text before OpenCV parses it.
    void aSecondYamlDocumentIsRefusedBeforeOpenCvParsesIt() {
        QVERIFY(!result_.K1.empty());
        QTemporaryDir dir;
        const std::string path = dir.filePath("stereo.yaml").toStdString();
        QVERIFY(writeStereoCalibration(result_, path).ok());
        const std::string bad = dir.filePath("two-documents.yaml").toStdString();
        writeText(bad, readText(path) + "...\n- x\n");
        const auto read = readStereoCalibration(bad);
        QVERIFY(!read.ok());
        QVERIFY2(read.error().rfind(bad + ": line ", 0) == 0 &&
                     read.error().find("'...' ends the YAML document") != std::string::npos,
                 read.error().c_str());
    }

    void aDisturbedViewIsRejectedAsAnOutlier() {
        std::vector<StereoSample> samples = samples_;
        cv::RNG rng(7);
        for (auto& p : samples[3].right.corners)
            p += cv::Point2f(rng.gaussian(4.0), rng.gaussian(4.0));
        auto result = calibrateStereo(samples, *detector_);
        QVERIFY2(result.ok(), result.error().c_str());
        bool named = false;
        for (const auto& r : result->rejected) {
            std::printf("  rejected %s: %s\n", r.name.c_str(), r.reason.c_str());
            named |= r.name == samples[3].name && r.reason.find("outlier") != std::string::npos;
        }
        QVERIFY2(named, "the disturbed view is not rejected as an outlier");
        QVERIFY(result->rms < 0.5);
    }

    void pairsAreFoundInEveryLayoutAndStraysNamed() {
        QTemporaryDir dir;
        const cv::Mat image(8, 8, CV_8UC1, cv::Scalar(128));
        const auto write = [&](const QString& rel) {
            QDir().mkpath(QFileInfo(dir.filePath(rel)).path());
            QVERIFY(cv::imwrite(dir.filePath(rel).toStdString(), image));
        };
        write("flat/left-0001.png");
        write("flat/right-0001.png");
        write("flat/left-0002.png");
        write("flat/right-0003.png");
        write("sub/left/a.png");
        write("sub/right/a.png");
        write("sub/left/b.png");
        auto flat = findImagePairs(dir.filePath("flat").toStdString());
        QVERIFY2(flat.ok(), flat.error().c_str());
        QCOMPARE(flat->pairs.size(), std::size_t(1));
        QCOMPARE(flat->unpaired.size(), std::size_t(2));
        QCOMPARE(flat->unpaired[0].reason, std::string("no right image with number 2"));
        auto sub = findImagePairs(dir.filePath("sub").toStdString());
        QVERIFY2(sub.ok(), sub.error().c_str());
        QCOMPARE(sub->pairs.size(), std::size_t(1));
        QCOMPARE(sub->unpaired.front().reason, std::string("no right/b.png"));
        auto none = findImagePairs(dir.filePath("sub/right").toStdString());
        QVERIFY(!none.ok());
        QVERIFY(none.error().find("no image pairs") != std::string::npos);
    }

    void aPartlyVisibleCharucoBoardStillGivesCorners() {
        CalibrationBoard b;
        b.kind = BoardKind::Charuco;
        b.cols = 8;
        b.rows = 6;
        b.squareMm = 30.0;
        b.markerMm = 22.0;
        b.dictionary = cv::aruco::DICT_5X5_100;
        QVERIFY(validate(b, "board").ok());
        auto dictionary = cv::aruco::getPredefinedDictionary(b.dictionary);
        auto board = cv::aruco::CharucoBoard::create(b.cols, b.rows, 30.f, 22.f, dictionary);
        cv::Mat image;
        board->draw(cv::Size(800, 600), image, 20);
        BoardDetector detector(b);
        const BoardDetection whole = detector.detect(image);
        QVERIFY2(whole.found(), whole.problem.c_str());
        QCOMPARE(static_cast<int>(whole.ids.size()), b.cornerCount());
        // Cover the right half: the corners of the left half keep their ids.
        cv::Mat half = image.clone();
        half(cv::Rect(400, 0, 400, 600)).setTo(255);
        const BoardDetection part = detector.detect(half);
        QVERIFY2(part.found(), part.problem.c_str());
        std::printf("ChArUco 8x6: %zu of %d corners with the right half covered\n", part.ids.size(),
                    b.cornerCount());
        QVERIFY(part.ids.size() >= 12 && part.ids.size() < whole.ids.size());
        for (std::size_t i = 0; i < part.ids.size(); ++i) {
            const auto at = std::find(whole.ids.begin(), whole.ids.end(), part.ids[i]);
            QVERIFY(at != whole.ids.end());
            QVERIFY(cv::norm(whole.corners[static_cast<std::size_t>(at - whole.ids.begin())] -
                             part.corners[i]) < 0.5);
            QVERIFY(part.ids[i] % (b.cols - 1) < 4);  // from the left half only
        }
    }

  private:
    std::vector<ImagePair> pairs_;
    std::unique_ptr<BoardDetector> detector_;
    std::vector<StereoSample> samples_;
    StereoCalibration result_;
};

QTEST_GUILESS_MAIN(StereoCalibrationTest)
#include "test_calibration_stereo.moc"
