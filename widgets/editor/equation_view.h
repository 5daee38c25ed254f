#pragma once
// The Equations dock's page: the model's equations in evaluation order, typeset
// (widgets/editor/equation_layout.h), one row per equation with the element it comes from in
// the margin. A click on a row names that element (the window selects it on the canvas); the
// context menu copies the whole listing as text or LaTeX.
#include "core/equations/equation_system.h"
#include "widgets/editor/equation_layout.h"

#include <QWidget>

namespace paynter::widgets {

class EquationView : public QWidget {
    Q_OBJECT

public:
    explicit EquationView(QWidget* parent = nullptr);

    void showSystem(const equations::EquationSystem& system);
    // Instead of equations (no elements yet, or why there are none): a message in the rows' place.
    void showMessage(const QString& text);

    int rowCount() const { return static_cast<int>(m_rows.size()); }
    QString rowOrigin(int row) const { return m_rows[static_cast<std::size_t>(row)].origin; }
    QRect rowRect(int row) const;
    // Where `row` shows its equation: the typeset part, right of the margin.
    const MathBox& rowBox(int row) const { return m_rows[static_cast<std::size_t>(row)].box; }
    const QString& message() const { return m_message; }
    const QString& text() const { return m_text; } // the listing as plain text, or the message

    QSize sizeHint() const override;

Q_SIGNALS:
    void elementClicked(const QString& name); // as the model names it ("pzt.C_p" inside an instance)

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void contextMenuEvent(QContextMenuEvent* event) override;
    void changeEvent(QEvent* event) override;

private:
    struct Row {
        QString origin; // the element; "" for a comment row
        MathBox box; // the equation, or the comment as one word
        bool comment = false;
        int top = 0, height = 0; // in the widget
    };
    void relayout();
    int rowAt(const QPoint& point) const;

    std::vector<Row> m_rows;
    QString m_message;
    QString m_text, m_latex; // the listing, for the clipboard
    int m_margin = 0; // width of the origins' column
    int m_width = 0;
    int m_hovered = -1;
};

} // namespace paynter::widgets
