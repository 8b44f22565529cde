// Recording formats: our PCD writer against PCL's reader, our reader against PCL's writer, and
// the recording folder layout.

#include "core/recording/PcdFile.h"
#include "core/recording/RecordingWriter.h"

#include <QtTest>

#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <filesystem>
#include <fstream>

using namespace vgr;
namespace fs = std::filesystem;

namespace {

cv::Mat makeCloud(int w, int h) {
    cv::Mat cloud(h, w, CV_32FC3);
    for (int r = 0; r < h; ++r)
        for (int c = 0; c < w; ++c)
            cloud.at<cv::Vec3f>(r, c) =
                (r + c) % 7 == 0 ? cv::Vec3f(0, 0, 0) : cv::Vec3f(c * 1.5f, r * -0.5f, 600.0f + c);
    return cloud;
}

}  // namespace

class TestRecording : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;

  private slots:
    void pclReadsWhatWeWrite() {
        const cv::Mat cloud = makeCloud(32, 24);
        const std::string path = dir_.filePath("a.pcd").toStdString();
        QVERIFY(writeOrganizedPcd(path, cloud).ok());
        pcl::PointCloud<pcl::PointXYZ> pc;
        QCOMPARE(pcl::io::loadPCDFile(path, pc), 0);
        QCOMPARE(int(pc.width), 32);
        QCOMPARE(int(pc.height), 24);
        QVERIFY(pc.isOrganized());
        for (int r = 0; r < 24; ++r)
            for (int c = 0; c < 32; ++c) {
                const auto& p = pc.at(c, r);
                const cv::Vec3f& q = cloud.at<cv::Vec3f>(r, c);
                QCOMPARE(p.x, q[0]);
                QCOMPARE(p.y, q[1]);
                QCOMPARE(p.z, q[2]);
            }
    }
    void weReadWhatPclWrites() {
        pcl::PointCloud<pcl::PointXYZ> pc(8, 6);
        for (std::size_t i = 0; i < pc.size(); ++i)
            pc[i] = pcl::PointXYZ(float(i), -float(i), 500.0f + float(i));
        pc[3] = pcl::PointXYZ(std::nanf(""), std::nanf(""), std::nanf(""));
        const std::string bin = dir_.filePath("pcl-bin.pcd").toStdString();
        const std::string ascii = dir_.filePath("pcl-ascii.pcd").toStdString();
        QCOMPARE(pcl::io::savePCDFileBinary(bin, pc), 0);
        QCOMPARE(pcl::io::savePCDFileASCII(ascii, pc), 0);
        for (const auto& path : {bin, ascii}) {
            auto cloud = readOrganizedPcd(path);
            QVERIFY2(cloud.ok(), cloud.error().c_str());
            QCOMPARE(cloud->cols, 8);
            QCOMPARE(cloud->rows, 6);
            QCOMPARE(cloud->at<cv::Vec3f>(1, 0)[2], 508.0f);
            QVERIFY(std::isnan(cloud->at<cv::Vec3f>(0, 3)[0]));
        }
    }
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

        const std::string unorganized = dir_.filePath("flat.pcd").toStdString();
        pcl::PointCloud<pcl::PointXYZ> flat;
        flat.push_back(pcl::PointXYZ(1, 2, 3));
        flat.push_back(pcl::PointXYZ(1, 2, 3));
        QCOMPARE(pcl::io::savePCDFileBinary(unorganized, flat), 0);
        r = readOrganizedPcd(unorganized);
        QVERIFY(!r.ok());
        QVERIFY2(r.error().find("not an organized") != std::string::npos, r.error().c_str());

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
