#pragma once
// The stereo matcher's parameters as a form: the algorithm and the eleven numbers OpenCV's
// matchers take, each with a tooltip saying what it does and what changes when it changes.
// An edit is checked at once (core/stereo's problemsOf: the field at fault is named under the
// form) and only settings OpenCV takes are offered (settingsEdited), after a short pause so
// that a spin box run through its values does not remake the matcher on every step.

#include "core/stereo/StereoMatcherSettings.h"

#include <QTimer>
#include <QWidget>

#include <map>
#include <string>

class QComboBox;
class QLabel;
class QSpinBox;

namespace vgr::ui {

class StereoMatcherForm : public QWidget {
    Q_OBJECT
  public:
    static constexpr int kSettleMs = 300;

    explicit StereoMatcherForm(QWidget* parent = nullptr);

    // Shows `settings` without offering them (settingsEdited is not emitted).
    void setSettings(const stereo::StereoMatcherSettings& settings);
    stereo::StereoMatcherSettings settings() const;

    // The editor of a parameter by its JSON key ("numDisparities", "P1", ...).
    QSpinBox* spinBox(const std::string& key) const;
    QComboBox* algorithmBox() const { return algorithm_; }
    // The problem shown under the form (empty: the settings are usable).
    QString problem() const;

  signals:
    void settingsEdited(const stereo::StereoMatcherSettings& settings);

  private:
    QSpinBox* addNumber(const std::string& key, const QString& label, int min, int max, int step,
                        const QString& tooltip);
    void edited();
    void offer();

    QComboBox* algorithm_ = nullptr;
    std::map<std::string, QSpinBox*> numbers_;
    QLabel* problem_ = nullptr;
    QTimer settle_;
    bool showing_ = false;  // setSettings is filling the editors
};

}  // namespace vgr::ui
