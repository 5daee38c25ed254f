#include "widgets/plots/measured_overlay.h"

#include "core/io/measured_data.h"
#include "core/units/unit.h"
#include "widgets/plots/qcustomplot_include.h"

#include <QFileInfo>
#include <QRegularExpression>

namespace paynter::widgets {

namespace {

    // The unit in brackets of header cell `column` ("x [um]" -> "um"); empty when none.
    QString headerUnit(const QString& header, int column)
    {
        const QStringList cells = header.split(QLatin1Char(','));
        if (column >= cells.size())
            return {};
        static const QRegularExpression bracket(QStringLiteral(R"(\[([^\]]*)\])"));
        const auto match = bracket.match(cells[column]);
        return match.hasMatch() ? match.captured(1).trimmed() : QString();
    }

} // namespace

Result<MeasuredOverlay> loadMeasuredOverlay(const QString& path, const QString& fallbackUnit)
{
    auto data = io::loadMeasuredData(path);
    if (!data)
        return Result<MeasuredOverlay>(data.errors());
    MeasuredOverlay overlay;
    overlay.label = QStringLiteral("measured (%1)").arg(QFileInfo(path).fileName());
    overlay.timeUnit = headerUnit(data->header, 0);
    if (overlay.timeUnit.isEmpty())
        overlay.timeUnit = QStringLiteral("s");
    overlay.valueUnit = headerUnit(data->header, 1);
    if (overlay.valueUnit.isEmpty())
        overlay.valueUnit = fallbackUnit;
    for (const QString& unit : { overlay.timeUnit, overlay.valueUnit })
        if (!unit.isEmpty())
            if (auto parsed = units::parse(unit); !parsed)
                return Result<MeasuredOverlay>::failure(
                    path, QStringLiteral("header unit '%1': %2").arg(unit, parsed.errorText()));
    if (units::parse(overlay.timeUnit)->dimension != units::parse(QStringLiteral("s"))->dimension)
        return Result<MeasuredOverlay>::failure(path,
            QStringLiteral("the first column must be time, its unit '%1' is not one").arg(overlay.timeUnit));
    overlay.time = std::move(data->time);
    overlay.value = std::move(data->value);
    return overlay;
}

QStringList drawMeasured(
    QCustomPlot& plot, const analysis::PlotSpec& shown, const std::vector<MeasuredOverlay>& measured)
{
    QStringList unplaced;
    const auto rects = plot.axisRects();
    const auto unitOf
        = [](const QString& text) { return units::parse(text.isEmpty() ? QStringLiteral("1") : text); };
    for (const MeasuredOverlay& overlay : measured) {
        const auto time = unitOf(overlay.timeUnit);
        const auto value = unitOf(overlay.valueUnit);
        bool placed = false;
        for (std::size_t k = 0;
             k < shown.panels.size() && k < static_cast<std::size_t>(rects.size()) && !placed; ++k) {
            const analysis::PlotPanel& panel = shown.panels[k];
            const auto x = unitOf(panel.x.unit);
            const auto y = unitOf(panel.y.unit);
            if (panel.x.quantity != QLatin1String("time") || !x || !y || !time || !value
                || x->dimension != time->dimension || y->dimension != value->dimension)
                continue;
            QVector<double> xs, ys;
            for (std::size_t i = 0; i < overlay.time.size(); ++i) {
                xs << overlay.time[i] * time->scale / x->scale;
                ys << overlay.value[i] * value->scale / y->scale;
            }
            QCPAxisRect* rect = rects[static_cast<qsizetype>(k)];
            QCPGraph* graph = plot.addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
            graph->setName(overlay.label);
            graph->setLineStyle(QCPGraph::lsNone);
            graph->setScatterStyle(
                QCPScatterStyle(QCPScatterStyle::ssCircle, QColor(20, 20, 20), Qt::white, 5));
            graph->setData(xs, ys, true);
            graph->setProperty("measured", true);
            placed = true;
        }
        if (!placed)
            unplaced << overlay.label;
    }
    return unplaced;
}

} // namespace paynter::widgets
