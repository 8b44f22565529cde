#pragma once
// The kept samples as thumbnails of their left images, in the order they were taken; the
// operator selects one and removes it (the Remove button or the Delete key).

#include <QListWidget>

namespace vgr::ui {

class SampleThumbnails : public QListWidget {
    Q_OBJECT
  public:
    static constexpr int kThumbnailWidth = 120;

    explicit SampleThumbnails(QWidget* parent = nullptr);

    void addSample(const QImage& leftImage, const QString& caption);
    void removeSample(int index);

  signals:
    void removeRequested(int index);

  protected:
    void keyPressEvent(QKeyEvent* event) override;
};

}  // namespace vgr::ui
