#include "widgets/plots/interactive_plot.h"

#include "core/io/result_files.h"
#include "widgets/plots/plot_builder.h"
#include "widgets/plots/qcustomplot_include.h"

#include <QApplication>
#include <QClipboard>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenu>
#include <QMimeData>
#include <QScrollArea>
#include <QSvgGenerator>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace paynter::widgets {

namespace {

    constexpr int kPanelHeight = 150; // a panel below this cannot show readable ticks

    // y of `series` at `x` by linear interpolation (x ascending), NaN outside its range.
    double valueAt(const analysis::PlotSeries& series, double x)
    {
        const auto& xs = series.x;
        const auto& ys = series.y;
        const std::size_t n = std::min(xs.size(), ys.size());
        if (n == 0 || !(x >= xs.front() && x <= xs[n - 1]))
            return std::numeric_limits<double>::quiet_NaN();
        const auto upper = std::lower_bound(xs.begin(), xs.begin() + static_cast<std::ptrdiff_t>(n), x);
        const auto i = static_cast<std::size_t>(upper - xs.begin());
        if (i == 0)
            return ys[0];
        const double t = (x - xs[i - 1]) / (xs[i] - xs[i - 1]);
        return ys[i - 1] + t * (ys[i] - ys[i - 1]);
    }

    bool readable(const analysis::PlotSeries& series)
    {
        return series.style == analysis::SeriesStyle::Line
            || series.style == analysis::SeriesStyle::LineMarkers
            || series.style == analysis::SeriesStyle::Markers;
    }

    QString readoutNumber(double v)
    {
        return std::isfinite(v) ? QString::number(v, 'g', 5) : QStringLiteral("-");
    }

    QString withUnit(double v, const QString& unit)
    {
        return unit.isEmpty() ? readoutNumber(v) : readoutNumber(v) + QLatin1Char(' ') + unit;
    }

} // namespace

InteractivePlot::InteractivePlot(QWidget* parent)
    : QWidget(parent)
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    auto* tools = new QHBoxLayout;
    tools->setContentsMargins(4, 2, 4, 0);
    auto button = [this, tools](const QString& text, const QString& name, const QString& tip) {
        auto* b = new QToolButton(this);
        b->setText(text);
        b->setObjectName(name);
        b->setToolTip(tip);
        tools->addWidget(b);
        return b;
    };
    QToolButton* fitButton = button(
        tr("Fit"), QStringLiteral("fit"), tr("Rescale every panel to its data (or double-click the plot)"));
    m_cursorButton
        = button(tr("Cursors"), QStringLiteral("cursors"), tr("Click: cursor A, Shift+click: cursor B"));
    m_cursorButton->setCheckable(true);
    QToolButton* exportButton = button(tr("Export..."), QStringLiteral("export"),
        tr("Save the plot as PNG, SVG or PDF, or its data as CSV"));
    QToolButton* copyButton = button(
        tr("Copy"), QStringLiteral("copy"), tr("Copy the picture and the data (CSV) to the clipboard"));
    QToolButton* measuredButton = button(tr("Measured"), QStringLiteral("measured"),
        tr("Draw measured data (a CSV of time and value) over the plot, to compare"));
    measuredButton->setPopupMode(QToolButton::InstantPopup);
    auto* measuredMenu = new QMenu(measuredButton); // the button owns it
    measuredMenu->setObjectName(QStringLiteral("measuredMenu"));
    measuredMenu
        ->addAction(tr("Add measured data..."), this,
            [this] {
                const QString path = m_measuredPrompt
                    ? m_measuredPrompt()
                    : QFileDialog::getOpenFileName(
                        this, tr("Measured data"), QString(), tr("CSV files (*.csv *.txt);;All files (*)"));
                if (!path.isEmpty())
                    addMeasured(path);
            })
        ->setObjectName(QStringLiteral("addMeasured"));
    measuredMenu->addAction(tr("Remove measured data"), this, &InteractivePlot::removeMeasured)
        ->setObjectName(QStringLiteral("removeMeasured"));
    measuredButton->setMenu(measuredMenu);
    tools->addStretch(1);
    layout->addLayout(tools);

    m_plot = new QCustomPlot;
    m_plot->setObjectName(QStringLiteral("resultPlot"));
    m_plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    m_scroll = new QScrollArea(this);
    m_scroll->setWidgetResizable(true);
    m_scroll->setFrameShape(QFrame::NoFrame);
    m_scroll->setWidget(m_plot); // the scroll area owns it
    layout->addWidget(m_scroll, 1);
    m_readout = new QLabel(this);
    m_readout->setObjectName(QStringLiteral("cursorReadout"));
    m_readout->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_readout->setWordWrap(true);
    m_readout->hide();
    layout->addWidget(m_readout);

    connect(fitButton, &QToolButton::clicked, this, &InteractivePlot::fit);
    connect(m_cursorButton, &QToolButton::toggled, this, &InteractivePlot::setCursorsEnabled);
    connect(exportButton, &QToolButton::clicked, this, &InteractivePlot::chooseExport);
    connect(copyButton, &QToolButton::clicked, this, &InteractivePlot::copyToClipboard);
    // Rebuilding the plot inside its own mouse handler would pull the panels from under
    // it: the fit and a unit change wait for the event loop.
    connect(m_plot, &QCustomPlot::mouseDoubleClick, this,
        [this](QMouseEvent*) { QTimer::singleShot(0, this, &InteractivePlot::fit); });
    connect(m_plot, &QCustomPlot::mouseWheel, this, [this](QWheelEvent*) { m_userView = true; });
    connect(m_plot, &QCustomPlot::mouseMove, this, [this](QMouseEvent* event) {
        if (event->buttons() & Qt::LeftButton && !m_cursorButton->isChecked())
            m_userView = true;
    });
    connect(m_plot, &QCustomPlot::mousePress, this, &InteractivePlot::pressed);
    connect(m_plot, &QCustomPlot::legendClick, this,
        [this](QCPLegend*, QCPAbstractLegendItem* item, QMouseEvent*) {
            auto* entry = qobject_cast<QCPPlottableLegendItem*>(item);
            if (!entry)
                return;
            QCPAbstractPlottable* curve = entry->plottable();
            curve->setVisible(!curve->visible());
            entry->setTextColor(curve->visible() ? Qt::black : Qt::gray);
            // A band is two graphs: the lower edge follows the upper one it fills to.
            if (auto* graph = qobject_cast<QCPGraph*>(curve); graph && graph->channelFillGraph())
                graph->channelFillGraph()->setVisible(curve->visible());
            m_plot->replot();
        });
    connect(m_plot, &QCustomPlot::axisClick, this,
        [this](QCPAxis* axis, QCPAxis::SelectablePart, QMouseEvent* event) {
            if (event->button() == Qt::RightButton)
                axisMenu(axis, event->globalPosition().toPoint());
        });
    connect(m_plot, &QCustomPlot::beforeReplot, this, &InteractivePlot::spaceTicks);
}

void InteractivePlot::showResult(const ExperimentResult& result, bool live)
{
    m_result = result;
    m_spec = analysis::standardPlot(result);
    if (!live)
        m_userView = false;
    render();
}

void InteractivePlot::setOverlays(std::vector<PlotOverlay> overlays)
{
    m_overlays = std::move(overlays);
    if (m_result)
        render();
}

bool InteractivePlot::addMeasured(const QString& path)
{
    // Without a unit in the header the values are taken in the unit the first output is shown in.
    const QString fallback
        = m_result && !m_result->columns.empty() ? m_result->columns.front().unit : QString();
    auto loaded = loadMeasuredOverlay(path, fallback);
    if (!loaded) {
        Q_EMIT message(tr("Cannot overlay %1:\n%2").arg(path, loaded.errorText()));
        return false;
    }
    m_measured.push_back(std::move(loaded.value()));
    if (m_result)
        render();
    const MeasuredOverlay& added = m_measured.back();
    const bool shown = !m_unplacedMeasured.contains(added.label);
    Q_EMIT message(shown && m_result
            ? tr("Overlaid %1 points of %2 [%3]").arg(added.time.size()).arg(added.label, added.valueUnit)
            : tr("%1 [%2] is kept; no panel of this plot shows time against that unit")
                  .arg(added.label, added.valueUnit));
    return true;
}

void InteractivePlot::removeMeasured()
{
    m_measured.clear();
    if (m_result)
        render();
}

void InteractivePlot::clear()
{
    m_result.reset();
    m_spec = {};
    m_shown = {};
    m_overlays.clear();
    m_cursors[0].reset();
    m_cursors[1].reset();
    m_plot->clearPlottables();
    m_plot->clearItems();
    m_plot->plotLayout()->clear();
    m_plot->replot();
    updateReadout();
}

void InteractivePlot::render()
{
    // The ranges the user chose survive a live update.
    std::vector<std::pair<QCPRange, QCPRange>> kept;
    if (m_userView)
        for (QCPAxisRect* rect : m_plot->axisRects())
            kept.emplace_back(rect->axis(QCPAxis::atBottom)->range(), rect->axis(QCPAxis::atLeft)->range());
    m_shown = m_spec;
    useReadableUnits(m_shown);
    for (const auto& [axis, unit] : m_units)
        convertAxis(m_shown, axis, unit);
    const int columns = std::max(1, m_shown.columns);
    const int rows = (static_cast<int>(m_shown.panels.size()) + columns - 1) / columns;
    m_plot->setMinimumHeight(40 + kPanelHeight * std::max(1, rows));
    m_plot->clearItems();
    buildPlot(*m_plot, m_shown);
    drawOverlays();
    m_unplacedMeasured = drawMeasured(*m_plot, m_shown, m_measured);
    const auto rects = m_plot->axisRects();
    for (QCPAxisRect* rect : rects) {
        rect->setRangeDrag(Qt::Horizontal | Qt::Vertical);
        rect->setRangeZoom(Qt::Horizontal | Qt::Vertical);
    }
    if (m_userView && kept.size() == static_cast<std::size_t>(rects.size()))
        for (qsizetype i = 0; i < rects.size(); ++i) {
            rects[i]->axis(QCPAxis::atBottom)->setRange(kept[static_cast<std::size_t>(i)].first);
            rects[i]->axis(QCPAxis::atLeft)->setRange(kept[static_cast<std::size_t>(i)].second);
        }
    drawCursors();
    m_plot->replot();
    updateReadout();
    Q_EMIT replotted();
}

void InteractivePlot::drawOverlays()
{
    const auto rects = m_plot->axisRects();
    for (std::size_t o = 0; o < m_overlays.size(); ++o) {
        analysis::PlotSpec faint = analysis::standardPlot(m_overlays[o].result);
        if (faint.panels.size() != m_shown.panels.size())
            continue; // another shape (the experiment was changed): nothing to compare
        for (int k = 0; k < static_cast<int>(faint.panels.size()); ++k) {
            const auto& shown = m_shown.panels[static_cast<std::size_t>(k)];
            if (!convertAxis(faint, { k, false }, shown.x.unit)
                || !convertAxis(faint, { k, true }, shown.y.unit))
                continue;
            QCPAxisRect* rect = rects.value(k);
            if (!rect)
                continue;
            for (const auto& series : faint.panels[static_cast<std::size_t>(k)].series) {
                if (!readable(series) && series.style != analysis::SeriesStyle::Path)
                    continue;
                QCPGraph* graph
                    = m_plot->addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
                graph->setName(m_overlays[o].label);
                graph->setPen(QPen(QColor(120, 120, 120, 110), 1.2, Qt::DashLine));
                graph->setData(QVector<double>(series.x.begin(), series.x.end()),
                    QVector<double>(series.y.begin(), series.y.end()), true);
                graph->setLayer(QStringLiteral("background"));
                graph->setProperty("overlay", true);
                if (!m_userView)
                    widenToShow(graph);
            }
        }
    }
}

void InteractivePlot::widenToShow(QCPGraph* overlay)
{
    // The panel was fitted to the current result; an earlier run that goes beyond it (a
    // slider's previous value) is widened into view rather than cut off at the frame.
    const auto widen = [](QCPAxis* axis, const QCPRange& data) {
        const QCPRange shown = axis->range();
        if (data.lower >= shown.lower && data.upper <= shown.upper)
            return;
        QCPRange wider(std::min(shown.lower, data.lower), std::max(shown.upper, data.upper));
        if (axis->scaleType() == QCPAxis::stLinear) {
            const double margin = 0.05 * wider.size();
            wider = QCPRange(data.lower < shown.lower ? wider.lower - margin : wider.lower,
                data.upper > shown.upper ? wider.upper + margin : wider.upper);
        }
        axis->setRange(wider);
    };
    const bool logKeys = overlay->keyAxis()->scaleType() == QCPAxis::stLogarithmic;
    const bool logValues = overlay->valueAxis()->scaleType() == QCPAxis::stLogarithmic;
    bool found = false;
    const QCPRange keys = overlay->getKeyRange(found, logKeys ? QCP::sdPositive : QCP::sdBoth);
    if (found)
        widen(overlay->keyAxis(), keys);
    const QCPRange values = overlay->getValueRange(found, logValues ? QCP::sdPositive : QCP::sdBoth);
    if (found)
        widen(overlay->valueAxis(), values);
}

void InteractivePlot::spaceTicks()
{
    // One tick label per ~45 px of height and ~110 px of width: three stacked panels in
    // a short plot get two or three ticks each instead of overlapping labels.
    for (QCPAxisRect* rect : m_plot->axisRects()) {
        QCPAxis* x = rect->axis(QCPAxis::atBottom);
        QCPAxis* y = rect->axis(QCPAxis::atLeft);
        if (x->scaleType() == QCPAxis::stLinear && !x->ticker().dynamicCast<QCPAxisTickerText>())
            x->ticker()->setTickCount(std::clamp(rect->width() / 110, 2, 8));
        if (y->scaleType() == QCPAxis::stLinear && !y->ticker().dynamicCast<QCPAxisTickerText>())
            y->ticker()->setTickCount(std::clamp(rect->height() / 45, 2, 6));
    }
}

int InteractivePlot::panelOf(const QCPAxisRect* rect) const
{
    const auto rects = m_plot->axisRects();
    for (qsizetype i = 0; i < rects.size(); ++i)
        if (rects[i] == rect)
            return static_cast<int>(i);
    return -1;
}

std::optional<AxisRef> InteractivePlot::refOf(const QCPAxis* axis) const
{
    if (!axis)
        return std::nullopt;
    const int panel = panelOf(axis->axisRect());
    if (panel < 0)
        return std::nullopt;
    return AxisRef { panel, axis->axisType() == QCPAxis::atLeft || axis->axisType() == QCPAxis::atRight };
}

QString InteractivePlot::axisUnit(const AxisRef& axis) const
{
    if (axis.panel < 0 || axis.panel >= static_cast<int>(m_shown.panels.size()))
        return {};
    const auto& panel = m_shown.panels[static_cast<std::size_t>(axis.panel)];
    return axis.y ? panel.y.unit : panel.x.unit;
}

bool InteractivePlot::setAxisUnit(const AxisRef& axis, const QString& unit)
{
    analysis::PlotSpec trial = m_shown;
    if (!convertAxis(trial, axis, unit))
        return false;
    m_units[axis] = unit;
    if (!axis.y)
        for (auto& cursor : m_cursors)
            if (cursor && cursor->panel == axis.panel)
                cursor.reset(); // its x was in the old unit
    render();
    return true;
}

void InteractivePlot::axisMenu(QCPAxis* axis, const QPoint& globalPosition)
{
    const auto ref = refOf(axis);
    if (!ref)
        return;
    const QStringList choices = displayUnitChoices(axisUnit(*ref));
    if (choices.isEmpty())
        return;
    QMenu menu(this);
    menu.setObjectName(QStringLiteral("axisUnitMenu"));
    for (const QString& unit : choices) {
        QAction* action = menu.addAction(unit);
        action->setCheckable(true);
        action->setChecked(unit == axisUnit(*ref));
    }
    if (QAction* chosen = menu.exec(globalPosition))
        QTimer::singleShot(0, this, [this, axis = *ref, unit = chosen->text()] { setAxisUnit(axis, unit); });
}

void InteractivePlot::setCursorsEnabled(bool enabled)
{
    if (m_cursorButton->isChecked() != enabled)
        m_cursorButton->setChecked(enabled); // comes back here through toggled
    m_readout->setVisible(enabled);
    if (!enabled) {
        m_cursors[0].reset();
        m_cursors[1].reset();
    }
    m_plot->setInteraction(QCP::iRangeDrag, !enabled); // a click places a cursor, not a drag
    drawCursors();
    m_plot->replot();
    updateReadout();
}

void InteractivePlot::pressed(QMouseEvent* event)
{
    if (!m_cursorButton->isChecked() || event->button() != Qt::LeftButton)
        return;
    QCPAxisRect* rect = m_plot->axisRectAt(event->position());
    const int panel = panelOf(rect);
    if (panel < 0)
        return;
    const double x = rect->axis(QCPAxis::atBottom)->pixelToCoord(event->position().x());
    setCursor(event->modifiers() & Qt::ShiftModifier ? 1 : 0, panel, x);
}

void InteractivePlot::setCursor(int which, int panel, double x)
{
    if (which < 0 || which > 1 || panel < 0 || panel >= static_cast<int>(m_shown.panels.size()))
        return;
    if (!m_cursorButton->isChecked())
        setCursorsEnabled(true);
    m_cursors[which] = Cursor { panel, x };
    drawCursors();
    m_plot->replot();
    updateReadout();
}

void InteractivePlot::drawCursors()
{
    m_plot->clearItems();
    const auto rects = m_plot->axisRects();
    const QColor colours[2] = { QColor(0xd6, 0x27, 0x28), QColor(0x2c, 0xa0, 0x2c) };
    for (int c = 0; c < 2; ++c) {
        if (!m_cursors[c])
            continue;
        const QString xLabel = m_shown.panels[static_cast<std::size_t>(m_cursors[c]->panel)].x.label();
        for (qsizetype k = 0; k < rects.size() && k < static_cast<qsizetype>(m_shown.panels.size()); ++k) {
            if (m_shown.panels[static_cast<std::size_t>(k)].x.label() != xLabel)
                continue;
            auto* line = new QCPItemStraightLine(m_plot); // owned by the plot
            line->setClipAxisRect(rects[k]);
            line->point1->setAxes(rects[k]->axis(QCPAxis::atBottom), rects[k]->axis(QCPAxis::atLeft));
            line->point2->setAxes(rects[k]->axis(QCPAxis::atBottom), rects[k]->axis(QCPAxis::atLeft));
            line->point1->setCoords(m_cursors[c]->x, 0.0);
            line->point2->setCoords(m_cursors[c]->x, 1.0);
            line->setPen(QPen(colours[c], 1.0, Qt::DashDotLine));
        }
    }
}

QString InteractivePlot::readout() const
{
    if (!m_cursors[0] && !m_cursors[1])
        return m_cursorButton->isChecked() ? tr("Click a panel for cursor A, Shift+click for cursor B")
                                           : QString();
    QStringList lines;
    struct Reading {
        QString name, unit;
        double value;
    };
    std::vector<Reading> readings[2];
    for (int c = 0; c < 2; ++c) {
        if (!m_cursors[c])
            continue;
        const auto& home = m_shown.panels[static_cast<std::size_t>(m_cursors[c]->panel)];
        QStringList parts { QStringLiteral("%1  %2 = %3")
                                .arg(c == 0 ? QStringLiteral("A") : QStringLiteral("B"), home.x.quantity,
                                    withUnit(m_cursors[c]->x, home.x.unit)) };
        for (const auto& panel : m_shown.panels) {
            if (panel.x.label() != home.x.label())
                continue;
            for (const auto& series : panel.series) {
                if (!readable(series) || series.name.isEmpty())
                    continue;
                const double v = valueAt(series, m_cursors[c]->x);
                readings[c].push_back({ series.name, panel.y.unit, v });
                parts << QStringLiteral("%1 = %2").arg(series.name, withUnit(v, panel.y.unit));
            }
        }
        lines << parts.join(QStringLiteral("   "));
    }
    if (m_cursors[0] && m_cursors[1] && readings[0].size() == readings[1].size()) {
        const auto& home = m_shown.panels[static_cast<std::size_t>(m_cursors[0]->panel)];
        QStringList parts { QStringLiteral("B-A  d%1 = %2")
                                .arg(home.x.quantity,
                                    withUnit(m_cursors[1]->x - m_cursors[0]->x, home.x.unit)) };
        for (std::size_t i = 0; i < readings[0].size(); ++i)
            parts << QStringLiteral("d%1 = %2")
                         .arg(readings[0][i].name,
                             withUnit(readings[1][i].value - readings[0][i].value, readings[0][i].unit));
        lines << parts.join(QStringLiteral("   "));
    }
    return lines.join(QLatin1Char('\n'));
}

void InteractivePlot::updateReadout()
{
    m_readout->setText(readout());
}

void InteractivePlot::fit()
{
    m_userView = false;
    if (m_result)
        render();
}

Diagnostics InteractivePlot::exportTo(const QString& path) const
{
    Diagnostics errors;
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (!m_result) {
        errors.error(path, QStringLiteral("nothing to export: no result is shown"));
        return errors;
    }
    if (suffix == QLatin1String("csv")) {
        QFile file(path);
        if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate)
            || file.write(io::resultCsv(*m_result)) < 0)
            errors.error(path, QStringLiteral("cannot write the file: %1").arg(file.errorString()));
        return errors;
    }
    const auto format = plotFormatFromName(suffix);
    if (!format) {
        errors.error(path, QStringLiteral("unknown format '%1' (png, svg, pdf or csv)").arg(suffix));
        return errors;
    }
    const int w = m_plot->width(), h = m_plot->height();
    bool ok = false;
    switch (*format) {
    case PlotFormat::Png:
        ok = m_plot->savePng(path, w, h, 1.0, -1, 96);
        break;
    case PlotFormat::Pdf:
        ok = m_plot->savePdf(path, w, h, QCP::epNoCosmetic, QStringLiteral("Paynter"), m_shown.title);
        break;
    case PlotFormat::Svg: {
        QSvgGenerator generator;
        generator.setFileName(path);
        generator.setSize(QSize(w, h));
        generator.setViewBox(QRect(0, 0, w, h));
        generator.setTitle(m_shown.title);
        QCPPainter painter;
        if (painter.begin(&generator)) {
            m_plot->toPainter(&painter, w, h);
            ok = painter.end();
        }
        break;
    }
    }
    if (!ok)
        errors.error(path, QStringLiteral("cannot write the %1 file").arg(suffix));
    return errors;
}

void InteractivePlot::chooseExport()
{
    if (!m_result)
        return;
    const QString path
        = QFileDialog::getSaveFileName(this, tr("Export plot"), m_result->experiment + QStringLiteral(".png"),
            tr("PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf);;Data as CSV (*.csv)"));
    if (path.isEmpty())
        return;
    const Diagnostics problems = exportTo(path);
    if (problems.hasErrors())
        m_readout->setText(problems.toString());
}

void InteractivePlot::copyToClipboard() const
{
    auto data = std::make_unique<QMimeData>();
    data->setImageData(m_plot->toPixmap().toImage());
    if (m_result)
        data->setText(QString::fromUtf8(io::resultCsv(*m_result)));
    QApplication::clipboard()->setMimeData(data.release()); // the clipboard owns it
}

} // namespace paynter::widgets
