#pragma once
// The run panel's metrics: one row per metric, its name and its value with the unit. The
// value is never cut off: when both columns do not fit, the name column gives way (names
// elided in the middle, where "S.stroke.E" and "S.stroke.Mp" differ least), and a name's
// tool tip is the whole name.
#include <QTableWidget>

namespace paynter::widgets {

class MetricsTable : public QTableWidget {
    Q_OBJECT

public:
    explicit MetricsTable(QWidget* parent = nullptr);

    // After the rows changed: the value column as wide as its widest value, the name column
    // what is left (at least a third of the width).
    void fitColumns();

protected:
    bool viewportEvent(QEvent* event) override;
};

} // namespace paynter::widgets
