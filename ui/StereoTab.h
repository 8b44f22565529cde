#pragma once
// The Stereo tab: what the camera's stereo matcher makes of each frame, and its parameters.
// The live disparity in colour with its scale and the right image; the share of matched
// pixels over the image and at the target; the stereo step's time, the matcher and how often
// and at what resolution it matches the full frame; the parameters (StereoMatcherForm), whose
// edits are offered to the running matcher (settingsEdited), and a button that asks to save
// them into the cell file (saveRequested). A camera without a matcher (the ray-cast simulator,
// a recording) gets a page that says so, with its right image if it has one.
//
// It draws only while it is shown, from its ≤ 30 Hz refresh (showSnapshot): the right image
// from the snapshot's frame, the disparity and figures from the matcher's newest StereoView,
// a shared immutable snapshot taken under the camera's short lock (never a copy per frame).

#include "core/runtime/OperatorSession.h"
#include "core/stereo/StereoMatcherControls.h"
#include "core/stereo/StereoMatcherSettings.h"

#include <QWidget>

#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <optional>

class QLabel;
class QPushButton;
class QStackedWidget;

namespace vgr::ui {

class FittedImage;
class StereoMatcherForm;

// The figures the tab shows, as numbers (a test reads them).
struct StereoTabFigures {
    double matchedShare = 0.0;                 // of the whole disparity map
    std::optional<double> matchedShareTarget;  // inside the target's outline (none: no target)
    double stereoStepMs = 0.0;
    double fullFrameRateHz = 0.0;  // full-frame matches per second, over the last second
    int fullFrameScale = 1;
    std::uint64_t frameSequence = 0;
};

class StereoTab : public QWidget {
    Q_OBJECT
  public:
    explicit StereoTab(QWidget* parent = nullptr);
    ~StereoTab() override;

    using ViewSource = std::function<std::shared_ptr<const stereo::StereoView>()>;
    // The open cell's camera: its matcher's settings, or nullopt when it has none, and where
    // its newest view is read. `saveTarget` is the cell file Save writes into (empty: the cell
    // came from no file; Save then asks where).
    void setMatcher(const std::optional<stereo::StereoMatcherSettings>& settings, ViewSource views,
                    const QString& saveTarget);
    bool hasMatcher() const { return hasMatcher_; }
    void showSnapshot(const SessionSnapshot& snapshot);
    // The outcome of a save (an empty error is success).
    void saveFinished(const QString& path, const QString& error);
    // What the operator asked of the matcher was refused by it (the message says why).
    void showMatcherMessage(const QString& text);

    StereoMatcherForm* form() const { return form_; }
    QPushButton* saveButton() const { return save_; }
    FittedImage* disparityView() const { return disparity_; }
    FittedImage* rightView() const { return right_; }
    const StereoTabFigures& figures() const { return figures_; }
    QString figuresText() const;
    QString noMatcherText() const;
    QString saveMessage() const;

  signals:
    void settingsEdited(const stereo::StereoMatcherSettings& settings);
    // `path` is the cell file to save into.
    void saveRequested(const QString& path, const stereo::StereoMatcherSettings& settings);

  private:
    QWidget* buildMatcherPage();
    QWidget* buildNoMatcherPage();
    void updateFigures(const stereo::StereoView& view, const TargetObservation* observation);
    void requestSave();

    QStackedWidget* pages_ = nullptr;
    FittedImage* disparity_ = nullptr;
    QLabel* scale_ = nullptr;
    QLabel* scaleTop_ = nullptr;
    QLabel* scaleBottom_ = nullptr;
    FittedImage* right_ = nullptr;
    QLabel* figuresLabel_ = nullptr;
    StereoMatcherForm* form_ = nullptr;
    QPushButton* save_ = nullptr;
    QLabel* saveMessage_ = nullptr;
    QLabel* noMatcher_ = nullptr;
    FittedImage* noMatcherRight_ = nullptr;

    bool hasMatcher_ = false;
    QString saveTarget_;
    ViewSource views_;
    std::shared_ptr<const Frame> shownFrame_;
    std::shared_ptr<const stereo::StereoView> shownView_;
    StereoTabFigures figures_;
    // The steps seen over the last second (steady time, steps run): the rate.
    std::deque<std::pair<double, std::uint64_t>> recentFrames_;
};

}  // namespace vgr::ui
