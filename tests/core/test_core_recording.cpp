// Recording formats: our PCD files (bad input, round trip) and the recording folder layout.
// Against PCL's own reader and writer: test_core_pcd_interop.

#include "core/recording/PcdFile.h"
#include "core/recording/RecordingWriter.h"

#include <QtTest>

#include "TestCloud.h"

#include <cstring>
#include <filesystem>
#include <fstream>

using namespace vgr;
namespace fs = std::filesystem;

namespace {

using vgr::test::makeCloud;

}  // namespace

class TestRecording : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;

  private slots:
    void badFilesSayWhatIsWrong() {
        const std::string missing = dir_.filePath("missing.pcd").toStdString();
        auto r = readOrganizedPcd(missing);
        QVERIFY(!r.ok());
        QVERIFY(r.error().find("missing.pcd") != std::string::npos);

        const std::string truncated = dir_.filePath("trunc.pcd").toStdString();
        QVERIFY(writeOrganizedPcd(truncated, makeCloud(16, 16)).ok());
        fs::resize_file(truncated, fs::file_size(truncated) - 100);
        r = readOrganizedPcd(truncated);
        QVERIFY(!r.ok());
        QVERIFY2(r.error().find("truncated") != std::string::npos, r.error().c_str());

        const std::string noXyz = dir_.filePath("noxyz.pcd").toStdString();
        std::ofstream(noXyz) << "VERSION 0.7\nFIELDS a b\nSIZE 4 4\nTYPE F F\nCOUNT 1 1\n"
                                "WIDTH 2\nHEIGHT 2\nPOINTS 4\nDATA ascii\n1 2\n3 4\n5 6\n7 8\n";
        r = readOrganizedPcd(noXyz);
        QVERIFY(!r.ok());
        QVERIFY2(r.error().find("no fields x, y and z") != std::string::npos, r.error().c_str());

        const std::string badCount = dir_.filePath("badcount.pcd").toStdString();
        std::ofstream(badCount) << "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n"
                                   "COUNT 1 1\nWIDTH 2\nHEIGHT 2\nDATA ascii\n";
        r = readOrganizedPcd(badCount);
        QVERIFY(!r.ok());
        QVERIFY2(r.error().find("COUNT 2 entries") != std::string::npos, r.error().c_str());

        // Our own files round-trip exactly, NaN and (0,0,0) included.
        cv::Mat cloud = makeCloud(16, 12);
        cloud.at<cv::Vec3f>(2, 3) = cv::Vec3f(std::nanf(""), std::nanf(""), std::nanf(""));
        const std::string own = dir_.filePath("own.pcd").toStdString();
        QVERIFY(writeOrganizedPcd(own, cloud).ok());
        r = readOrganizedPcd(own);
        QVERIFY(r.ok());
        QCOMPARE(std::memcmp(r->data, cloud.data, cloud.total() * cloud.elemSize()), 0);

        QVERIFY(!writeOrganizedPcd(dir_.filePath("x.pcd").toStdString(), cv::Mat()).ok());
    }
    void recordingFolder() {
        const std::string rec = dir_.filePath("rec").toStdString();
        RecordingWriter w;
        QVERIFY(w.open(rec, "{\"frames\":0}").ok());
        Frame f;
        f.sequence = 7;
        f.cloud = makeCloud(20, 10);
        f.left = cv::Mat(10, 20, CV_8UC1, cv::Scalar(100));
        f.right = cv::Mat(10, 20, CV_8UC1, cv::Scalar(50));
        QVERIFY(w.writeFrame(f).ok());
        QVERIFY(w.appendTelemetry("{\"t\":1}").ok());
        QVERIFY(w.appendTelemetry("{\"t\":2}").ok());
        QVERIFY(w.close("{\"frames\":1}").ok());
        QVERIFY(fs::exists(rec + "/frames/000007.pcd"));
        QVERIFY(fs::exists(rec + "/frames/000007.png"));
        QVERIFY(fs::exists(rec + "/frames/000007_right.png"));
        std::ifstream tel(rec + "/telemetry.jsonl");
        std::string l1, l2;
        std::getline(tel, l1);
        std::getline(tel, l2);
        QCOMPARE(QString::fromStdString(l2), QString("{\"t\":2}"));
        std::ifstream session(rec + "/session.json");
        std::string s((std::istreambuf_iterator<char>(session)), {});
        QCOMPARE(QString::fromStdString(s), QString("{\"frames\":1}"));
        // A second recording into the same folder is refused: nothing is overwritten.
        RecordingWriter again;
        const Status s2 = again.open(rec, "{}");
        QVERIFY(!s2.ok());
        QVERIFY(s2.message().find("already holds a recording") != std::string::npos);
    }
};

QTEST_GUILESS_MAIN(TestRecording)
#include "test_core_recording.moc"
