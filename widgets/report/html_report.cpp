#include "widgets/report/html_report.h"

#include "core/analysis/plot_spec.h"
#include "core/experiment/compiled_model.h"
#include "core/model/document.h"
#include "core/units/unit.h"
#include "widgets/editor/graph_scene.h"
#include "widgets/plots/display_units.h"
#include "widgets/plots/plot_export.h"

#include <QBuffer>
#include <QFileInfo>
#include <QJsonObject>
#include <QPainter>
#include <QSvgGenerator>
#include <QUndoStack>

#include <cmath>

namespace paynter::widgets {

namespace {

    QString escaped(const QString& text)
    {
        return text.toHtmlEscaped();
    }

    QString reportNumber(double v)
    {
        return QString::number(v, 'g', 10);
    }

    // An SVG document as an element to embed: without the XML declaration before <svg.
    QString inlineSvg(const QByteArray& svg)
    {
        const qsizetype start = svg.indexOf("<svg");
        return start < 0 ? QString() : QString::fromUtf8(svg.mid(start));
    }

    QString table(const QStringList& headers, const std::vector<QStringList>& rows)
    {
        QString html = QStringLiteral("<table>\n<tr>");
        for (const QString& h : headers)
            html += QStringLiteral("<th>%1</th>").arg(escaped(h));
        html += QStringLiteral("</tr>\n");
        for (const QStringList& row : rows) {
            html += QStringLiteral("<tr>");
            for (const QString& cell : row)
                html += QStringLiteral("<td>%1</td>").arg(escaped(cell));
            html += QStringLiteral("</tr>\n");
        }
        return html + QStringLiteral("</table>\n");
    }

    QString parameterTable(const CompiledModel& model, const ReportInput& input)
    {
        const auto& t = model.system.parameters;
        std::vector<QStringList> rows;
        for (const params::Parameter& p : input.project.parameters) {
            const int i = t.indexOf(p.name);
            const QString override = input.experiment.parameters.value(p.name);
            const auto si = i >= 0 && std::size_t(i) < model.dimensions.parameters.size()
                    && model.dimensions.parameters[std::size_t(i)]
                ? units::format(*model.dimensions.parameters[std::size_t(i)])
                : QString();
            rows.push_back({ p.name,
                override.isEmpty() ? p.expression
                                   : QStringLiteral("%1 (experiment; file: %2)").arg(override, p.expression),
                p.unit,
                i >= 0 ? reportNumber(t.value(i))
                        + (si.isEmpty() || si == QLatin1String("1") ? QString() : QLatin1Char(' ') + si)
                       : QString(),
                p.description });
        }
        return table({ QStringLiteral("Parameter"), QStringLiteral("Expression"), QStringLiteral("Unit"),
                         QStringLiteral("SI value"), QStringLiteral("Description") },
            rows);
    }

    // Each metric as the run panel shows it (in its output's display unit), and in SI as the
    // result files keep it; "-" where it has no number.
    QString metricTable(const ExperimentResult& result)
    {
        std::vector<QStringList> rows;
        for (const Metric& m : result.metrics)
            rows.push_back({ m.name, formatMetric(m, 6),
                std::isfinite(m.value) ? QStringLiteral("%1 %2").arg(reportNumber(m.value), m.unit).trimmed()
                                       : QStringLiteral("-") });
        return rows.empty()
            ? QStringLiteral("<p>No metrics.</p>\n")
            : table({ QStringLiteral("Metric"), QStringLiteral("Value"), QStringLiteral("SI value") }, rows);
    }

    QString solverTable(const Experiment& e, const ExperimentResult& r)
    {
        const auto& s = e.solver;
        const auto& st = r.statistics;
        std::vector<QStringList> rows {
            { QStringLiteral("kind"), e.kind },
            { QStringLiteral("start, stop, output interval"),
                QStringLiteral("%1 s, %2 s, %3 s")
                    .arg(reportNumber(e.start), reportNumber(e.stop), reportNumber(e.outputInterval)) },
            { QStringLiteral("method"), methodName(s.method) },
            { QStringLiteral("relTol, absTol"),
                QStringLiteral("%1, %2").arg(reportNumber(s.relTol), reportNumber(s.absTol)) },
            { QStringLiteral("maxStep"),
                s.maxStep > 0 ? reportNumber(s.maxStep) + QStringLiteral(" s") : QStringLiteral("no limit") },
        };
        if (!st.method.isEmpty())
            rows.push_back({ QStringLiteral("integrator, linear solver"),
                QStringLiteral("%1, %2").arg(st.method, st.linearSolver) });
        if (st.steps > 0)
            rows.push_back({ QStringLiteral("steps, right-hand sides, Jacobians"),
                QStringLiteral("%1, %2, %3")
                    .arg(st.steps)
                    .arg(st.rhsEvaluations)
                    .arg(st.jacobianEvaluations) });
        return table({ QStringLiteral("Setting"), QStringLiteral("Value") }, rows);
    }

    const char* kStyle
        = "body{font-family:sans-serif;max-width:1000px;margin:2em auto;color:#222}"
          "table{border-collapse:collapse;margin:0.5em 0}th,td{border:1px solid #bbb;padding:2px "
          "8px;text-align:left}"
          "th{background:#eee}svg{max-width:100%;height:auto}.warning{color:#8a5a00}.error{color:#a00}";

} // namespace

QByteArray diagramSvg(const Project& project)
{
    Document document(project);
    QUndoStack stack;
    GraphScene scene(document, stack);
    scene.clearSelection();
    const QRectF source = scene.itemsBoundingRect().adjusted(-20, -20, 20, 20);
    QBuffer buffer;
    buffer.open(QIODevice::WriteOnly);
    QSvgGenerator generator;
    generator.setOutputDevice(&buffer);
    generator.setSize(source.size().toSize());
    generator.setViewBox(QRectF(QPointF(0, 0), source.size()));
    generator.setTitle(project.name);
    generator.setDescription(QStringLiteral("Paynter bond graph"));
    QPainter painter;
    if (painter.begin(&generator)) {
        scene.render(&painter, QRectF(QPointF(0, 0), source.size()), source);
        painter.end();
    }
    return buffer.data();
}

Result<QByteArray> htmlReport(const ReportInput& input)
{
    const QString directory = QFileInfo(input.projectPath).absolutePath();
    auto model
        = CompiledModel::build(input.project, input.experiment.parameters, input.experiment.model, directory);
    if (!model)
        return model.errors();

    QString plot;
    const analysis::PlotSpec spec = analysis::standardPlot(input.result);
    if (!spec.panels.empty()) {
        auto svg = plotSvg(spec);
        if (!svg)
            return svg.errors();
        plot = inlineSvg(*svg);
    }

    Diagnostics messages = model->notes;
    messages.append(model->dimensions.problems);
    messages.append(input.result.notes);

    QString html;
    html += QStringLiteral("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<!DOCTYPE html>\n<html "
                           "xmlns=\"http://www.w3.org/1999/xhtml\">\n<head>\n");
    html += QStringLiteral("<meta charset=\"UTF-8\"/>\n<meta name=\"generator\" content=\"%1\"/>\n")
                .arg(escaped(input.generator));
    html += QStringLiteral("<title>%1: %2</title>\n")
                .arg(escaped(input.project.name), escaped(input.experiment.name));
    html += QStringLiteral("<style>%1</style>\n</head>\n<body>\n").arg(QString::fromLatin1(kStyle));
    html += QStringLiteral("<h1>%1</h1>\n")
                .arg(escaped(input.project.name.isEmpty() ? QFileInfo(input.projectPath).fileName()
                                                          : input.project.name));
    if (!input.project.description.isEmpty())
        html += QStringLiteral("<p>%1</p>\n").arg(escaped(input.project.description));
    html += QStringLiteral("<p>Project <code>%1</code>; experiment <b>%2</b>%3. Made by %4.</p>\n")
                .arg(escaped(input.projectPath), escaped(input.experiment.name),
                    input.experiment.description.isEmpty()
                        ? QString()
                        : QStringLiteral(": ") + escaped(input.experiment.description),
                    escaped(input.generator));
    html += QStringLiteral("<h2>Bond graph</h2>\n<div class=\"diagram\">\n%1\n</div>\n")
                .arg(inlineSvg(diagramSvg(input.project)));
    html += QStringLiteral("<h2>Results</h2>\n");
    html += plot.isEmpty() ? QStringLiteral("<p>This experiment has no plot.</p>\n")
                           : QStringLiteral("<div class=\"plot\">\n%1\n</div>\n").arg(plot);
    html += QStringLiteral("<h2>Metrics</h2>\n") + metricTable(input.result);
    html += QStringLiteral("<h2>Parameters</h2>\n") + parameterTable(*model, input);
    html += QStringLiteral("<h2>Solver</h2>\n") + solverTable(input.experiment, input.result);
    html += QStringLiteral("<h2>Messages</h2>\n");
    if (messages.empty()) {
        html += QStringLiteral("<p>None.</p>\n");
    } else {
        html += QStringLiteral("<ul>\n");
        for (const Diagnostic& d : messages)
            html += QStringLiteral("<li class=\"%1\">%2</li>\n")
                        .arg(d.severity == Severity::Error ? QStringLiteral("error")
                                                           : QStringLiteral("warning"),
                            escaped(d.toString()));
        html += QStringLiteral("</ul>\n");
    }
    html += QStringLiteral("</body>\n</html>\n");
    return html.toUtf8();
}

} // namespace paynter::widgets
