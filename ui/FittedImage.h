#pragma once
// An image scaled to the widget with its aspect kept (the Stereo tab's disparity and right
// images); it keeps the image at its own size and scales it only when shown or resized.

#include <QImage>
#include <QLabel>

namespace vgr::ui {

class FittedImage : public QLabel {
    Q_OBJECT
  public:
    explicit FittedImage(QWidget* parent = nullptr);

    void setImage(const QImage& image);
    const QImage& image() const { return image_; }

  protected:
    void resizeEvent(QResizeEvent* event) override;

  private:
    void showScaled();
    QImage image_;
};

}  // namespace vgr::ui
