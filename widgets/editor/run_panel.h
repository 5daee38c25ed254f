#pragma once
// The window's results: a progress bar with the time left while a run goes, the result's
// interactive plot (widgets/plots/interactive_plot) that grows as the run computes, the
// metrics in display units beside it, and the last runs of the experiment as faint
// overlays, each listed with the parameter values in which it differs from the current
// run; a run can be pinned (kept however many runs follow) and the list cleared.
#include "core/experiment/live_result.h"

#include <QMap>
#include <QWidget>

#include <deque>
#include <map>

class QCustomPlot;
class QLabel;
class QListWidget;
class QProgressBar;
class QTableWidget;
class QToolButton;

namespace paynter::widgets {

class MetricsTable;

class InteractivePlot;

class RunPanel : public QWidget {
    Q_OBJECT

public:
    explicit RunPanel(QWidget* parent = nullptr);

    // The parameter expressions a run of `experiment` uses (the table's, each element's
    // "ELEMENT.PARAM", then the experiment's own overrides), for telling runs apart.
    static QMap<QString, QString> runParameters(const Project& project, const QString& experiment);

    void runStarted(const QString& experiment, QMap<QString, QString> parameters);
    // Shows what the live view holds if it changed; returns the rows (points) it holds,
    // or -1 when nothing new arrived.
    int showLive(const LiveResult& live);
    // A finished or stopped (wasStopped) run: plot, metrics, and it joins the comparison.
    void showResult(const ExperimentResult& result);
    // A rerun made for a parameter slider, with the parameters it ran with: shown as a
    // finished run, the one before it faint under it.
    void showRerun(const ExperimentResult& result, QMap<QString, QString> parameters);
    bool hasRunOf(const QString& experiment) const; // finished or stopped, remembered
    void runFailed(const QString& experiment);
    void clear();

    InteractivePlot* plotView() const { return m_plot; }
    QCustomPlot* plot() const;
    QProgressBar* progressBar() const { return m_progress; }
    QLabel* progressLabel() const { return m_progressText; }
    QTableWidget* metricsTable() const;
    QListWidget* runsList() const { return m_runs; }
    // Data points of the current result drawn in the plot (overlays left out).
    int plottedPoints() const;

private:
    struct Run {
        int number = 0;
        ExperimentResult result;
        QMap<QString, QString> parameters;
        bool pinned = false;
    };
    void showMetrics(const ExperimentResult& result);
    void showProgress(const RunProgress& progress, bool study);
    void remember(const ExperimentResult& result);
    void showComparison();

    InteractivePlot* m_plot = nullptr;
    QProgressBar* m_progress = nullptr;
    QLabel* m_progressText = nullptr;
    MetricsTable* m_metrics = nullptr;
    QListWidget* m_runs = nullptr;
    QString m_experiment;
    QMap<QString, QString> m_parameters; // of the run going or shown last
    std::uint64_t m_seenVersion = 0;
    RunProgress m_lastProgress; // of the run going (or the last one): what it counts
    std::map<QString, std::deque<Run>> m_history; // per experiment, oldest first
    int m_runCount = 0;
    bool m_running = false;
};

} // namespace paynter::widgets
