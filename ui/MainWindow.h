#pragma once
// The operator window: a thin composition of the image view, the cloud view, the mode bar with
// STOP, the tuning panel (a tab beside the cloud) and the status bar. It reads the session's newest
// snapshot on a coalescing timer (≤ 30 Hz) and forwards operator actions to the session, whose
// calls never block. It owns no worker and knows no driver: the app builds the session and, when
// the operator picks another cell (driverChangeRequested), rebuilds it and calls setSession.

#include "core/recording/PlaybackTransport.h"
#include "core/recording/SessionRecorder.h"
#include "core/runtime/OperatorSession.h"
#include "core/runtime/PoseHistory.h"
#include "ui/ImageOverlay.h"
#include "ui/ModeBar.h"
#include "ui/SelectionFeedback.h"
#include "ui/UiSettings.h"

#include <QElapsedTimer>
#include <QMainWindow>
#include <QStringList>
#include <QTimer>

#include <functional>
#include <memory>

class QAction;
class QLabel;
class QSettings;
class QTabWidget;

namespace vgr::ui {

class CellMenu;
class LanguageMenu;
class CloudView;
class HandEyeCalibrationDialog;
class StereoCalibrationDialog;
class StereoTab;
class ImageView;
class LoopStatusBar;
class PlaybackBar;
class RecordControls;
class StopKeyFilter;
class TuningPanel;

class MainWindow : public QMainWindow {
    Q_OBJECT
  public:
    static constexpr int kRefreshIntervalMs = 33;  // ≤ 30 Hz, whatever the camera rate

    MainWindow(OperatorSession& session, QSettings& store, QStringList driverUris,
               QWidget* parent = nullptr);
    ~MainWindow() override;

    // Another session after a driver change; nullptr while the app rebuilds it.
    void setSession(OperatorSession* session);
    // What Record and Cell → Record… record with (the app's, over the open cell's camera);
    // nullptr while there is none. A running recording is stopped first.
    void setRecorder(SessionRecorder* recorder);
    // A playback cell's transport (the bar under the image); nullptr hides the bar.
    void setPlayback(PlaybackTransport* transport);
    // The simulated cell's hand-moved target (the paper's Perspex plate), dragged to a pixel:
    // only a simulator has one, so the app gives it apart from the session (empty: none). A
    // new session forgets it.
    void setHandTargetMover(std::function<void(cv::Point2i)> mover);
    // Reads the newest snapshot and updates every view (the timer calls this).
    void refresh();

    ImageView* imageView() const { return image_; }
    CloudView* cloudView() const { return cloud_; }
    TuningPanel* tuningPanel() const { return tuning_; }
    // The camera's stereo matcher: its disparity, figures and parameters (the app connects it
    // to the open cell's camera).
    StereoTab* stereoTab() const { return stereo_; }
    ModeBar* modeBar() const { return modeBar_; }
    // Cell → Open, Open recent, Save, Save as: the app answers its requests.
    CellMenu* cellMenu() const { return cellMenu_; }
    // View → Language: the choice for the next start.
    LanguageMenu* languageMenu() const { return languageMenu_; }
    LoopStatusBar* loopStatus() const { return status_; }
    RecordControls* recordControls() const { return record_; }
    PlaybackBar* playbackBar() const { return playback_; }
    // The hint the status bar shows now (what the last click or action led to); empty when none.
    QString hint() const;
    QTabWidget* sideTabs() const { return sideTabs_; }
    StereoCalibrationDialog* stereoCalibrationDialog() const { return stereoCalibration_; }
    HandEyeCalibrationDialog* handEyeCalibrationDialog() const { return handEyeCalibration_; }
    const UiSettings& settings() const { return settings_; }
    const ContourPoints& pendingContour() const { return contour_; }
    // The picked contour points where they are in the newest image: the picked pixels moved
    // with the camera (each is anchored on the surface it showed when picked).
    ContourPoints shownContour() const;
    bool hasPendingContour() const { return contourPicks_ > 0; }

  signals:
    void driverChangeRequested(const QString& uri);

  protected:
    void closeEvent(QCloseEvent* event) override;

  private:
    void buildMenus();
    void buildOverlayToolBar();
    void onImageClicked(QPoint pixel);
    void onContourClick(QPoint pixel);
    std::optional<Eigen::Vector3d> anchorNow(cv::Point2i pixel) const;
    std::optional<cv::Point2i> shownPixel(const std::optional<Eigen::Vector3d>& anchor,
                                          cv::Point2i picked) const;
    void clearContour();
    // The camera pose when the shown frame was taken (the robot state is newer than the frame).
    Pose cameraAtShownFrame() const;
    void onStart();
    void onStop();
    void chooseDriver();
    // The calibration dialogs: one each, opened beside the window (not modal).
    void openStereoCalibration();
    void openHandEyeCalibration();
    void closeCalibrationDialogs();
    void showHint(const QString& text, int timeoutMs = 8000);
    void updateViews(const SessionSnapshot& snapshot);
    void saveSettings();

    OperatorSession* session_;
    std::function<void(cv::Point2i)> handTargetMover_;
    QSettings& store_;
    QStringList driverUris_;
    UiSettings settings_;

    ImageView* image_ = nullptr;
    CloudView* cloud_ = nullptr;
    ModeBar* modeBar_ = nullptr;
    CellMenu* cellMenu_ = nullptr;
    LanguageMenu* languageMenu_ = nullptr;
    TuningPanel* tuning_ = nullptr;
    StereoTab* stereo_ = nullptr;
    QTabWidget* sideTabs_ = nullptr;  // the cloud, the tuning panel and the stereo tab
    LoopStatusBar* status_ = nullptr;
    RecordControls* record_ = nullptr;
    PlaybackBar* playback_ = nullptr;
    StopKeyFilter* stopKeys_ = nullptr;
    StereoCalibrationDialog* stereoCalibration_ = nullptr;
    HandEyeCalibrationDialog* handEyeCalibration_ = nullptr;
    QTimer refreshTimer_;
    QElapsedTimer clock_;
    QLabel* hint_ = nullptr;
    QTimer hintTimer_;
    SelectionFeedback selection_;  // a track click the tracker has not answered yet

    std::shared_ptr<const SessionSnapshot> lastSnapshot_;
    std::shared_ptr<const Frame> shownFrame_;
    std::shared_ptr<const TargetObservation> shownObservation_;
    std::optional<QPoint> selectedPixel_;
    ContourPoints contour_;  // as picked, in the image of the moment of each pick
    std::optional<Eigen::Vector3d> contourStartInBase_;
    std::optional<Eigen::Vector3d> contourEndInBase_;
    PoseHistory cameraPoses_{90};  // 3 s of snapshots at 30 Hz
    int contourPicks_ = 0;         // 0 none, 1 start only, 2 start and end
    bool contourDirty_ = true;
    bool cloudStale_ = false;  // new data arrived while the cloud tab was hidden
};

}  // namespace vgr::ui
