// The window's parameter sliders: "Add slider" on a row of the parameter table or of the
// element's parameters (context menu, Ctrl+L) puts the parameter into the Sliders dock;
// dragging reruns the experiment selected in the tool bar on a worker thread with the
// parameter overridden (widgets/editor/live_rerun: a newer value cancels the stale run) and
// shows each newest result in the run panel, the run before it faint under it (a slow one,
// such as the load curve, grows there point by point); the time from the value change to the
// replot goes to the status bar and to sliderReplotted().
#include "widgets/editor/editor_window.h"

#include "widgets/editor/element_parameter_model.h"
#include "widgets/editor/experiment_runner.h"
#include "widgets/editor/live_rerun.h"
#include "widgets/editor/parameter_table_model.h"
#include "widgets/editor/run_panel.h"
#include "widgets/editor/slider_panel.h"

#include <QAction>
#include <QComboBox>
#include <QDockWidget>
#include <QFileInfo>
#include <QPlainTextEdit>
#include <QStatusBar>
#include <QTableView>
#include <QTimer>

namespace paynter::widgets {

namespace {

    // A run's parameters as the run panel lists them, with the sliders' document values it
    // does not know (an instance parameter at its definition's default), so that a live run
    // compares as "pzt_I.K_p = 60 (now 75)" rather than against nothing.
    QMap<QString, QString> withSliderValues(QMap<QString, QString> parameters, const SliderPanel& sliders)
    {
        const QMap<QString, QString> values = sliders.documentExpressions();
        for (auto it = values.begin(); it != values.end(); ++it)
            if (!parameters.contains(it.key()))
                parameters.insert(it.key(), it.value());
        return parameters;
    }

} // namespace

void EditorWindow::buildSliders(QDockWidget* besides)
{
    m_sliders = new SliderPanel(this);
    m_sliders->setObjectName(QStringLiteral("sliderPanel"));
    auto* dock = addDock(tr("Sliders"), QStringLiteral("sliders"), m_sliders, Qt::RightDockWidgetArea);
    tabifyDockWidget(besides, dock);
    connect(m_sliders, &SliderPanel::sliderAdded, dock, [dock] {
        dock->show();
        dock->raise();
    });

    connect(
        m_sliders, &SliderPanel::commitRefused, this, [this](const QString& parameter, const QString& why) {
            statusBar()->showMessage(tr("The slider for %1 changes nothing: %2").arg(parameter, why));
        });

    m_liveRerun = new LiveRerun(this);
    connect(
        m_sliders, &SliderPanel::liveValue, this, [this](const QString& parameter, const QString& valueText) {
            rerunWith({ { parameter, valueText } });
        });
    // Escape: the document's value again (the drag made no edit).
    connect(m_sliders, &SliderPanel::liveRestored, this, [this] { rerunWith({}); });
    connect(m_liveRerun, &LiveRerun::finished, this, &EditorWindow::showRerun);
    m_rerunTimer = new QTimer(this);
    m_rerunTimer->setInterval(200); // a run faster than this shows only its result
    connect(m_rerunTimer, &QTimer::timeout, this, &EditorWindow::showRerunProgress);

    // "Add slider" on both parameter tables, for the row under the cursor (or the current one).
    const auto addSliderAction = [this](QTableView* table, std::function<QString(int row)> parameterOfRow) {
        auto* action = new QAction(tr("Add slider"), table);
        action->setObjectName(QStringLiteral("addSlider"));
        action->setShortcut(Qt::CTRL | Qt::Key_L);
        action->setShortcutContext(Qt::WidgetWithChildrenShortcut);
        table->addAction(action);
        table->setContextMenuPolicy(Qt::ActionsContextMenu);
        connect(action, &QAction::triggered, this, [this, table, parameterOfRow] {
            const QModelIndex current = table->currentIndex();
            const QString parameter = current.isValid() ? parameterOfRow(current.row()) : QString();
            if (!m_document || parameter.isEmpty())
                return;
            QString why;
            if (m_sliders->hasSlider(parameter))
                statusBar()->showMessage(tr("%1 has a slider already").arg(parameter));
            else if (!m_sliders->numericValue(parameter, &why))
                statusBar()->showMessage(why);
            else if (m_sliders->addSlider(parameter))
                statusBar()->showMessage(tr("Slider for %1 added; drag it to rerun %2")
                                             .arg(parameter, m_experiments->currentText()));
        });
    };
    addSliderAction(m_table, [this](int row) { // a row of the filtered view; the project's table only
        return m_table->model() && !editedLevel()
            ? m_table->model()->index(row, ParameterTableModel::Name).data().toString()
            : QString();
    });
    addSliderAction(m_elementTable, [this](int row) {
        const Element* e = m_document && m_elementParameters
            ? m_document->project().graph.element(m_elementParameters->element())
            : nullptr;
        return e ? e->name + QLatin1Char('.')
                + m_elementParameters->index(row, ElementParameterModel::Parameter).data().toString()
                 : QString();
    });
}

void EditorWindow::rerunWith(const QMap<QString, QString>& overrides)
{
    if (!m_document)
        return;
    const QString experiment = m_experiments->currentText();
    if (experiment.isEmpty())
        return;
    if (m_runner->isRunning()) { // the slider's run is the one that counts now
        m_runAllQueue.clear();
        m_runner->cancel();
    }
    // With nothing of this experiment shown yet, the document's own run comes first, to be
    // drawn faint under the slider's.
    const bool baseline = !overrides.isEmpty() && !m_runPanel->hasRunOf(experiment);
    m_liveRerun->request(m_document->project(), experiment, overrides,
        QFileInfo(m_document->filePath()).absolutePath(), baseline);
    m_rerunExperiment = experiment;
    m_rerunOverrides = overrides;
    m_rerunProgressShown = false;
    m_rerunTimer->start();
}

void EditorWindow::showRerunProgress()
{
    const LiveResult* live = m_liveRerun->newestLive();
    if (!m_document || !m_liveRerun->isBusy() || !live) {
        m_rerunTimer->stop();
        return;
    }
    if (live->version() == 0)
        return; // its baseline, or its start, is not done yet
    if (!m_rerunProgressShown) { // the panel follows this run from now on, the shown one faint under it
        QMap<QString, QString> parameters
            = withSliderValues(RunPanel::runParameters(m_document->project(), m_rerunExperiment), *m_sliders);
        for (auto it = m_rerunOverrides.begin(); it != m_rerunOverrides.end(); ++it)
            parameters.insert(it.key(), it.value());
        m_runPanel->runStarted(m_rerunExperiment, std::move(parameters));
        m_rerunProgressShown = true;
    }
    if (const int rows = m_runPanel->showLive(*live); rows > 0)
        Q_EMIT livePlotUpdated(rows);
}

void EditorWindow::showRerun(const QString& experiment, const QMap<QString, QString>& overrides,
    const std::shared_ptr<const Result<ExperimentResult>>& result,
    const std::shared_ptr<const Result<ExperimentResult>>& baseline, const QElapsedTimer& sinceRequest)
{
    m_rerunTimer->stop();
    if (!m_document)
        return;
    const QString what = overrides.isEmpty()
        ? experiment
        : QStringLiteral("%1 (%2 = %3)").arg(experiment, overrides.firstKey(), overrides.first());
    if (!*result) {
        report(result->errors(), tr("%1 failed").arg(what));
        statusBar()->showMessage(tr("%1 failed (see the messages)").arg(what));
        m_runPanel->runFailed(experiment);
        return;
    }
    if (baseline && *baseline) // remembered first, so that it is the faint one
        m_runPanel->showRerun(baseline->value(),
            withSliderValues(RunPanel::runParameters(m_document->project(), experiment), *m_sliders));
    m_lastResult = result->value();
    QMap<QString, QString> parameters
        = withSliderValues(RunPanel::runParameters(m_document->project(), experiment), *m_sliders);
    for (auto it = overrides.begin(); it != overrides.end(); ++it)
        parameters.insert(it.key(), it.value());
    m_runPanel->showRerun(*m_lastResult, std::move(parameters));
    const double milliseconds = static_cast<double>(sinceRequest.nsecsElapsed()) / 1e6;
    QString message = tr("%1: replotted %2 ms after the change").arg(what).arg(milliseconds, 0, 'f', 1);
    // The slider overrides the experiment's own value while dragging, but the edit it makes on
    // release is the table's, which this experiment does not use: say so.
    if (const Experiment* e = m_document->project().experiment(experiment);
        e && !overrides.isEmpty() && e->parameters.contains(overrides.firstKey()))
        message += tr("; %1 sets %2 itself, so the edit on release does not change its runs")
                       .arg(experiment, overrides.firstKey());
    statusBar()->showMessage(message);
    Q_EMIT sliderReplotted(milliseconds);
}

} // namespace paynter::widgets
