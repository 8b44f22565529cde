#include "ui/StereoMatcherForm.h"

#include <QComboBox>
#include <QFormLayout>
#include <QLabel>
#include <QSpinBox>

namespace vgr::ui {

StereoMatcherForm::StereoMatcherForm(QWidget* parent) : QWidget(parent) {
    auto* form = new QFormLayout(this);
    form->setContentsMargins(0, 0, 0, 0);
    algorithm_ = new QComboBox(this);
    algorithm_->setObjectName("algorithm");
    algorithm_->addItem(tr("SGBM (5 directions)"), QStringLiteral("sgbm"));
    algorithm_->addItem(tr("SGBM HH (8 directions, full)"), QStringLiteral("hh"));
    algorithm_->addItem(tr("SGBM 3-way (3 directions)"), QStringLiteral("3way"));
    algorithm_->addItem(tr("Block matching (BM)"), QStringLiteral("bm"));
    algorithm_->setToolTip(
        tr("Which OpenCV matcher runs. SGBM smooths the disparity along 5 directions; HH along "
           "8, better on slanted surfaces but several times slower and with much more memory; "
           "3-way along 3, the fastest SGBM, a little noisier. BM compares blocks only: the "
           "fastest, with holes wherever the texture is weak."));
    form->addRow(tr("Algorithm"), algorithm_);
    connect(algorithm_, &QComboBox::currentIndexChanged, this, [this] { edited(); });

    addNumber("numDisparities", tr("Disparities"), 16, 1024, 16,
              tr("How many disparities are searched from the minimum, a multiple of 16. More "
                 "reaches nearer surfaces (the nearest depth is f·B / (min + this)), but the "
                 "match takes proportionally longer and the leftmost columns of that width "
                 "cannot be matched."));
    addNumber("minDisparity", tr("Minimum disparity"), -256, 1024, 1,
              tr("The smallest disparity searched, in pixels: the farthest depth seen is "
                 "f·B / this. Raising it drops the far background and shifts the searched range "
                 "nearer."));
    addNumber("blockSize", tr("Block size"), 1, 255, 2,
              tr("The side of the matched block, odd (SGBM 3 to 7, BM 5 to 21). Larger blocks "
                 "match weak texture and give fewer holes, but blur edges and thin objects and "
                 "take longer."));
    addNumber("P1", tr("P1 (small steps)"), 0, 100000, 10,
              tr("SGBM's penalty on a 1-pixel change of disparity between neighbours; 0 takes "
                 "8·blockSize². Larger values smooth slanted and curved surfaces more."));
    addNumber("P2", tr("P2 (large steps)"), 0, 400000, 10,
              tr("SGBM's penalty on larger jumps between neighbours, above P1; 0 takes "
                 "32·blockSize². Larger values give flatter, smoother surfaces but round off "
                 "real depth edges."));
    addNumber("uniquenessRatio", tr("Uniqueness %"), 0, 100, 1,
              tr("By how many percent the best match must beat the second best (5 to 15). "
                 "Higher rejects more ambiguous pixels: fewer wrong matches, more holes."));
    addNumber("textureThreshold", tr("Texture threshold"), 0, 10000, 1,
              tr("The least texture a block needs to be matched: the sum of the horizontal "
                 "gradient over the block (about 70 for a 5 px block of plain surface with 1 "
                 "grey level of noise, several hundred on printed texture). Higher leaves plain "
                 "surfaces unmatched instead of guessed, and holes in faint texture."));
    addNumber("speckleWindowSize", tr("Speckle window"), 0, 10000, 10,
              tr("The largest patch of disparity, in pixels, removed as a speckle when it "
                 "differs from its surroundings; 0 keeps every speckle. Larger removes more "
                 "isolated blobs, and small real objects with them."));
    addNumber("speckleRange", tr("Speckle range"), 0, 64, 1,
              tr("How much the disparity may vary inside one connected patch, in pixels (1 or "
                 "2). Larger joins more into one patch, so fewer speckles are removed."));
    addNumber("disp12MaxDiff", tr("Left-right check"), -1, 64, 1,
              tr("The largest difference, in pixels, between the left-to-right and the "
                 "right-to-left match; -1 turns the check off. Smaller rejects more occluded and "
                 "wrong pixels, leaving more holes."));
    addNumber("preFilterCap", tr("Prefilter cap"), 1, 63, 1,
              tr("Where the prefiltered image (its x-derivative) is clipped, 1 to 63. Smaller "
                 "makes the match less sensitive to lighting differences between the cameras "
                 "and to strong edges, at the cost of detail."));

    problem_ = new QLabel(this);
    problem_->setObjectName("MatcherProblem");
    problem_->setWordWrap(true);
    problem_->setStyleSheet(QStringLiteral("color: #c0392b;"));
    form->addRow(problem_);

    settle_.setSingleShot(true);
    settle_.setInterval(kSettleMs);
    connect(&settle_, &QTimer::timeout, this, &StereoMatcherForm::offer);
    setSettings({});
}

QSpinBox* StereoMatcherForm::addNumber(const std::string& key, const QString& label, int min,
                                       int max, int step, const QString& tooltip) {
    auto* box = new QSpinBox(this);
    box->setObjectName(QString::fromStdString(key));
    box->setRange(min, max);
    box->setSingleStep(step);
    box->setToolTip(tooltip);
    // Typing "128" must not offer 1 and 12 on the way.
    box->setKeyboardTracking(false);
    auto* form = static_cast<QFormLayout*>(layout());
    form->addRow(label, box);
    form->labelForField(box)->setToolTip(tooltip);
    numbers_[key] = box;
    connect(box, &QSpinBox::valueChanged, this, [this] { edited(); });
    return box;
}

QSpinBox* StereoMatcherForm::spinBox(const std::string& key) const {
    const auto it = numbers_.find(key);
    return it == numbers_.end() ? nullptr : it->second;
}

QString StereoMatcherForm::problem() const { return problem_->text(); }

void StereoMatcherForm::setSettings(const stereo::StereoMatcherSettings& s) {
    showing_ = true;
    algorithm_->setCurrentIndex(
        std::max(0, algorithm_->findData(QString::fromStdString(toString(s.algorithm)))));
    numbers_["numDisparities"]->setValue(s.numDisparities);
    numbers_["minDisparity"]->setValue(s.minDisparity);
    numbers_["blockSize"]->setValue(s.blockSize);
    numbers_["P1"]->setValue(s.p1);
    numbers_["P2"]->setValue(s.p2);
    numbers_["uniquenessRatio"]->setValue(s.uniquenessRatio);
    numbers_["textureThreshold"]->setValue(s.textureThreshold);
    numbers_["speckleWindowSize"]->setValue(s.speckleWindowSize);
    numbers_["speckleRange"]->setValue(s.speckleRange);
    numbers_["disp12MaxDiff"]->setValue(s.disp12MaxDiff);
    numbers_["preFilterCap"]->setValue(s.preFilterCap);
    showing_ = false;
    settle_.stop();
    problem_->clear();
}

stereo::StereoMatcherSettings StereoMatcherForm::settings() const {
    stereo::StereoMatcherSettings s;
    const std::string name = algorithm_->currentData().toString().toStdString();
    const auto& names = stereo::matcherAlgorithmNames();
    for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i] == name) s.algorithm = static_cast<stereo::MatcherAlgorithm>(i);
    const auto value = [this](const char* key) { return numbers_.at(key)->value(); };
    s.numDisparities = value("numDisparities");
    s.minDisparity = value("minDisparity");
    s.blockSize = value("blockSize");
    s.p1 = value("P1");
    s.p2 = value("P2");
    s.uniquenessRatio = value("uniquenessRatio");
    s.textureThreshold = value("textureThreshold");
    s.speckleWindowSize = value("speckleWindowSize");
    s.speckleRange = value("speckleRange");
    s.disp12MaxDiff = value("disp12MaxDiff");
    s.preFilterCap = value("preFilterCap");
    return s;
}

void StereoMatcherForm::edited() {
    if (showing_) return;
    const auto problems = stereo::problemsOf(settings());
    if (!problems.empty()) {
        // Said at once; nothing reaches the matcher until the settings are usable.
        settle_.stop();
        problem_->setText(tr("%1: %2 (not applied)")
                              .arg(QString::fromStdString(problems.front().field),
                                   QString::fromStdString(problems.front().problem)));
        return;
    }
    problem_->clear();
    settle_.start();
}

void StereoMatcherForm::offer() {
    if (stereo::problemsOf(settings()).empty()) emit settingsEdited(settings());
}

}  // namespace vgr::ui
