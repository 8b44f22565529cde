#include "ui/CalibrationBoardEditor.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSpinBox>

#include <opencv2/aruco/dictionary.hpp>

namespace vgr::ui {

CalibrationBoardEditor::CalibrationBoardEditor(QWidget* parent) : QWidget(parent) {
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    cols_ = new QSpinBox(this);
    rows_ = new QSpinBox(this);
    for (QSpinBox* s : {cols_, rows_}) s->setRange(2, 60);
    cols_->setObjectName("BoardCols");
    rows_->setObjectName("BoardRows");
    square_ = new QDoubleSpinBox(this);
    square_->setObjectName("BoardSquare");
    square_->setRange(1.0, 500.0);
    square_->setDecimals(2);
    square_->setSuffix(tr(" mm"));
    charuco_ = new QCheckBox(tr("ChArUco, markers"), this);
    charuco_->setToolTip(tr("A ChArUco board (DICT_5X5_100), counted by its squares"));
    marker_ = new QDoubleSpinBox(this);
    marker_->setRange(1.0, 500.0);
    marker_->setSuffix(tr(" mm"));
    layout->addWidget(new QLabel(tr("Board"), this));
    layout->addWidget(cols_);
    layout->addWidget(new QLabel(QStringLiteral("×"), this));
    layout->addWidget(rows_);
    layout->addWidget(new QLabel(tr("squares of"), this));
    layout->addWidget(square_);
    layout->addWidget(charuco_);
    layout->addWidget(marker_);
    layout->addStretch(1);
    setToolTip(
        tr("A chessboard is counted by its inner corners (e.g. 9×6), a ChArUco board by "
           "its squares"));
    setBoard(calib::CalibrationBoard{});
    for (QSpinBox* s : {cols_, rows_})
        connect(s, &QSpinBox::valueChanged, this, &CalibrationBoardEditor::boardChanged);
    for (QDoubleSpinBox* s : {square_, marker_})
        connect(s, &QDoubleSpinBox::valueChanged, this, &CalibrationBoardEditor::boardChanged);
    connect(charuco_, &QCheckBox::toggled, this, [this](bool on) {
        marker_->setEnabled(on);
        emit boardChanged();
    });
}

calib::CalibrationBoard CalibrationBoardEditor::board() const {
    calib::CalibrationBoard b;
    b.cols = cols_->value();
    b.rows = rows_->value();
    b.squareMm = square_->value();
    if (charuco_->isChecked()) {
        b.kind = calib::BoardKind::Charuco;
        b.markerMm = marker_->value();
        b.dictionary = cv::aruco::DICT_5X5_100;
    }
    return b;
}

void CalibrationBoardEditor::setBoard(const calib::CalibrationBoard& b) {
    const QSignalBlocker a(cols_), c(rows_), d(square_), e(charuco_), f(marker_);
    cols_->setValue(b.cols);
    rows_->setValue(b.rows);
    square_->setValue(b.squareMm);
    charuco_->setChecked(b.kind == calib::BoardKind::Charuco);
    marker_->setValue(b.markerMm > 0.0 ? b.markerMm : 0.75 * b.squareMm);
    marker_->setEnabled(charuco_->isChecked());
    emit boardChanged();
}

}  // namespace vgr::ui
