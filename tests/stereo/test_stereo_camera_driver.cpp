// The stereo camera driver on a recorded pair sequence (rectified pairs written as PNG files):
// it delivers time-stamped frames whose cloud has the pairs' true depth, through the driver
// factory's URI and with the settings a cell file gives; it refuses a source without
// calibration, a missing device and images of the wrong size, saying why; and when its images
// go away it publishes nothing, says so once, and picks them up again when they are back.

#include "drivers/DriverFactory.h"
#include "drivers/stereo/StereoCamera.h"

#include <QDir>
#include <QTemporaryDir>
#include <QtTest>

#include "tests/stereo/SyntheticPair.h"
#include <opencv2/imgcodecs.hpp>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <thread>

using namespace vgr;
using namespace vgr::stereo;
namespace fs = std::filesystem;

namespace {

constexpr int kPairs = 4;
const char* kRectified = "rectified=500,159.5,119.5,100&size=320x240";

// Four pairs, the near layer at 40 px of disparity (500 * 100 / 40 = 1250 mm).
void writePairs(const QString& dir, cv::Size size = cv::Size(320, 240)) {
    for (int i = 0; i < kPairs; ++i) {
        const auto p =
            test::makeLayeredPair(size, 20.0, {{cv::Rect(150 + 4 * i, 70, 100, 90), 40.0}}, 10 + i);
        char name[64];
        std::snprintf(name, sizeof name, "/left%04d.png", i);
        cv::imwrite(dir.toStdString() + name, p.left);
        std::snprintf(name, sizeof name, "/right%04d.png", i);
        cv::imwrite(dir.toStdString() + name, p.right);
    }
}

std::string filesUri(const QString& dir, const std::string& options) {
    return "stereo:files:" + dir.toStdString() + "/left%04d.png," + dir.toStdString() +
           "/right%04d.png@40?" + options;
}

std::shared_ptr<const Frame> waitForFrame(Camera& camera, std::uint64_t after, double timeoutS) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeoutS);
    while (std::chrono::steady_clock::now() < end) {
        auto f = camera.frames().latest();
        if (f && f->sequence > after) return f;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return nullptr;
}

class Messages {
  public:
    ErrorHandler handler() {
        return [this](const std::string& m) {
            std::lock_guard lock(mutex_);
            all_.push_back(m);
        };
    }
    std::vector<std::string> all() const {
        std::lock_guard lock(mutex_);
        return all_;
    }
    bool contains(const std::string& part) const {
        for (const auto& m : all())
            if (m.find(part) != std::string::npos) return true;
        return false;
    }

  private:
    mutable std::mutex mutex_;
    std::vector<std::string> all_;
};

bool eventually(const std::function<bool()>& condition, double timeoutS) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeoutS);
    while (std::chrono::steady_clock::now() < end) {
        if (condition()) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return condition();
}

}  // namespace

class StereoCameraDriverTest : public QObject {
    Q_OBJECT
  private slots:
    void aRecordedPairSequenceGivesTimeStampedClouds() {
        QTemporaryDir dir;
        writePairs(dir.path());
        std::atomic<double> now{100.0};
        DriverOptions options;
        options.clock = [&now] { return now.load(); };
        auto drivers = makeDrivers(filesUri(dir.path(), kRectified), options);
        QVERIFY2(drivers.ok(), drivers.ok() ? "" : drivers.error().c_str());
        Camera& camera = *drivers->camera;
        QCOMPARE(camera.intrinsics().width, 320);
        QCOMPARE(camera.intrinsics().fx, 500.0);
        QCOMPARE(camera.intrinsics().baselineMm, 100.0);
        QVERIFY(camera.start().ok());
        auto first = waitForFrame(camera, 0, 5.0);
        QVERIFY(first);
        now = 101.0;
        // More frames than pairs: the sequence plays again from the start.
        std::shared_ptr<const Frame> later;
        QVERIFY(eventually(
            [&] {
                later = camera.frames().latest();
                return later && later->sequence > kPairs + 2;
            },
            10.0));
        camera.stop();
        QVERIFY(!camera.running());
        QCOMPARE(first->timestampS, 100.0);
        QCOMPARE(later->timestampS, 101.0);
        QCOMPARE(first->cloud.type(), CV_32FC3);
        QCOMPARE(first->left.size(), cv::Size(320, 240));
        QCOMPARE(first->right.size(), cv::Size(320, 240));
        // The near layer at 1250 mm, the background at 2500 mm; unmatched points (0, 0, 0).
        const cv::Vec3f near = first->cloud.at<cv::Vec3f>(115, 200);
        const cv::Vec3f far = first->cloud.at<cv::Vec3f>(200, 200);
        std::printf("near z %.1f mm (true 1250), far z %.1f mm (true 2500)\n", near[2], far[2]);
        QVERIFY(std::abs(near[2] - 1250.0f) < 10.0f);
        QVERIFY(std::abs(far[2] - 2500.0f) < 20.0f);
        QVERIFY(first->cloud.at<cv::Vec3f>(100, 5) == cv::Vec3f(0, 0, 0));
        QVERIFY(camera.describe().find("sgbm 128 disparities") != std::string::npos);
    }

    void theCellsSettingsAndMatcherAreUsed() {
        QTemporaryDir dir;
        writePairs(dir.path());
        DriverOptions options;
        auto settings = parseStereoUri(filesUri(dir.path(), kRectified).substr(7));
        QVERIFY(settings.ok());
        settings->fps = 80.0;
        options.stereoCamera = settings.value();
        StereoMatcherSettings matcher;
        matcher.algorithm = MatcherAlgorithm::Bm;
        matcher.numDisparities = 64;
        matcher.blockSize = 11;
        options.matcher = matcher;
        auto drivers = makeDrivers("stereo:files:ignored,ignored", options);
        QVERIFY2(drivers.ok(), drivers.ok() ? "" : drivers.error().c_str());
        QVERIFY(drivers->camera->describe().find("bm 64 disparities") != std::string::npos);
        QVERIFY(drivers->camera->start().ok());
        QVERIFY(waitForFrame(*drivers->camera, 0, 5.0));
        drivers->camera->stop();
    }

    void withoutCalibrationItRefusesAndSaysWhy() {
        auto drivers = makeDrivers("stereo:v4l2:/dev/video0,/dev/video2?size=640x480");
        QVERIFY(!drivers);
        std::printf("%s\n", drivers.error().c_str());
        QVERIFY(drivers.error().find("no calibration: give the stereo calibration file") !=
                std::string::npos);
        QVERIFY(makeDrivers("stereo:files:a.png")
                    .error()
                    .find("give the left and the right source, separated by a comma") !=
                std::string::npos);
        QVERIFY(makeDrivers("stereo:usb:/dev/video0").error().find("unknown source kind 'usb'") !=
                std::string::npos);
        QVERIFY(makeDrivers("stereo:sbs:/dev/video0?size=640" + std::string(""))
                    .error()
                    .find("option size=640: expected WIDTHxHEIGHT") != std::string::npos);
        QVERIFY(makeDrivers("stereo:sbs:/dev/video0?calibration=/no/such.yaml")
                    .error()
                    .find("/no/such.yaml: cannot be opened") != std::string::npos);
    }

    void aMissingDeviceIsRefusedAtStart() {
        auto drivers =
            makeDrivers("stereo:v4l2:/dev/video97,/dev/video98?" + std::string(kRectified));
        QVERIFY(drivers.ok());
        const Status s = drivers->camera->start();
        QVERIFY(!s.ok());
        QCOMPARE(QString::fromStdString(s.message()),
                 QString("/dev/video97: no such device (is it plugged in?)"));
        auto sbs = makeDrivers("stereo:sbs:/dev/video97?" + std::string(kRectified));
        QVERIFY(sbs.ok());
        QVERIFY(!sbs->camera->start().ok());
    }

    void imagesOfTheWrongSizeAreReportedAndNeverPublished() {
        QTemporaryDir dir;
        writePairs(dir.path(), cv::Size(400, 300));
        Messages messages;
        auto drivers = makeDrivers(filesUri(dir.path(), kRectified));
        QVERIFY(drivers.ok());
        drivers->camera->setErrorHandler(messages.handler());
        QVERIFY(drivers->camera->start().ok());
        QVERIFY(eventually([&] { return !messages.all().empty(); }, 5.0));
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
        drivers->camera->stop();
        std::printf("%s\n", messages.all().front().c_str());
        QVERIFY(messages.all().front().find("left image is 400x300, expected 320x240") !=
                std::string::npos);
        QCOMPARE(messages.all().size(), std::size_t(1));  // once per incident
        QVERIFY(!drivers->camera->frames().latest());
    }

    void imagesThatGoAwayStopTheFramesAndAreTakenUpAgain() {
        QTemporaryDir root;
        // The folder moves away and back in one rename each, as a disk unmounted and mounted.
        const QString dir = root.filePath("pairs"), away = root.filePath("away");
        QVERIFY(QDir().mkpath(dir));
        writePairs(dir);
        auto settings = parseStereoUri(filesUri(dir, kRectified).substr(7));
        QVERIFY(settings.ok());
        settings->frameTimeoutS = 0.1;
        settings->reopenIntervalS = 0.1;
        auto camera = StereoCamera::create(settings.value(), [] { return 0.0; });
        QVERIFY(camera.ok());
        Messages messages;
        camera.value()->setErrorHandler(messages.handler());
        QVERIFY(camera.value()->start().ok());
        QVERIFY(waitForFrame(*camera.value(), 2, 5.0));
        fs::rename(dir.toStdString(), away.toStdString());
        QVERIFY(eventually([&] { return messages.all().size() >= 1; }, 5.0));
        const auto stalled = camera.value()->frames().latest()->sequence;
        std::this_thread::sleep_for(std::chrono::milliseconds(400));
        QCOMPARE(camera.value()->frames().latest()->sequence, stalled);
        QVERIFY(!camera.value()->health().delivering);
        QVERIFY(camera.value()->health().reopenAttempts >= 1);
        fs::rename(away.toStdString(), dir.toStdString());  // back again
        QVERIFY(waitForFrame(*camera.value(), stalled, 5.0));
        QVERIFY(eventually([&] { return messages.contains("frames again"); }, 2.0));
        camera.value()->stop();
        for (const auto& m : messages.all()) std::printf("%s\n", m.c_str());
        QCOMPARE(messages.all().size(), std::size_t(2));
        QVERIFY(messages.all()[0].find("no frames are published, so the loops hold and stop") !=
                std::string::npos);
    }
};

QTEST_GUILESS_MAIN(StereoCameraDriverTest)
#include "test_stereo_camera_driver.moc"
