#pragma once
// Camera-to-flange (hand-eye) calibration (Cell -> Calibrate hand-eye…). Propose poses plans
// tilts about the board the camera sees (HandEyePoseGenerator); Run poses has the control
// thread visit them through the safety limiter every mode's commands pass (STOP, Esc or Space
// stops it at any moment), and a sample is taken at each pose once the robot stands still.
// Instead, the operator may jog the robot and press Take sample. Solve runs in a worker: the
// stereo pair is calibrated from the samples unless a calibration was loaded, then all five
// methods are solved and shown side by side, the best selected; Save writes the mount YAML
// that --camera-mount reads. The live left image shows the board found on it, with its axes
// (LiveBoardView, detected in a worker). The robot's reported tool pose is taken as the flange:
// run the cell without --camera-mount while calibrating.

#include "core/calibration/HandEyeCalibrator.h"
#include "core/calibration/HandEyePoseGenerator.h"
#include "core/calibration/StereoCalibrator.h"
#include "core/runtime/OperatorSession.h"

#include <QDialog>
#include <QFutureWatcher>
#include <QTimer>

#include <memory>
#include <optional>

class QDoubleSpinBox;
class QLabel;
class QListWidget;
class QPushButton;

namespace vgr::ui {

class CalibrationBoardEditor;
class HandEyeSolutionTable;
class LiveBoardView;

class HandEyeCalibrationDialog : public QDialog {
    Q_OBJECT
  public:
    static constexpr int kRefreshIntervalMs = 50;

    explicit HandEyeCalibrationDialog(OperatorSession& session, QWidget* parent = nullptr);
    ~HandEyeCalibrationDialog() override;

    void refresh();

    void setBoard(const calib::CalibrationBoard& board);
    // The left camera to measure the board with; without one, Solve calibrates the pair from
    // the samples.
    void setStereoCalibration(std::shared_ptr<const calib::StereoCalibration> calibration);
    Status loadStereoCalibration(const QString& yamlPath);

    void proposePoses();  // from the newest frame (in a worker)
    void runPoses();
    // Moves the robot by `step` along or about one tool axis (0..5: x y z rx ry rz).
    void jog(int axis, double sign);
    void takeSample();  // the newest frame at the robot's pose; it must stand still
    void solve();
    Status saveTo(const QString& yamlPath);

    const calib::HandEyePosePlan* plan() const { return plan_.get(); }
    std::size_t sampleCount() const { return views_.size(); }
    const std::optional<calib::HandEyeResult>& result() const { return result_; }
    // A detection or a solution is in a worker, or its result not shown yet.
    bool busy() const { return detecting_ || solving_; }
    bool runningPoses() const;
    HandEyeSolutionTable* table() const { return table_; }
    // The live left image with the board's corners and axes drawn (detected in a worker).
    LiveBoardView* liveView() const { return live_; }
    QLabel* statusLabel() const { return status_; }

  signals:
    void posesProposed();
    void solved();

  private:
    struct View {
        calib::StereoSample stereo;
        Pose flangeInBase = Pose::Identity();
    };
    struct Detection {
        View view;
        std::optional<Eigen::Vector3d> boardCentre;  // camera frame, when the board was seen
        std::string problem;
    };
    enum class DetectPurpose { Propose, PlanSample, ManualSample };
    struct SolveOutcome {
        std::string error;
        std::optional<calib::StereoCalibration> stereo;  // calibrated from the samples
        std::optional<calib::HandEyeResult> result;
        std::size_t samples = 0;
    };

    void detect(const std::shared_ptr<const Frame>& frame, const Pose& flange,
                DetectPurpose purpose);
    void onDetected();
    void onSolved();
    void showPlan();
    void updateButtons();
    void showChosen();
    void setStatus(const QString& text);
    void showLiveState();
    void chooseStereoFile();
    void chooseSaveFile();

    OperatorSession& session_;
    std::shared_ptr<const calib::StereoCalibration> stereo_;
    std::shared_ptr<const calib::HandEyePosePlan> plan_;
    std::vector<View> views_;
    std::optional<calib::HandEyeResult> result_;
    std::size_t resultSamples_ = 0;
    // The calibration motion this page started: which plan id is ours, and which pose's sample
    // was already handed over.
    bool awaitingPlan_ = false;
    std::uint64_t planIdBefore_ = 0;
    std::uint64_t ourPlanId_ = 0;
    std::optional<std::size_t> sampleSentFor_;
    DetectPurpose purpose_ = DetectPurpose::Propose;
    bool detecting_ = false;
    bool solving_ = false;
    QTimer timer_;
    QFutureWatcher<std::shared_ptr<Detection>> detectRun_;
    QFutureWatcher<std::shared_ptr<SolveOutcome>> solveRun_;

    CalibrationBoardEditor* boardEditor_ = nullptr;
    LiveBoardView* live_ = nullptr;
    QLabel* liveState_ = nullptr;
    QLabel* camera_ = nullptr;
    QListWidget* poses_ = nullptr;
    QLabel* status_ = nullptr;
    QLabel* samplesLabel_ = nullptr;
    QDoubleSpinBox* jogMm_ = nullptr;
    QDoubleSpinBox* jogDeg_ = nullptr;
    QPushButton* propose_ = nullptr;
    QPushButton* run_ = nullptr;
    QPushButton* take_ = nullptr;
    QPushButton* solve_ = nullptr;
    QPushButton* save_ = nullptr;
    HandEyeSolutionTable* table_ = nullptr;
    QLabel* chosen_ = nullptr;
};

}  // namespace vgr::ui
