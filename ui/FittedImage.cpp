#include "ui/FittedImage.h"

#include <QPixmap>

namespace vgr::ui {

FittedImage::FittedImage(QWidget* parent) : QLabel(parent) {
    setAlignment(Qt::AlignCenter);
    setMinimumSize(160, 120);
    // The layout gives it what there is; the pixmap never asks for its own size.
    setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Ignored);
}

void FittedImage::setImage(const QImage& image) {
    image_ = image;
    showScaled();
}

void FittedImage::resizeEvent(QResizeEvent* event) {
    QLabel::resizeEvent(event);
    showScaled();
}

void FittedImage::showScaled() {
    if (image_.isNull()) {
        setPixmap(QPixmap());
        return;
    }
    setPixmap(
        QPixmap::fromImage(image_.scaled(size(), Qt::KeepAspectRatio, Qt::SmoothTransformation)));
}

}  // namespace vgr::ui
