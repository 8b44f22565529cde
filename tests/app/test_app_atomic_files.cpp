// Every file the application saves (gain profiles, cell files, stereo and hand-eye calibration,
// reports, step-run CSVs, the window's settings) is written atomically: a write that fails part way
// (a full disk, simulated by a file-size limit, RLIMIT_FSIZE, set below the new file's size)
// reports an error naming the file and leaves the old file byte for byte as it was, with no
// temporary file left beside it. Without the limit the same save succeeds and reads back.

#include "app/CellFile.h"
#include "app/CellFileSave.h"
#include "core/calibration/HandEyeCalibrationFile.h"
#include "core/calibration/StereoCalibrationFile.h"
#include "core/common/AtomicFile.h"
#include "core/common/JsonReader.h"
#include "core/control/PidGains.h"
#include "ui/StepRunCsv.h"

#include <QDir>
#include <QSettings>
#include <QTemporaryDir>
#include <QtTest>

#include <sys/resource.h>

#include <csignal>
#include <functional>
#include <string>

using namespace vgr;

namespace {

// Files may not grow past `bytes` while this lives; writes past it fail with EFBIG (the
// signal that would kill the process is ignored), as they fail with ENOSPC on a full disk.
class FileSizeLimit {
  public:
    explicit FileSizeLimit(rlim_t bytes) {
        std::signal(SIGXFSZ, SIG_IGN);
        getrlimit(RLIMIT_FSIZE, &saved_);
        rlimit limit = saved_;
        limit.rlim_cur = bytes;
        ok_ = setrlimit(RLIMIT_FSIZE, &limit) == 0;
    }
    ~FileSizeLimit() { setrlimit(RLIMIT_FSIZE, &saved_); }
    bool ok() const { return ok_; }

  private:
    rlimit saved_{};
    bool ok_ = false;
};

std::string readAll(const QString& path) {
    auto text = readTextFile(path.toStdString(), "test file");
    return text ? text.value() : std::string("<unreadable: ") + text.error() + ">";
}

// Only the saved file is left in the folder: no temporary file beside it.
QStringList filesIn(const QTemporaryDir& dir) {
    return QDir(dir.path()).entryList(QDir::Files | QDir::Hidden, QDir::Name);
}

calib::StereoCalibration someStereoCalibration(int views) {
    calib::StereoCalibration c;
    c.imageSize = {640, 480};
    c.K1 = (cv::Mat_<double>(3, 3) << 800, 0, 320, 0, 800, 240, 0, 0, 1);
    c.K2 = c.K1.clone();
    c.D1 = cv::Mat::zeros(1, 5, CV_64F);
    c.D2 = c.D1.clone();
    c.R = cv::Mat::eye(3, 3, CV_64F);
    c.T = (cv::Mat_<double>(3, 1) << -90, 0, 0);
    c.E = cv::Mat::eye(3, 3, CV_64F);
    c.F = cv::Mat::eye(3, 3, CV_64F);
    c.R1 = c.R.clone();
    c.R2 = c.R.clone();
    c.P1 = cv::Mat::zeros(3, 4, CV_64F);
    c.P2 = cv::Mat::zeros(3, 4, CV_64F);
    c.Q = cv::Mat::eye(4, 4, CV_64F);
    c.rms = 0.2;
    for (int i = 0; i < views; ++i)
        c.views.push_back({"view" + std::to_string(i), 54, 0.1, 0.1, 0.05, 0.2});
    return c;
}

}  // namespace

class TestAtomicFiles : public QObject {
    Q_OBJECT
  private:
    // Saves with `save` once freely (the old file), then under a limit below the new file's
    // size: the save must fail with a message naming the file, and leave the old file intact.
    void checkSave(const QString& name,
                   const std::function<Status(const std::string&, int)>& save) {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString path = dir.filePath(name);
        QVERIFY2(save(path.toStdString(), 1).ok(), "the first save fails without a limit");
        const std::string old = readAll(path);
        QVERIFY(!old.empty());
        {
            FileSizeLimit limit(old.size() / 2);
            QVERIFY(limit.ok());
            const Status s = save(path.toStdString(), 2);
            QVERIFY2(!s.ok(), "a save past the size limit reports success");
            QVERIFY2(s.message().find(name.toStdString()) != std::string::npos,
                     s.message().c_str());
        }
        QCOMPARE(readAll(path), old);
        QCOMPARE(filesIn(dir).join(", "), name);
        QVERIFY(save(path.toStdString(), 2).ok());  // and without the limit the new one lands
        QVERIFY(readAll(path) != old);
    }

  private slots:
    void gainProfile() {
        checkSave("gains.json", [](const std::string& path, int version) {
            GainProfile g = loadBuiltinGainProfile("default").value();
            g.name = "version " + std::to_string(version);
            g.description = std::string(static_cast<std::size_t>(version) * 200, 'x');
            return saveGainProfileFile(g, path);
        });
    }

    void cellFile() {
        checkSave("cell.json", [](const std::string& path, int version) {
            app::CellFile cell = app::cellFromDriverUri("sim:paper-tracking");
            cell.name = "version " + std::to_string(version);
            cell.description = std::string(static_cast<std::size_t>(version) * 300, 'x');
            return app::saveCellFile(cell, path);
        });
    }

    void stereoCalibration() {
        checkSave("stereo.yaml", [](const std::string& path, int version) {
            return calib::writeStereoCalibration(someStereoCalibration(version * 20), path);
        });
    }

    void handEyeCalibration() {
        checkSave("mount.yaml", [](const std::string& path, int version) {
            calib::HandEyeResult result;
            for (int i = 0; i < version * 3; ++i) {
                calib::HandEyeSolution s;
                s.cameraInFlange.translation() = Eigen::Vector3d(0, 60, 40);
                s.residualMm = 0.1 * i;
                result.solutions.push_back(s);
            }
            return calib::writeHandEyeCalibration(result, 12, path);
        });
    }

    void report() {
        checkSave("report.json", [](const std::string& path, int version) {
            return writeFileAtomically(path,
                                       std::string(static_cast<std::size_t>(version) * 500, 'r'));
        });
    }

    void stepRunCsv() {
        checkSave("step.csv", [](const std::string& path, int version) {
            StepRun run;
            for (int i = 0; i < version * 30; ++i) run.samples.push_back({0.01 * i, 10.0, 0.3 * i});
            return ui::writeStepRunCsv(run, QString::fromStdString(path));
        });
    }

    // The window's settings (QSettings, which writes through QSaveFile): a sync that cannot
    // write reports an access error and keeps the old file.
    void settings() {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString path = dir.filePath("vgr-operator.conf");
        {
            QSettings store(path, QSettings::IniFormat);
            store.setValue("cell/recentFiles", QStringList{"a.json"});
            store.sync();
            QCOMPARE(store.status(), QSettings::NoError);
        }
        const std::string old = readAll(path);
        {
            FileSizeLimit limit(old.size() / 2);
            QVERIFY(limit.ok());
            QSettings store(path, QSettings::IniFormat);
            store.setValue("cell/recentFiles", QStringList(200, QString(40, 'x')));
            store.sync();
            QCOMPARE(store.status(), QSettings::AccessError);
        }
        QCOMPARE(readAll(path), old);
        QCOMPARE(filesIn(dir), QStringList{"vgr-operator.conf"});
    }
};

QTEST_GUILESS_MAIN(TestAtomicFiles)
#include "test_app_atomic_files.moc"
