#include "ui/StereoTab.h"

#include "core/perception/TargetObservation.h"
#include "ui/DisparityImage.h"
#include "ui/FittedImage.h"
#include "ui/StereoMatcherForm.h"

#include <QGridLayout>
#include <QLabel>
#include <QPainter>
#include <QPen>
#include <QPixmap>
#include <QPushButton>
#include <QScrollArea>
#include <QStackedWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cstdlib>

namespace vgr::ui {

namespace {

constexpr int kScaleWidthPx = 14;
constexpr double kRateWindowS = 1.0;
constexpr long long kOutlineFramesApart = 2;

QString algorithmLabel(stereo::MatcherAlgorithm a) {
    switch (a) {
        case stereo::MatcherAlgorithm::SgbmHH:
            return StereoTab::tr("SGBM HH");
        case stereo::MatcherAlgorithm::Sgbm3Way:
            return StereoTab::tr("SGBM 3-way");
        case stereo::MatcherAlgorithm::Bm:
            return StereoTab::tr("BM");
        default:
            return StereoTab::tr("SGBM");
    }
}

// The target's outline in the view's frame: none when the observation is of a frame more than
// kOutlineFramesApart from the view's (the robot moves the target in the image between them;
// a view behind a fresh selection would be judged by an outline it never saw).
std::optional<cv::Rect> targetOutline(const TargetObservation* observation,
                                      long long viewFrameSequence) {
    if (!observation || !observation->measured()) return std::nullopt;
    const long long apart =
        std::llabs(static_cast<long long>(observation->frameSequence) - viewFrameSequence);
    if (apart > kOutlineFramesApart) return std::nullopt;
    for (const auto& c : observation->explanation.candidates)
        if (c.chosen && !c.bbox.empty()) return c.bbox;
    return std::nullopt;
}

}  // namespace

StereoTab::StereoTab(QWidget* parent) : QWidget(parent) {
    setObjectName("StereoTab");
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    pages_ = new QStackedWidget(this);
    pages_->addWidget(buildNoMatcherPage());
    pages_->addWidget(buildMatcherPage());
    layout->addWidget(pages_);
    setMatcher(std::nullopt, {}, {});
}

StereoTab::~StereoTab() = default;

QWidget* StereoTab::buildMatcherPage() {
    auto* page = new QWidget(this);
    auto* grid = new QGridLayout(page);
    grid->setContentsMargins(0, 0, 0, 0);

    auto* disparityTitle = new QLabel(tr("Disparity"), page);
    disparityTitle->setToolTip(
        tr("The matched disparity of the left image: red near, blue far, "
           "black unmatched. The white frame is the region matched at "
           "full quality around the target."));
    grid->addWidget(disparityTitle, 0, 0);
    grid->addWidget(new QLabel(tr("Right image"), page), 0, 2);
    disparity_ = new FittedImage(page);
    disparity_->setObjectName("DisparityImage");
    disparity_->setToolTip(disparityTitle->toolTip());
    grid->addWidget(disparity_, 1, 0);

    // The colour scale: the searched range, its near end at the top.
    auto* scaleBox = new QWidget(page);
    auto* scaleLayout = new QVBoxLayout(scaleBox);
    scaleLayout->setContentsMargins(0, 0, 0, 0);
    scaleLayout->setSpacing(1);
    scaleTop_ = new QLabel(scaleBox);
    scaleBottom_ = new QLabel(scaleBox);
    scale_ = new QLabel(scaleBox);
    scale_->setObjectName("DisparityScale");
    scale_->setFixedWidth(kScaleWidthPx);
    scale_->setScaledContents(true);
    scale_->setPixmap(QPixmap::fromImage(disparityScale(kScaleWidthPx, 256)));
    scale_->setToolTip(
        tr("Colour scale: disparity in pixels over the searched range "
           "(depth = focal length × baseline / disparity)"));
    scaleLayout->addWidget(scaleTop_);
    scaleLayout->addWidget(scale_, 1);
    scaleLayout->addWidget(scaleBottom_);
    grid->addWidget(scaleBox, 1, 1);

    right_ = new FittedImage(page);
    right_->setObjectName("RightImage");
    grid->addWidget(right_, 1, 2);
    grid->setRowStretch(1, 1);
    grid->setColumnStretch(0, 1);
    grid->setColumnStretch(2, 1);

    figuresLabel_ = new QLabel(page);
    figuresLabel_->setObjectName("StereoFigures");
    figuresLabel_->setWordWrap(true);
    figuresLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    grid->addWidget(figuresLabel_, 2, 0, 1, 3);

    auto* scroll = new QScrollArea(page);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    form_ = new StereoMatcherForm(scroll);
    scroll->setWidget(form_);
    grid->addWidget(scroll, 3, 0, 1, 3);
    grid->setRowStretch(3, 1);
    connect(form_, &StereoMatcherForm::settingsEdited, this, &StereoTab::settingsEdited);

    auto* saveRow = new QHBoxLayout;
    save_ = new QPushButton(tr("Save to cell file"), page);
    save_->setObjectName("SaveMatcherButton");
    save_->setToolTip(
        tr("Writes these parameters into the cell file's stereo_matcher block "
           "(the rest of the file stays as it is); the cell opens with them next "
           "time."));
    connect(save_, &QPushButton::clicked, this, &StereoTab::requestSave);
    saveMessage_ = new QLabel(page);
    saveMessage_->setObjectName("SaveMatcherMessage");
    saveMessage_->setWordWrap(true);
    saveRow->addWidget(save_);
    saveRow->addWidget(saveMessage_, 1);
    grid->addLayout(saveRow, 4, 0, 1, 3);
    return page;
}

QWidget* StereoTab::buildNoMatcherPage() {
    auto* page = new QWidget(this);
    auto* layout = new QVBoxLayout(page);
    noMatcher_ = new QLabel(page);
    noMatcher_->setObjectName("NoMatcherText");
    noMatcher_->setWordWrap(true);
    noMatcher_->setText(
        tr("This camera has no stereo matcher: its depth does not come from matching the left "
           "and right images (a ray-cast simulated camera, or a recording), so there is no "
           "disparity to show and no parameter to set. A stereo: camera, or a simulated scene "
           "with \"depth\": \"matched\", has them."));
    layout->addWidget(noMatcher_);
    layout->addWidget(new QLabel(tr("Right image"), page));
    noMatcherRight_ = new FittedImage(page);
    noMatcherRight_->setObjectName("NoMatcherRightImage");
    layout->addWidget(noMatcherRight_, 1);
    return page;
}

void StereoTab::setMatcher(const std::optional<stereo::StereoMatcherSettings>& settings,
                           ViewSource views, const QString& saveTarget) {
    hasMatcher_ = settings.has_value() && views;
    views_ = hasMatcher_ ? std::move(views) : ViewSource();
    saveTarget_ = saveTarget;
    pages_->setCurrentIndex(hasMatcher_ ? 1 : 0);
    if (settings) form_->setSettings(*settings);
    saveMessage_->clear();
    shownFrame_.reset();
    shownView_.reset();
    recentFrames_.clear();
    figures_ = {};
    disparity_->setImage({});
    right_->setImage({});
    noMatcherRight_->setImage({});
    figuresLabel_->setText(tr("Waiting for the first matched frame…"));
}

void StereoTab::showSnapshot(const SessionSnapshot& snapshot) {
    const std::shared_ptr<const Frame>& frame = snapshot.frame;
    if (frame && frame != shownFrame_) {
        shownFrame_ = frame;
        (hasMatcher_ ? right_ : noMatcherRight_)->setImage(greyImage(frame->right));
    }
    if (!hasMatcher_) return;
    std::shared_ptr<const stereo::StereoView> view = views_();
    if (!view || view == shownView_ || view->disparity.empty()) return;
    shownView_ = view;
    const stereo::StereoMatcherSettings& m = view->matcher;
    QImage coloured = colouredDisparity(view->disparity, m.minDisparity, m.maxDisparity());
    const cv::Rect r = view->focusRegion & cv::Rect(0, 0, coloured.width(), coloured.height());
    if (!r.empty()) {
        // The region matched at full quality, 3 px wide so that it shows in the scaled view.
        QPainter painter(&coloured);
        painter.setPen(QPen(Qt::white, 3));
        painter.drawRect(QRect(r.x, r.y, r.width, r.height));
    }
    disparity_->setImage(coloured);
    scaleTop_->setText(QString::number(m.maxDisparity()));
    scaleBottom_->setText(QString::number(m.minDisparity));
    // The observation is of the snapshot's frame; the target's outline moves little in the
    // frame or two the view may be ahead of or behind it.
    updateFigures(*view, snapshot.observation.get());
}

void StereoTab::updateFigures(const stereo::StereoView& view,
                              const TargetObservation* observation) {
    recentFrames_.emplace_back(view.steadyS, view.stepsRun);
    while (recentFrames_.size() > 2 &&
           recentFrames_.back().first - recentFrames_.front().first > kRateWindowS)
        recentFrames_.pop_front();
    // Every stereo step matches the full frame (at full or reduced resolution): the rate is
    // that of the steps, counted by the matcher (the window may show only some of them) on
    // the steady clock (a simulated camera's frames are stamped on its simulated clock).
    const double spanS = recentFrames_.back().first - recentFrames_.front().first;
    figures_.fullFrameRateHz =
        spanS > 0.0
            ? static_cast<double>(recentFrames_.back().second - recentFrames_.front().second) /
                  spanS
            : 0.0;
    figures_.matchedShare = matchedShare(view.disparity);
    const auto outline = targetOutline(observation, static_cast<long long>(view.frameSequence));
    figures_.matchedShareTarget =
        outline ? std::optional<double>(matchedShare(view.disparity, *outline)) : std::nullopt;
    const stereo::StereoTiming& time = view.timing;
    figures_.stereoStepMs = time.totalMs();
    figures_.fullFrameScale = view.fullFrameScale;
    figures_.frameSequence = view.frameSequence;

    const stereo::StereoMatcherSettings& m = view.matcher;
    const QString target =
        figures_.matchedShareTarget
            ? tr("%1 % at the target").arg(100.0 * *figures_.matchedShareTarget, 0, 'f', 1)
            : tr("no target measured");
    const QString fullFrame =
        view.fullFrameScale > 1
            ? tr("full frame at 1/%1 resolution %2 times a second, the target's region at full "
                 "quality")
                  .arg(view.fullFrameScale)
                  .arg(figures_.fullFrameRateHz, 0, 'f', 1)
            : tr("full frame at full quality %1 times a second")
                  .arg(figures_.fullFrameRateHz, 0, 'f', 1);
    figuresLabel_->setText(
        tr("Matched: %1 % of the image, %2.\nStereo step: %3 ms (remap %4, match %5, "
           "reproject %6).\nMatcher: %7, %8 disparities from %9, block %10; %11.")
            .arg(100.0 * figures_.matchedShare, 0, 'f', 1)
            .arg(target)
            .arg(time.totalMs(), 0, 'f', 1)
            .arg(time.remapMs, 0, 'f', 1)
            .arg(time.matchMs, 0, 'f', 1)
            .arg(time.reprojectMs, 0, 'f', 1)
            .arg(algorithmLabel(m.algorithm))
            .arg(m.numDisparities)
            .arg(m.minDisparity)
            .arg(m.blockSize)
            .arg(fullFrame));
}

void StereoTab::requestSave() {
    saveMessage_->setText(saveTarget_.isEmpty()
                              ? tr("This cell was read from no cell file: choose where to save "
                                   "it…")
                              : tr("Saving…"));
    emit saveRequested(saveTarget_, form_->settings());
}

void StereoTab::saveFinished(const QString& path, const QString& error) {
    if (!error.isEmpty()) {
        saveMessage_->setText(tr("Not saved: %1").arg(error));
        return;
    }
    saveTarget_ = path;
    saveMessage_->setText(tr("Saved into %1").arg(path));
}

void StereoTab::showMatcherMessage(const QString& text) { saveMessage_->setText(text); }

QString StereoTab::figuresText() const { return figuresLabel_->text(); }
QString StereoTab::noMatcherText() const { return noMatcher_->text(); }
QString StereoTab::saveMessage() const { return saveMessage_->text(); }

}  // namespace vgr::ui
