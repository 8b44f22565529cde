#pragma once
// Which cell to connect to: the driver URIs the app offers (simulated cell with its scenes now,
// real drivers later), or one typed in. The choice is remembered in QSettings.

#include <QDialog>
#include <QStringList>

#include <optional>

class QLabel;
class QLineEdit;
class QListWidget;
class QSettings;

namespace vgr::ui {

// "sim:paper-tracking" → "Simulated cell — scene paper-tracking", for people, not parsers.
QString describeDriverUri(const QString& uri);

class DriverDialog : public QDialog {
    Q_OBJECT
  public:
    DriverDialog(const QStringList& uris, const QString& current, QWidget* parent = nullptr);
    QString selectedUri() const;

  private:
    void browseSceneFile();

    QListWidget* list_ = nullptr;
    QLineEdit* custom_ = nullptr;
    QLabel* description_ = nullptr;
};

// At start-up: the remembered driver unless `alwaysAsk` or none is remembered, else the dialog.
// nullopt when the operator cancelled. The choice is written back to `store`.
std::optional<QString> chooseDriverAtStartup(QSettings& store, const QStringList& uris,
                                             bool alwaysAsk, QWidget* parent = nullptr);

}  // namespace vgr::ui
