#include "widgets/editor/metrics_table.h"

#include <QEvent>
#include <QHeaderView>

#include <algorithm>

namespace paynter::widgets {

MetricsTable::MetricsTable(QWidget* parent)
    : QTableWidget(0, 2, parent)
{
    setHorizontalHeaderLabels({ tr("Metric"), tr("Value") });
    horizontalHeader()->setMinimumSectionSize(1); // widths are set by fitColumns()
    verticalHeader()->hide();
    setEditTriggers(QAbstractItemView::NoEditTriggers);
    setTextElideMode(Qt::ElideMiddle);
    setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff); // the columns always fit
}

void MetricsTable::fitColumns()
{
    for (int row = 0; row < rowCount(); ++row)
        if (QTableWidgetItem* name = item(row, 0))
            name->setToolTip(name->text());
    const int available = viewport()->width();
    const int value = sizeHintForColumn(1);
    const int name = std::min(sizeHintForColumn(0), std::max(available - value, available / 3));
    setColumnWidth(0, name);
    setColumnWidth(1, std::max(value, available - name)); // the rest of the width
}

bool MetricsTable::viewportEvent(QEvent* event)
{
    const bool handled = QTableWidget::viewportEvent(event);
    if (event->type() == QEvent::Resize) // the table's, or a scroll bar's coming or going
        fitColumns();
    return handled;
}

} // namespace paynter::widgets
