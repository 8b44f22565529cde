#pragma once
// Guided stereo calibration over the live camera (Cell -> Calibrate stereo…). Every new frame
// goes to a worker that finds the board in both images; a pair is kept only when the board's
// pose is new (SampleCoverage), and the X, Y, size and skew bars show what is covered. The kept
// samples are thumbnails the operator can remove. Calibrate runs in a worker (the window stays
// live, a progress bar shows where it is) once coverage is full or enough samples are in; then
// the RMS is shown and, while the board is in view, the live epipolar error and the measured
// square size. Save writes the YAML and the samples' images in the layout --calibrate-stereo
// reads; Load samples reads such a folder back to calibrate again, and intrinsics calibrated
// earlier can be kept fixed.

#include "core/calibration/StereoSampleSet.h"
#include "core/runtime/OperatorSession.h"

#include <QDialog>
#include <QFutureWatcher>
#include <QTimer>

#include <atomic>
#include <memory>
#include <optional>

class QCheckBox;
class QLabel;
class QProgressBar;
class QPushButton;

namespace vgr::ui {

class CalibrationBoardEditor;
class CoverageBars;
class LiveBoardView;
class SampleThumbnails;

class StereoCalibrationDialog : public QDialog {
    Q_OBJECT
  public:
    static constexpr int kRefreshIntervalMs = 100;
    // Calibrate is offered from this many samples on, whatever the coverage.
    static constexpr int kEnoughSamples = 16;

    explicit StereoCalibrationDialog(OperatorSession& session, QWidget* parent = nullptr);
    ~StereoCalibrationDialog() override;

    // Reads the newest snapshot: a frame not examined yet goes to the detector when it is free.
    void refresh();

    void setBoard(const calib::CalibrationBoard& board);
    calib::CalibrationBoard board() const;
    const calib::StereoSampleSet& samples() const { return samples_; }
    const calib::StereoCalibration* calibration() const { return calibration_.get(); }
    // The newest examined pair (its live checks once calibrated).
    const calib::PairDetection* lastDetection() const { return last_ ? &*last_ : nullptr; }
    std::uint64_t framesExamined() const { return framesExamined_; }
    // True from Calibrate (or Load samples) until its result is shown.
    bool calibrating() const { return calibrating_; }
    bool loading() const { return loading_; }

    void removeSample(int index);
    void startCalibration();  // what Calibrate does
    // Keeps K1, D1, K2, D2 of this calibration; solves R and T only.
    Status fixIntrinsicsFrom(const QString& yamlPath);
    // Writes DIR/stereo.yaml and DIR/left-NNNN.png, DIR/right-NNNN.png.
    Status saveTo(const QString& directory);
    void loadSamplesFrom(const QString& directory);  // in a worker

    QPushButton* calibrateButton() const { return calibrate_; }
    SampleThumbnails* thumbnails() const { return thumbnails_; }
    CoverageBars* coverageBars() const { return coverage_; }
    QLabel* resultLabel() const { return result_; }
    QLabel* liveLabel() const { return live_; }

  signals:
    void sampleKept(int count);
    void calibrated();
    // A calibration was saved: the hand-eye page can use its left camera.
    void saved(const QString& yamlPath);

  private:
    void examine(std::shared_ptr<const Frame> frame);
    void onExamined();
    void onCalibrated();
    void onLoaded();
    void showSampleState();
    void showCalibration();
    void showLive(const calib::PairDetection& d);
    void onBoardChanged();
    void chooseSaveFolder();
    void chooseLoadFolder();
    void chooseFixedIntrinsics(bool on);
    void setStatus(const QString& text);

    OperatorSession& session_;
    calib::StereoSampleSet samples_;
    std::shared_ptr<const calib::StereoCalibration> calibration_;
    std::optional<calib::StereoCalibration> fixedIntrinsics_;
    std::optional<calib::PairDetection> last_;
    std::uint64_t lastFrameSequence_ = 0;
    std::uint64_t framesExamined_ = 0;
    int samplesTaken_ = 0;  // numbers the thumbnails
    bool calibrating_ = false;
    bool loading_ = false;
    QTimer timer_;
    QFutureWatcher<calib::PairDetection> examineRun_;
    using CalibrationOutcome = std::shared_ptr<const Result<calib::StereoCalibration>>;
    QFutureWatcher<CalibrationOutcome> calibrationRun_;
    struct Loaded {
        calib::StereoSampleSet set;
        Result<std::vector<std::string>> outcome = std::vector<std::string>{};
    };
    QFutureWatcher<std::shared_ptr<Loaded>> loadRun_;
    std::shared_ptr<std::atomic<double>> progress_;

    CalibrationBoardEditor* boardEditor_ = nullptr;
    LiveBoardView* leftView_ = nullptr;
    LiveBoardView* rightView_ = nullptr;
    QLabel* status_ = nullptr;
    CoverageBars* coverage_ = nullptr;
    SampleThumbnails* thumbnails_ = nullptr;
    QPushButton* remove_ = nullptr;
    QPushButton* calibrate_ = nullptr;
    QPushButton* save_ = nullptr;
    QPushButton* load_ = nullptr;
    QCheckBox* fixIntrinsics_ = nullptr;
    QProgressBar* progressBar_ = nullptr;
    QLabel* result_ = nullptr;
    QLabel* live_ = nullptr;
};

}  // namespace vgr::ui
