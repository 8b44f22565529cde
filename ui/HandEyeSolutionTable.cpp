#include "ui/HandEyeSolutionTable.h"

#include <QHeaderView>

namespace vgr::ui {

namespace {

QTableWidgetItem* cell(const QString& text, bool enabled) {
    auto* item = new QTableWidgetItem(text);
    item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    Qt::ItemFlags flags = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
    if (!enabled) flags = Qt::NoItemFlags;
    item->setFlags(flags);
    return item;
}

}  // namespace

HandEyeSolutionTable::HandEyeSolutionTable(QWidget* parent) : QTableWidget(parent) {
    setObjectName("HandEyeSolutionTable");
    setColumnCount(5);
    setHorizontalHeaderLabels(
        {tr("Method"), tr("AX−XB mm"), tr("AX−XB deg"), tr("At board mm"), tr("Reprojection px")});
    horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    verticalHeader()->hide();
    setSelectionBehavior(QAbstractItemView::SelectRows);
    setSelectionMode(QAbstractItemView::SingleSelection);
    setEditTriggers(QAbstractItemView::NoEditTriggers);
    setToolTip(
        tr("The best (smallest mismatch at the board) is preselected; select another "
           "row to save that method's mount"));
    connect(this, &QTableWidget::itemSelectionChanged, this, [this] {
        if (filling_) return;
        const auto rows = selectionModel()->selectedRows();
        if (rows.isEmpty()) return;
        const int row = rows.first().row();
        if (row >= 0 && row < static_cast<int>(std::size(calib::kHandEyeMethods)))
            emit methodChosen(calib::kHandEyeMethods[row]);
    });
}

void HandEyeSolutionTable::clearResult() { setRowCount(0); }

void HandEyeSolutionTable::setResult(const calib::HandEyeResult& result) {
    filling_ = true;
    clearSpans();
    setRowCount(static_cast<int>(result.solutions.size()));
    for (int row = 0; row < rowCount(); ++row) {
        const auto& s = result.solutions[static_cast<std::size_t>(row)];
        auto* name = new QTableWidgetItem(QString::fromLatin1(toString(s.method)));
        name->setFlags(s.ok() ? Qt::ItemIsEnabled | Qt::ItemIsSelectable : Qt::NoItemFlags);
        setItem(row, 0, name);
        if (!s.ok()) {
            auto* why = cell(tr("failed: %1").arg(QString::fromStdString(s.problem)), false);
            why->setTextAlignment(Qt::AlignLeft | Qt::AlignVCenter);
            why->setToolTip(why->text());
            setItem(row, 1, why);
            setSpan(row, 1, 1, 4);
            continue;
        }
        setItem(row, 1, cell(QString::number(s.residualMm, 'f', 3), true));
        setItem(row, 2, cell(QString::number(s.residualDeg, 'f', 4), true));
        setItem(row, 3, cell(QString::number(s.residualAtBoardMm, 'f', 3), true));
        setItem(row, 4,
                cell(s.reprojectionPx ? QString::number(*s.reprojectionPx, 'f', 3)
                                      : QStringLiteral("–"),
                     true));
    }
    selectRow(result.best);
    filling_ = false;
}

}  // namespace vgr::ui
