#include "ui/DriverDialog.h"

#include "ui/UiSettings.h"

#include <QDialogButtonBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSettings>
#include <QVBoxLayout>

namespace vgr::ui {

QString describeDriverUri(const QString& uri) {
    const QString kind = uri.section(':', 0, 0);
    const QString rest = uri.section(':', 1);
    if (kind == QLatin1String("cell"))
        return rest.endsWith(QLatin1String(".json"))
                   ? DriverDialog::tr("Cell file %1").arg(rest)
                   : DriverDialog::tr("Built-in cell %1 (simulated camera and arm)").arg(rest);
    if (kind == QLatin1String("sim"))
        return rest.isEmpty() ? DriverDialog::tr("Simulated cell — default scene")
                              : DriverDialog::tr("Simulated cell — scene %1").arg(rest);
    if (kind == QLatin1String("playback"))
        return DriverDialog::tr("Playback of recording %1").arg(rest);
    if (kind == QLatin1String("egm")) return DriverDialog::tr("ABB robot over EGM at %1").arg(rest);
    if (kind == QLatin1String("stereo")) return DriverDialog::tr("Stereo camera %1").arg(rest);
    return uri;
}

DriverDialog::DriverDialog(const QStringList& uris, const QString& current, QWidget* parent)
    : QDialog(parent) {
    setWindowTitle(tr("Connect to a cell"));
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(new QLabel(tr("Choose the cell to connect to:"), this));
    list_ = new QListWidget(this);
    list_->setToolTip(tr("Drivers this build offers. The simulated cell needs no hardware"));
    for (const QString& uri : uris) {
        auto* item = new QListWidgetItem(describeDriverUri(uri), list_);
        item->setData(Qt::UserRole, uri);
        item->setToolTip(uri);
        if (uri == current) list_->setCurrentItem(item);
    }
    if (!list_->currentItem() && list_->count() > 0) list_->setCurrentRow(0);
    layout->addWidget(list_, 1);

    // The typed URI on a line of its own (its hint is long), the pickers on the next, right.
    auto* browseRow = new QHBoxLayout;
    custom_ = new QLineEdit(this);
    custom_->setPlaceholderText(tr("or type a driver URI, e.g. sim:/path/scene.json"));
    custom_->setToolTip(
        tr("cell:NAME_OR_FILE, sim:NAME_OR_FILE, playback:DIR. Overrides the list "
           "when not empty"));
    if (!current.isEmpty() && !uris.contains(current)) custom_->setText(current);
    auto* browseCell = new QPushButton(tr("Cell file…"), this);
    browseCell->setToolTip(tr("Pick a cell JSON file (resources/cells/README.md)"));
    auto* browse = new QPushButton(tr("Scene file…"), this);
    browse->setToolTip(tr("Pick a scene JSON file for the simulated cell"));
    auto* browseRecording = new QPushButton(tr("Recording…"), this);
    browseRecording->setObjectName("BrowseRecording");
    browseRecording->setToolTip(
        tr("Pick a recording's folder (made with Record or --record) to play it back"));
    browseRow->addStretch(1);
    browseRow->addWidget(browseCell);
    browseRow->addWidget(browse);
    browseRow->addWidget(browseRecording);
    layout->addWidget(custom_);
    layout->addLayout(browseRow);

    description_ = new QLabel(this);
    description_->setWordWrap(true);
    layout->addWidget(description_);

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("Connect"));
    layout->addWidget(buttons);

    auto describe = [this] { description_->setText(tr("Will connect to: %1").arg(selectedUri())); };
    connect(list_, &QListWidget::currentItemChanged, this, describe);
    connect(custom_, &QLineEdit::textChanged, this, describe);
    connect(list_, &QListWidget::itemDoubleClicked, this, &QDialog::accept);
    connect(browse, &QPushButton::clicked, this, &DriverDialog::browseSceneFile);
    connect(browseRecording, &QPushButton::clicked, this, &DriverDialog::browseRecording);
    connect(browseCell, &QPushButton::clicked, this, [this] {
        const QString path =
            QFileDialog::getOpenFileName(this, tr("Cell file"), {}, tr("Cells (*.json)"));
        if (!path.isEmpty()) custom_->setText(QStringLiteral("cell:") + path);
    });
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    chooseDirectory_ = [](QWidget* parent, const QString& title, const QString& start) {
        return QFileDialog::getExistingDirectory(parent, title, start);
    };
    describe();
    resize(560, 380);
}

QString DriverDialog::selectedUri() const {
    const QString typed = custom_->text().trimmed();
    if (!typed.isEmpty()) return typed;
    if (auto* item = list_->currentItem()) return item->data(Qt::UserRole).toString();
    return {};
}

void DriverDialog::browseSceneFile() {
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Scene file"), {}, tr("Scenes (*.json)"));
    if (!path.isEmpty()) custom_->setText(QStringLiteral("sim:") + path);
}

// A recording is a folder (frames/, session.json), not a file: a folder chooser, starting at
// the one typed or chosen last if it is a playback.
void DriverDialog::browseRecording() {
    const QString uri = selectedUri();
    const QString start =
        uri.startsWith(QLatin1String("playback:")) ? uri.section(':', 1) : QString();
    const QString dir = chooseDirectory_(this, tr("Recording folder"), start);
    if (!dir.isEmpty()) custom_->setText(QStringLiteral("playback:") + dir);
}

std::optional<QString> chooseDriverAtStartup(QSettings& store, const QStringList& uris,
                                             bool alwaysAsk, QWidget* parent) {
    UiSettings settings = loadUiSettings(store);
    if (!alwaysAsk && !settings.driverUri.isEmpty()) return settings.driverUri;
    DriverDialog dialog(uris, settings.driverUri, parent);
    if (dialog.exec() != QDialog::Accepted || dialog.selectedUri().isEmpty()) return std::nullopt;
    settings.driverUri = dialog.selectedUri();
    saveUiSettings(settings, store);
    return settings.driverUri;
}

}  // namespace vgr::ui
