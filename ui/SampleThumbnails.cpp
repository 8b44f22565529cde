#include "ui/SampleThumbnails.h"

#include <QKeyEvent>

namespace vgr::ui {

SampleThumbnails::SampleThumbnails(QWidget* parent) : QListWidget(parent) {
    setObjectName("SampleThumbnails");
    setViewMode(QListView::IconMode);
    setFlow(QListView::LeftToRight);
    setWrapping(true);
    setResizeMode(QListView::Adjust);
    setMovement(QListView::Static);
    setIconSize(QSize(kThumbnailWidth, kThumbnailWidth * 3 / 4));
    setSelectionMode(QAbstractItemView::SingleSelection);
    setToolTip(tr("The kept samples; select one and press Delete to remove it"));
}

void SampleThumbnails::addSample(const QImage& leftImage, const QString& caption) {
    const QImage small = leftImage.scaledToWidth(kThumbnailWidth, Qt::SmoothTransformation);
    addItem(new QListWidgetItem(QIcon(QPixmap::fromImage(small)), caption));
    scrollToBottom();
}

void SampleThumbnails::removeSample(int index) { delete takeItem(index); }

void SampleThumbnails::keyPressEvent(QKeyEvent* event) {
    if ((event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace) &&
        currentRow() >= 0) {
        emit removeRequested(currentRow());
        return;
    }
    QListWidget::keyPressEvent(event);
}

}  // namespace vgr::ui
