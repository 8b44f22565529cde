#include "app/CellFileSave.h"

#include <QSaveFile>
#include <QString>

namespace vgr::app {

Status saveCellFile(const CellFile& cell, const std::string& path) {
    const QString name = QString::fromStdString(path);
    QSaveFile file(name);
    if (!file.open(QIODevice::WriteOnly))
        return Status::failure("cannot save the cell file '" + path +
                               "': " + file.errorString().toStdString());
    const std::string text = cellFileToJson(cell);
    if (file.write(text.data(), static_cast<qint64>(text.size())) !=
        static_cast<qint64>(text.size())) {
        file.cancelWriting();
        return Status::failure("cannot save the cell file '" + path +
                               "': " + file.errorString().toStdString());
    }
    if (!file.commit())
        return Status::failure("cannot save the cell file '" + path +
                               "': " + file.errorString().toStdString());
    return Status::success();
}

}  // namespace vgr::app
