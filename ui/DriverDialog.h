#pragma once
// Which cell to connect to: the driver URIs the app offers (simulated cell with its scenes now,
// real drivers later), or one typed in. The choice is remembered in QSettings.

#include <QDialog>
#include <QStringList>

#include <functional>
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

    // Asks for a recording's folder (parent, title, start folder); empty: cancelled. By default
    // QFileDialog::getExistingDirectory; tests give their own.
    using DirectoryChooser =
        std::function<QString(QWidget* parent, const QString& title, const QString& start)>;
    void setDirectoryChooser(DirectoryChooser chooser) { chooseDirectory_ = std::move(chooser); }

  private:
    void browseSceneFile();
    void browseRecording();

    QListWidget* list_ = nullptr;
    QLineEdit* custom_ = nullptr;
    QLabel* description_ = nullptr;
    DirectoryChooser chooseDirectory_;
};

// At start-up: the remembered driver unless `alwaysAsk` or none is remembered, else the dialog.
// nullopt when the operator cancelled. The choice is written back to `store`.
std::optional<QString> chooseDriverAtStartup(QSettings& store, const QStringList& uris,
                                             bool alwaysAsk, QWidget* parent = nullptr);

}  // namespace vgr::ui
