#pragma once
// The tuning panel: the six loops' gains (live), named profiles (built-in "default" and
// "paper", or JSON files, saved atomically), step tests with their chart and metrics, and
// relay auto-tune. It talks to nobody directly: the main window forwards its signals to the
// session and feeds it snapshots.

#include "core/runtime/OperatorSession.h"

#include <QWidget>

class QBoxLayout;
class QComboBox;
class QLabel;

namespace vgr::ui {

class AutotunePanel;
class GainTable;
class StepTestPanel;
struct UiSettings;

class TuningPanel : public QWidget {
    Q_OBJECT
  public:
    static constexpr int kSideBySideMinWidth = 900;  // px; narrower stacks gains over steps

    explicit TuningPanel(UiSettings& settings, QWidget* parent = nullptr);

    void setGains(const GainProfile& profile);
    GainProfile gains() const;
    void showSnapshot(const SessionSnapshot& snapshot);

    // Profile files, without dialogs (the buttons open dialogs and call these).
    Status loadProfile(const QString& nameOrFile);
    Status saveProfile(const QString& path);

    GainTable* gainTable() const { return table_; }
    StepTestPanel* stepTests() const { return steps_; }
    AutotunePanel* autotune() const { return autotune_; }
    QString message() const;

  signals:
    void gainsChanged(const vgr::GainProfile& profile);
    void stepTestRequested(vgr::Axis axis, double amplitude, double durationS);
    void autotuneRequested(vgr::Axis axis);

  protected:
    // Side by side when wide (a bottom dock); stacked when narrow (a tab beside the image).
    void resizeEvent(QResizeEvent* event) override;

  private:
    void showMessage(const QString& text, bool isError);
    void chooseFileToLoad();
    void chooseFileToSave();

    UiSettings& settings_;
    GainTable* table_ = nullptr;
    QComboBox* profiles_ = nullptr;
    QLabel* profileName_ = nullptr;
    QLabel* message_ = nullptr;
    StepTestPanel* steps_ = nullptr;
    AutotunePanel* autotune_ = nullptr;
    QBoxLayout* columns_ = nullptr;
};

}  // namespace vgr::ui
