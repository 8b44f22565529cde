#pragma once
// The image a calibration dialog sees, with the board's detection drawn on it (corners, and the
// board's axes when the camera is known), scaled to the widget. The stereo dialog shows what its
// own pair detection found (showDetection); the hand-eye dialog hands it every new camera frame
// (offer), and it finds the board itself in a worker, one frame at a time, so the GUI thread
// never waits on a detection: a frame that comes while one is being examined is skipped, and
// the newest one is taken next.

#include "core/calibration/BoardDetector.h"
#include "core/camera/Frame.h"
#include "ui/BoardPreview.h"

#include <QFutureWatcher>
#include <QImage>
#include <QLabel>

#include <cstdint>
#include <memory>
#include <optional>

namespace vgr::ui {

class LiveBoardView : public QLabel {
    Q_OBJECT
  public:
    explicit LiveBoardView(QWidget* parent = nullptr);
    ~LiveBoardView() override;

    // Shows `image` with what a detection found on it.
    void showDetection(const cv::Mat& image, const calib::BoardDetection& detection,
                       const std::optional<BoardAxesPx>& axes = std::nullopt);

    // Live: the board to look for, and the camera that places its axes (no matrix: corners
    // only). Taken by the next detection.
    void setBoard(const calib::CalibrationBoard& board) { board_ = board; }
    void setCamera(const cv::Mat& cameraMatrix, const cv::Mat& distortion);
    // A camera frame: examined in a worker unless it was seen already or a detection is running.
    void offer(const std::shared_ptr<const Frame>& frame);

    bool detecting() const { return run_.isRunning(); }
    std::uint64_t framesShown() const { return framesShown_; }
    // What is shown, at the image's own size, with the drawing (the widget shows it scaled).
    const QImage& shownImage() const { return image_; }
    const calib::BoardDetection& detection() const { return detection_; }
    const std::optional<BoardAxesPx>& axes() const { return axes_; }

  signals:
    void shown();

  protected:
    void resizeEvent(QResizeEvent* event) override;

  private:
    struct Examined {
        cv::Mat image;
        calib::BoardDetection detection;
        std::optional<BoardAxesPx> axes;
    };
    void onExamined();
    void showScaled();

    calib::CalibrationBoard board_;
    cv::Mat cameraMatrix_, distortion_;
    std::uint64_t lastSequence_ = 0;
    std::uint64_t framesShown_ = 0;
    QImage image_;
    calib::BoardDetection detection_;
    std::optional<BoardAxesPx> axes_;
    QFutureWatcher<std::shared_ptr<const Examined>> run_;
};

}  // namespace vgr::ui
