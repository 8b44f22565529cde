#include "ui/LiveBoardView.h"

#include <QPixmap>
#include <QtConcurrent>

namespace vgr::ui {

LiveBoardView::LiveBoardView(QWidget* parent) : QLabel(parent) {
    setObjectName("LiveBoardView");
    setText(tr("waiting for the camera…"));
    setAlignment(Qt::AlignCenter);
    setStyleSheet(QStringLiteral("background: #202327; color: #c8c8c8;"));
    // The pixmap follows the widget's size, never the other way round.
    setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Ignored);
    connect(&run_, &QFutureWatcher<std::shared_ptr<const Examined>>::finished, this,
            &LiveBoardView::onExamined);
}

// A worker still running holds copies of what it uses and finishes into the void.
LiveBoardView::~LiveBoardView() = default;

void LiveBoardView::setCamera(const cv::Mat& cameraMatrix, const cv::Mat& distortion) {
    cameraMatrix_ = cameraMatrix.clone();
    distortion_ = distortion.clone();
}

void LiveBoardView::offer(const std::shared_ptr<const Frame>& frame) {
    if (!frame || frame->left.empty() || frame->sequence == lastSequence_ || run_.isRunning())
        return;
    lastSequence_ = frame->sequence;
    run_.setFuture(QtConcurrent::run([frame, board = board_, K = cameraMatrix_, D = distortion_] {
        auto e = std::make_shared<Examined>();
        e->image = frame->left;
        e->detection = calib::BoardDetector(board).detect(frame->left);
        e->axes = boardAxesInImage(board, e->detection, K, D);
        return std::shared_ptr<const Examined>(std::move(e));
    }));
}

void LiveBoardView::onExamined() {
    const std::shared_ptr<const Examined> e = run_.result();
    showDetection(e->image, e->detection, e->axes);
}

void LiveBoardView::showDetection(const cv::Mat& image, const calib::BoardDetection& detection,
                                  const std::optional<BoardAxesPx>& axes) {
    image_ = boardPreview(image, detection, axes);
    detection_ = detection;
    axes_ = axes;
    ++framesShown_;
    showScaled();
    setToolTip(detection.found()
                   ? tr("Board found: %1 corners").arg(detection.corners.size())
                   : tr("No board: %1").arg(QString::fromStdString(detection.problem)));
    emit shown();
}

void LiveBoardView::resizeEvent(QResizeEvent* event) {
    QLabel::resizeEvent(event);
    showScaled();
}

void LiveBoardView::showScaled() {
    if (image_.isNull()) return;
    setPixmap(QPixmap::fromImage(
        image_.scaled(contentsRect().size(), Qt::KeepAspectRatio, Qt::SmoothTransformation)));
}

}  // namespace vgr::ui
