#include "widgets/editor/equation_view.h"

#include "core/equations/listing.h"

#include <QApplication>
#include <QClipboard>
#include <QContextMenuEvent>
#include <QFontMetrics>
#include <QMenu>
#include <QMouseEvent>
#include <QPainter>

#include <cmath>

namespace paynter::widgets {

namespace {

    constexpr int kPadding = 4; // around each row's content
    constexpr int kGutter = 12; // between the origins' column and the equations

} // namespace

EquationView::EquationView(QWidget* parent)
    : QWidget(parent)
{
    setObjectName(QStringLiteral("equationView"));
    setMouseTracking(true);
    setBackgroundRole(QPalette::Base);
    setAutoFillBackground(true);
}

void EquationView::showSystem(const equations::EquationSystem& system)
{
    m_rows.clear();
    m_message.clear();
    const auto variable = [&](int i) { return system.variables[static_cast<std::size_t>(i)].name; };
    const expr::LeafNames names { variable, [&](int i) { return system.parameters.parameter(i).name; } };
    const auto comment = [this](const QString& text) {
        m_rows.push_back({ QString(), MathBox::word(text, false, 0.9), true });
    };
    comment(tr("%n state(s), in evaluation order", nullptr, static_cast<int>(system.states.size())));
    for (const auto& s : system.states)
        m_rows.push_back({ s.origin,
            layoutEquation(layoutDerivative(variable(s.variable)), layoutName(variable(s.derivative))) });
    for (const auto& block : system.blocks) {
        if (block.simultaneous) {
            QStringList unknowns;
            for (int eq : block.equations)
                unknowns << variable(system.equations[static_cast<std::size_t>(eq)].target);
            comment(tr("solved simultaneously for %1").arg(unknowns.join(QStringLiteral(", "))));
        }
        for (int index : block.equations) {
            const equations::Equation& eq = system.equations[static_cast<std::size_t>(index)];
            MathBox rhs = layoutExpression(eq.rhs, names);
            if (eq.table >= 0) {
                MathBox argument;
                argument.kind = MathBox::Kind::Brackets;
                argument.children.push_back(std::move(rhs));
                rhs = MathBox::row(
                    { MathBox::word(QStringLiteral("table"), false, 1.0), std::move(argument) }, 1.0);
            }
            if (eq.implicit)
                m_rows.push_back({ eq.origin,
                    MathBox::row(
                        { layoutEquation(MathBox::word(QStringLiteral("0"), false, 1.0), std::move(rhs)),
                            MathBox::word(tr("   (solved for %1)").arg(variable(eq.target)), false, 0.9) },
                        1.0) });
            else
                m_rows.push_back(
                    { eq.origin, layoutEquation(layoutName(variable(eq.target)), std::move(rhs)) });
        }
    }
    m_text = equations::listing(system, equations::ListingFormat::Text);
    m_latex = equations::listing(system, equations::ListingFormat::Latex);
    relayout();
}

void EquationView::showMessage(const QString& text)
{
    m_rows.clear();
    m_message = text;
    m_text = text;
    m_latex.clear();
    relayout();
}

void EquationView::relayout()
{
    const QFont& base = font();
    const QFontMetrics metrics(base);
    m_margin = 0;
    for (const Row& row : m_rows)
        m_margin = std::max(m_margin, metrics.horizontalAdvance(row.origin));
    m_margin = std::min(m_margin, metrics.averageCharWidth() * 24) + kGutter; // long names are elided
    int top = 0;
    m_width = 0;
    for (Row& row : m_rows) {
        measure(row.box, base);
        row.top = top;
        row.height = static_cast<int>(std::ceil(row.box.ascent + row.box.descent)) + 2 * kPadding;
        top += row.height;
        m_width = std::max(m_width, m_margin + static_cast<int>(std::ceil(row.box.width)) + 2 * kPadding);
    }
    if (!m_message.isEmpty()) {
        const QRect text = metrics.boundingRect(QRect(0, 0, 2000, 2000), Qt::TextWordWrap, m_message);
        m_width = text.width() + 2 * kPadding;
        top = text.height() + 2 * kPadding;
    }
    m_hovered = -1;
    setMinimumSize(m_width, top); // the scroll area scrolls what does not fit
    updateGeometry();
    update();
}

QSize EquationView::sizeHint() const
{
    return minimumSize();
}

QRect EquationView::rowRect(int row) const
{
    const Row& r = m_rows[static_cast<std::size_t>(row)];
    return QRect(0, r.top, width(), r.height);
}

int EquationView::rowAt(const QPoint& point) const
{
    for (int i = 0; i < rowCount(); ++i)
        if (rowRect(i).contains(point))
            return i;
    return -1;
}

void EquationView::paintEvent(QPaintEvent*)
{
    QPainter painter(this);
    painter.setRenderHint(QPainter::TextAntialiasing);
    const QPalette& colours = palette();
    if (!m_message.isEmpty()) {
        painter.setPen(colours.color(QPalette::Text));
        painter.drawText(
            rect().adjusted(kPadding, kPadding, -kPadding, -kPadding), Qt::TextWordWrap, m_message);
        return;
    }
    const QFontMetrics metrics(font());
    for (int i = 0; i < rowCount(); ++i) {
        const Row& row = m_rows[static_cast<std::size_t>(i)];
        const QRect r = rowRect(i);
        if (i == m_hovered && !row.comment)
            painter.fillRect(r, colours.color(QPalette::Highlight).lighter(170));
        else if (i % 2 == 1)
            painter.fillRect(r, colours.color(QPalette::AlternateBase));
        const double baseline = r.top() + kPadding + row.box.ascent;
        painter.setPen(colours.color(QPalette::PlaceholderText));
        painter.setFont(font());
        painter.drawText(
            QPointF(kPadding, baseline), metrics.elidedText(row.origin, Qt::ElideMiddle, m_margin - kGutter));
        painter.setPen(
            row.comment ? colours.color(QPalette::PlaceholderText) : colours.color(QPalette::Text));
        paint(row.box, painter, QPointF(row.comment ? kPadding : m_margin + kPadding, baseline), font());
    }
}

void EquationView::mousePressEvent(QMouseEvent* event)
{
    const int row = rowAt(event->position().toPoint());
    if (event->button() == Qt::LeftButton && row >= 0
        && !m_rows[static_cast<std::size_t>(row)].origin.isEmpty())
        Q_EMIT elementClicked(m_rows[static_cast<std::size_t>(row)].origin);
    QWidget::mousePressEvent(event);
}

void EquationView::mouseMoveEvent(QMouseEvent* event)
{
    const int row = rowAt(event->position().toPoint());
    if (row != m_hovered) {
        m_hovered = row;
        const bool clickable = row >= 0 && !m_rows[static_cast<std::size_t>(row)].origin.isEmpty();
        setCursor(clickable ? Qt::PointingHandCursor : Qt::ArrowCursor);
        setToolTip(clickable
                ? tr("From %1: click to select it").arg(m_rows[static_cast<std::size_t>(row)].origin)
                : QString());
        update();
    }
    QWidget::mouseMoveEvent(event);
}

void EquationView::contextMenuEvent(QContextMenuEvent* event)
{
    QMenu menu(this);
    menu.addAction(tr("Copy as text"), this, [this] { QApplication::clipboard()->setText(m_text); });
    QAction* latex
        = menu.addAction(tr("Copy as LaTeX"), this, [this] { QApplication::clipboard()->setText(m_latex); });
    latex->setEnabled(!m_latex.isEmpty());
    menu.exec(event->globalPos());
}

void EquationView::changeEvent(QEvent* event)
{
    if (event->type() == QEvent::FontChange)
        relayout();
    QWidget::changeEvent(event);
}

} // namespace paynter::widgets
