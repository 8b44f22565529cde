#pragma once
// The point-cloud view: a CloudRenderer's off-screen picture painted by a plain QWidget.
// Left drag rotates, right drag or the wheel zooms, middle drag (or Shift + left) pans.
// Renders on demand and coalesced, and only when the scene or the view changed: a new cloud is
// kept until the next render (at most every kSceneRenderIntervalMs), so frames that arrive in
// between cost nothing; the operator's rotate, zoom and pan render at most every
// kMinRenderIntervalMs. The GUI shares the machine's cores with the camera and the tracker:
// rebuilding and drawing every cloud at the camera's rate took most of a core.

#include "ui/CloudScene.h"

#include <QElapsedTimer>
#include <QImage>
#include <QTimer>
#include <QWidget>

#include <memory>
#include <optional>

class QToolButton;

namespace vgr::ui {

class CloudRenderer;

class CloudView : public QWidget {
    Q_OBJECT
  public:
    static constexpr int kMinRenderIntervalMs = 40;     // view changes: ≤ 25 renders a second
    static constexpr int kSceneRenderIntervalMs = 100;  // new clouds: ≤ 10 a second

    explicit CloudView(QWidget* parent = nullptr);
    ~CloudView() override;

    void setScene(const CloudScene& scene);
    // Re-frames on the current cloud (the "Reset view" button).
    void resetView();
    // Re-frames on the next cloud with points: the app calls it when another cell connects.
    void frameNextCloud();
    // Renders now if something changed (tests and screenshots; the timer does it otherwise).
    // A hidden view (another tab in front) does not render; it catches up when shown.
    void renderNow();
    const QImage& lastRender() const { return lastRender_; }
    int renderCount() const { return renderCount_; }
    // Brought up to date with the newest scene first.
    CloudRenderer& renderer();

    QSize sizeHint() const override { return {560, 480}; }
    QSize minimumSizeHint() const override { return {240, 200}; }

  protected:
    void paintEvent(QPaintEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void showEvent(QShowEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;

  private:
    void scheduleRender(int minIntervalMs = kMinRenderIntervalMs);
    void applyPendingScene();

    std::unique_ptr<CloudRenderer> renderer_;
    std::optional<CloudScene> pendingScene_;
    QImage lastRender_;
    QTimer renderTimer_;
    QElapsedTimer sinceLastRender_;
    QToolButton* resetButton_ = nullptr;
    bool dirty_ = true;
    bool hasPoints_ = false;
    int renderCount_ = 0;
    QPoint lastPos_;
    Qt::MouseButtons buttons_;
};

}  // namespace vgr::ui
