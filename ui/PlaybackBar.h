#pragma once
// The transport bar of a playback cell (playback:DIR): step back, play/pause, step forward, the
// speed (0.25× to 4×, or as fast as frames can be read), a position slider, which frame is shown
// and the last damaged frame met (its file and what is wrong). Perception runs on the played
// frames with the settings in use, so a recording can be tuned on. It talks to the driver's
// PlaybackTransport, whose calls return at once, and reads its state on the refresh timer.

#include "core/recording/PlaybackTransport.h"

#include <QElapsedTimer>
#include <QWidget>

#include <optional>

class QComboBox;
class QLabel;
class QSlider;
class QToolButton;

namespace vgr::ui {

class PlaybackBar : public QWidget {
    Q_OBJECT
  public:
    explicit PlaybackBar(QWidget* parent = nullptr);

    void setTransport(PlaybackTransport* transport);  // nullptr hides the bar
    void refresh();

    QToolButton* playButton() const { return play_; }
    QToolButton* stepBackButton() const { return back_; }
    QToolButton* stepForwardButton() const { return forward_; }
    QComboBox* speedBox() const { return speed_; }
    QSlider* positionSlider() const { return position_; }
    QString positionText() const;
    QString problemText() const;

  signals:
    // A damaged frame was met (once per new problem), for the status bar.
    void damagedFrame(const QString& problem);

  private:
    PlaybackTransport* transport_ = nullptr;
    QToolButton* back_ = nullptr;
    QToolButton* play_ = nullptr;
    QToolButton* forward_ = nullptr;
    QComboBox* speed_ = nullptr;
    QSlider* position_ = nullptr;
    QLabel* where_ = nullptr;
    QLabel* problem_ = nullptr;
    std::uint64_t damagedSeen_ = 0;
    // A position the operator asked for and the playback has not shown yet: the slider stays
    // there instead of jumping back to the frame still shown (reading one takes tens of ms).
    std::optional<std::size_t> seeking_;
    QElapsedTimer seekingSince_;
};

}  // namespace vgr::ui
