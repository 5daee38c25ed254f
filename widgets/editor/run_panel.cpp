#include "widgets/editor/run_panel.h"

#include "widgets/editor/metrics_table.h"
#include "widgets/plots/display_units.h"
#include "widgets/plots/interactive_plot.h"
#include "widgets/plots/qcustomplot_include.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QProgressBar>
#include <QSplitter>
#include <QTableWidget>
#include <QToolButton>
#include <QVBoxLayout>

#include <cmath>

namespace paynter::widgets {

namespace {

    constexpr std::size_t kKeptRuns = 3; // unpinned earlier runs shown per experiment

    QString duration(double seconds)
    {
        if (!std::isfinite(seconds))
            return QStringLiteral("?");
        if (seconds < 60.0)
            return QStringLiteral("%1 s").arg(std::max(0.0, seconds), 0, 'f', seconds < 10.0 ? 1 : 0);
        const int s = static_cast<int>(std::round(seconds));
        return QStringLiteral("%1 min %2 s").arg(s / 60).arg(s % 60, 2, 10, QLatin1Char('0'));
    }

    // "k = 400 (now 100)" for every parameter whose expression differs.
    QString differences(const QMap<QString, QString>& then, const QMap<QString, QString>& now)
    {
        QStringList parts;
        QStringList names = then.keys() + now.keys();
        names.removeDuplicates();
        names.sort();
        for (const QString& name : names) {
            const QString a = then.value(name, QStringLiteral("-"));
            const QString b = now.value(name, QStringLiteral("-"));
            if (a != b)
                parts << QStringLiteral("%1 = %2 (now %3)").arg(name, a, b);
        }
        return parts.isEmpty() ? QObject::tr("same parameters") : parts.join(QStringLiteral(", "));
    }

} // namespace

RunPanel::RunPanel(QWidget* parent)
    : QWidget(parent)
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    auto* progressRow = new QHBoxLayout;
    progressRow->setContentsMargins(4, 2, 4, 0);
    m_progress = new QProgressBar(this);
    m_progress->setObjectName(QStringLiteral("runProgress"));
    m_progress->setRange(0, 1000);
    m_progress->setValue(0);
    m_progress->setTextVisible(false);
    m_progress->setMaximumHeight(14);
    m_progressText = new QLabel(tr("No run yet"), this);
    m_progressText->setObjectName(QStringLiteral("runProgressText"));
    progressRow->addWidget(m_progress, 1);
    progressRow->addWidget(m_progressText, 2);
    layout->addLayout(progressRow);

    auto* split = new QSplitter(Qt::Horizontal, this);
    m_plot = new InteractivePlot(split);
    auto* side = new QWidget(split);
    auto* sideLayout = new QVBoxLayout(side);
    sideLayout->setContentsMargins(2, 0, 2, 0);
    m_metrics = new MetricsTable(side);
    m_metrics->setObjectName(QStringLiteral("metrics"));
    sideLayout->addWidget(m_metrics, 3);
    auto* compareRow = new QHBoxLayout;
    compareRow->addWidget(new QLabel(tr("Earlier runs (check to pin)"), side), 1);
    auto* clearButton = new QToolButton(side);
    clearButton->setText(tr("Clear"));
    clearButton->setObjectName(QStringLiteral("clearRuns"));
    clearButton->setToolTip(tr("Forget the earlier runs that are not pinned"));
    compareRow->addWidget(clearButton);
    sideLayout->addLayout(compareRow);
    m_runs = new QListWidget(side);
    m_runs->setObjectName(QStringLiteral("earlierRuns"));
    m_runs->setWordWrap(true);
    sideLayout->addWidget(m_runs, 2);
    split->addWidget(m_plot);
    split->addWidget(side);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 1);
    layout->addWidget(split, 1);

    connect(clearButton, &QToolButton::clicked, this, [this] {
        auto& runs = m_history[m_experiment];
        // The current run (the last one) stays: it is what the plot shows.
        std::deque<Run> kept;
        for (std::size_t i = 0; i < runs.size(); ++i)
            if (runs[i].pinned || (!m_running && i + 1 == runs.size()))
                kept.push_back(runs[i]);
        runs = std::move(kept);
        showComparison();
    });
    connect(m_runs, &QListWidget::itemChanged, this, [this](QListWidgetItem* item) {
        const int number = item->data(Qt::UserRole).toInt();
        for (Run& run : m_history[m_experiment])
            if (run.number == number)
                run.pinned = item->checkState() == Qt::Checked;
    });
}

QCustomPlot* RunPanel::plot() const
{
    return m_plot->plot();
}

QMap<QString, QString> RunPanel::runParameters(const Project& project, const QString& experiment)
{
    QMap<QString, QString> parameters;
    for (const auto& p : project.parameters)
        parameters.insert(p.name, p.expression);
    for (const auto& [id, element] : project.graph.elements)
        for (auto it = element.parameters.begin(); it != element.parameters.end(); ++it)
            parameters.insert(element.name + QLatin1Char('.') + it.key(), it.value());
    if (const Experiment* e = project.experiment(experiment))
        for (auto it = e->parameters.begin(); it != e->parameters.end(); ++it)
            parameters.insert(it.key(), it.value());
    return parameters;
}

void RunPanel::runStarted(const QString& experiment, QMap<QString, QString> parameters)
{
    m_experiment = experiment;
    m_parameters = std::move(parameters);
    m_seenVersion = 0;
    m_lastProgress = RunProgress {};
    m_running = true;
    m_progress->setValue(0);
    m_progressText->setText(tr("%1: starting...").arg(experiment));
    m_metrics->setRowCount(0);
    showComparison(); // the earlier runs of this experiment under the live curve
}

int RunPanel::showLive(const LiveResult& live)
{
    const std::uint64_t version = live.version();
    const bool study = live.isStudy();
    showProgress(live.progress(), study);
    if (version == m_seenVersion)
        return -1;
    m_seenVersion = version;
    const ExperimentResult partial = live.snapshot();
    if (partial.independent.empty())
        return 0;
    m_plot->showResult(partial, true);
    if (study)
        showMetrics(partial);
    return static_cast<int>(partial.independent.size());
}

void RunPanel::showProgress(const RunProgress& p, bool study)
{
    m_lastProgress = p;
    m_progress->setValue(static_cast<int>(std::round(1000.0 * p.fraction)));
    QString what;
    if (study && p.total > 0 && p.totalIsLimit) // a fit: it may stop long before its limit
        what = tr("%1 of at most %2 %3").arg(p.finished).arg(p.total).arg(p.counted);
    else if (study && p.total > 0)
        what = tr("%1 of %2 %3, %4 %")
                   .arg(p.finished)
                   .arg(p.total)
                   .arg(p.counted)
                   .arg(std::round(100.0 * p.fraction));
    else if (std::isfinite(p.simulatedTime))
        what = tr("t = %1 of %2 s, %3 %")
                   .arg(p.simulatedTime, 0, 'g', 4)
                   .arg(p.stop, 0, 'g', 4)
                   .arg(std::round(100.0 * p.fraction));
    else
        what = tr("running, %1 %").arg(std::round(100.0 * p.fraction));
    QString text = QStringLiteral("%1: %2").arg(m_experiment, what);
    if (p.fraction > 0.0 && p.fraction < 1.0 && std::isfinite(p.remainingSeconds))
        text += tr(", %1 left").arg(duration(p.remainingSeconds));
    text += tr(" (%1 elapsed)").arg(duration(p.elapsedSeconds));
    m_progressText->setText(text);
}

void RunPanel::showResult(const ExperimentResult& result)
{
    m_experiment = result.experiment;
    m_running = false;
    remember(result);
    m_plot->showResult(result);
    showMetrics(result);
    showComparison();
    if (wasStopped(result)) {
        const int finished = result.details.value(QStringLiteral("finished")).toInt(-1);
        const int total = result.details.value(QStringLiteral("total")).toInt(-1);
        if (finished >= 0 && m_lastProgress.totalIsLimit) // a fit: the estimate it reached
            m_progressText->setText(tr("%1 stopped after %2 of at most %3 %4: kept the estimate so far")
                                        .arg(result.experiment)
                                        .arg(finished)
                                        .arg(total)
                                        .arg(m_lastProgress.counted));
        else
            m_progressText->setText(finished >= 0
                    ? tr("%1 stopped: kept %2 of %3 points").arg(result.experiment).arg(finished).arg(total)
                    : tr("%1 stopped: kept %2 rows").arg(result.experiment).arg(result.independent.size()));
    } else {
        m_progress->setValue(m_progress->maximum());
        m_progressText->setText(tr("%1 done").arg(result.experiment));
    }
}

void RunPanel::showRerun(const ExperimentResult& result, QMap<QString, QString> parameters)
{
    m_parameters = std::move(parameters);
    showResult(result);
}

bool RunPanel::hasRunOf(const QString& experiment) const
{
    const auto runs = m_history.find(experiment);
    return runs != m_history.end() && !runs->second.empty();
}

void RunPanel::runFailed(const QString& experiment)
{
    m_running = false;
    m_progressText->setText(tr("%1 failed (see the messages)").arg(experiment));
}

void RunPanel::clear()
{
    m_plot->clear();
    m_metrics->setRowCount(0);
    m_runs->clear();
    m_history.clear();
    m_experiment.clear();
    m_running = false;
    m_progress->setValue(0);
    m_progressText->setText(tr("No run yet"));
}

int RunPanel::plottedPoints() const
{
    int points = 0;
    QCustomPlot* plot = m_plot->plot();
    for (int i = 0; i < plot->plottableCount(); ++i) {
        QCPAbstractPlottable* p = plot->plottable(i);
        if (p->property("overlay").toBool())
            continue;
        if (auto* graph = qobject_cast<QCPGraph*>(p))
            points = std::max(points, graph->dataCount());
        else if (auto* curve = qobject_cast<QCPCurve*>(p))
            points = std::max(points, curve->dataCount());
        else if (auto* bars = qobject_cast<QCPBars*>(p))
            points = std::max(points, bars->dataCount());
    }
    return points;
}

QTableWidget* RunPanel::metricsTable() const
{
    return m_metrics;
}

void RunPanel::showMetrics(const ExperimentResult& result)
{
    m_metrics->setRowCount(0);
    for (const Metric& metric : result.metrics) {
        const int row = m_metrics->rowCount();
        m_metrics->insertRow(row);
        m_metrics->setItem(row, 0, new QTableWidgetItem(metric.name)); // the table owns its items
        auto* cell = new QTableWidgetItem(formatMetric(metric));
        // The tooltip holds the SI value result files write.
        cell->setToolTip(std::isfinite(metric.value)
                ? QStringLiteral("%1 %2").arg(QString::number(metric.value, 'g', 12), metric.unit)
                : QString());
        cell->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        m_metrics->setItem(row, 1, cell);
    }
    m_metrics->fitColumns();
}

void RunPanel::remember(const ExperimentResult& result)
{
    auto& runs = m_history[result.experiment];
    runs.push_back({ ++m_runCount, result, m_parameters, false });
    // Earlier unpinned runs beyond the kept number go, oldest first.
    std::size_t unpinned = 0;
    for (const Run& run : runs)
        unpinned += !run.pinned;
    for (auto it = runs.begin(); it != runs.end() && unpinned > kKeptRuns + 1;) {
        if (!it->pinned) {
            it = runs.erase(it);
            --unpinned;
        } else {
            ++it;
        }
    }
}

void RunPanel::showComparison()
{
    const auto& runs = m_history[m_experiment];
    // While a run goes every remembered run is earlier; once it is done, the last is it.
    const std::size_t earlier = m_running || runs.empty() ? runs.size() : runs.size() - 1;
    std::vector<PlotOverlay> overlays;
    const QSignalBlocker quiet(m_runs);
    m_runs->clear();
    for (std::size_t i = 0; i < earlier; ++i) {
        const Run& run = runs[i];
        const QString label = tr("run %1").arg(run.number);
        overlays.push_back({ run.result, label });
        auto* item
            = new QListWidgetItem(QStringLiteral("%1%2: %3")
                                      .arg(label, wasStopped(run.result) ? tr(" (stopped)") : QString(),
                                          differences(run.parameters, m_parameters)),
                m_runs); // the list owns it
        item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
        item->setCheckState(run.pinned ? Qt::Checked : Qt::Unchecked);
        item->setData(Qt::UserRole, run.number);
    }
    m_plot->setOverlays(std::move(overlays));
}

} // namespace paynter::widgets
