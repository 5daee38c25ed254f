#include "widgets/editor/editor_window.h"

#include "core/analysis/plot_spec.h"
#include "core/experiment/compiled_model.h"
#include "widgets/editor/experiment_runner.h"
#include "widgets/editor/graph_scene.h"
#include "widgets/editor/graph_view.h"
#include "widgets/editor/parameter_table_model.h"
#include "widgets/plots/plot_builder.h"
#include "widgets/plots/qcustomplot_include.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QHeaderView>
#include <QMenuBar>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QSplitter>
#include <QStatusBar>
#include <QTableView>
#include <QToolBar>

namespace paynter::widgets {

EditorWindow::EditorWindow(QWidget* parent)
    : QMainWindow(parent)
    , m_runner(new ExperimentRunner(this))
{
    auto* splitter = new QSplitter(Qt::Vertical, this);
    m_view = new GraphView(splitter);
    m_plot = new QCustomPlot(splitter);
    splitter->addWidget(m_view);
    splitter->addWidget(m_plot);
    splitter->setSizes({ 420, 380 });
    setCentralWidget(splitter);

    m_table = new QTableView(this);
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->verticalHeader()->hide();
    auto* parametersDock = new QDockWidget(tr("Parameters"), this);
    parametersDock->setObjectName(QStringLiteral("parameters"));
    parametersDock->setWidget(m_table);
    addDockWidget(Qt::RightDockWidgetArea, parametersDock);

    m_messages = new QPlainTextEdit(this);
    m_messages->setReadOnly(true);
    auto* messagesDock = new QDockWidget(tr("Messages"), this);
    messagesDock->setObjectName(QStringLiteral("messages"));
    messagesDock->setWidget(m_messages);
    addDockWidget(Qt::BottomDockWidgetArea, messagesDock);
    resizeDocks({ parametersDock }, { 520 }, Qt::Horizontal);
    resizeDocks({ messagesDock }, { 140 }, Qt::Vertical);

    buildActions();
    connect(m_runner, &ExperimentRunner::finished, this,
        [this](const QString& experiment, const std::shared_ptr<const Result<ExperimentResult>>& result) {
            showResult(experiment, *result);
        });
    connect(&m_undoStack, &QUndoStack::cleanChanged, this, [this](bool clean) {
        if (clean && m_document)
            m_document->setModified(false);
    });
    resize(1400, 900);
    updateTitle();
}

EditorWindow::~EditorWindow()
{
    // Commands refer to the document, the scene and the table to both: they go first.
    m_undoStack.clear();
    m_view->setScene(nullptr);
    m_table->setModel(nullptr);
}

void EditorWindow::buildActions()
{
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(tr("&Open..."), QKeySequence::Open, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Open project"), {}, tr("Bond graph projects (*.bgproj)"));
        if (!path.isEmpty())
            openProject(path);
    });
    file->addAction(tr("&Save"), QKeySequence::Save, this, [this] {
        if (m_document && !m_document->filePath().isEmpty())
            saveProject(m_document->filePath());
    });
    file->addAction(tr("Save &As..."), QKeySequence::SaveAs, this, [this] {
        if (!m_document)
            return;
        const QString path = QFileDialog::getSaveFileName(this, tr("Save project"), m_document->filePath(), tr("Bond graph projects (*.bgproj)"));
        if (!path.isEmpty())
            saveProject(path);
    });
    file->addSeparator();
    file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = m_undoStack.createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = m_undoStack.createRedoAction(this, tr("&Redo"));
    redo->setShortcut(QKeySequence::Redo);
    edit->addAction(undo);
    edit->addAction(redo);

    QToolBar* tools = addToolBar(tr("Simulation"));
    tools->setObjectName(QStringLiteral("simulation"));
    tools->addAction(undo);
    tools->addAction(redo);
    tools->addSeparator();
    m_experiments = new QComboBox(tools);
    m_experiments->setMinimumContentsLength(24);
    m_experiments->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    tools->addWidget(m_experiments);
    m_runAction = tools->addAction(tr("Run"), this, [this] { runExperiment(); });
    m_runAction->setShortcut(Qt::Key_F5);
    m_cancelAction = tools->addAction(tr("Cancel"), m_runner, &ExperimentRunner::cancel);
    m_cancelAction->setEnabled(false);
    QMenu* simulation = menuBar()->addMenu(tr("&Simulation"));
    simulation->addAction(m_runAction);
    simulation->addAction(m_cancelAction);
}

bool EditorWindow::openProject(const QString& path)
{
    if (!maySwitchAway())
        return false;
    auto opened = Document::open(path);
    if (!opened) {
        report(opened.errors(), tr("Cannot open %1").arg(path));
        statusBar()->showMessage(tr("Cannot open %1").arg(QFileInfo(path).fileName()));
        return false;
    }
    m_undoStack.clear();
    m_view->setScene(nullptr);
    m_table->setModel(nullptr);
    m_parameters.reset();
    m_scene.reset();
    m_document = std::move(opened.value());
    m_lastResult.reset();
    m_plot->clearPlottables();
    m_plot->plotLayout()->clear();
    m_plot->replot();
    m_messages->clear();
    showDocument();
    return true;
}

void EditorWindow::showDocument()
{
    m_scene = std::make_unique<GraphScene>(*m_document, m_undoStack);
    m_view->setScene(m_scene.get());
    m_view->fitGraph();
    m_parameters = std::make_unique<ParameterTableModel>(*m_document, m_undoStack);
    m_table->setModel(m_parameters.get());
    m_table->resizeColumnsToContents();
    m_experiments->clear();
    for (const Experiment& e : m_document->project().experiments) {
        m_experiments->addItem(e.name);
        m_experiments->setItemData(m_experiments->count() - 1, e.description, Qt::ToolTipRole);
    }
    connect(m_document.get(), &Document::modifiedChanged, this, &EditorWindow::updateTitle);
    updateTitle();

    // What `paynter-cli check` would say about the main graph.
    const QString directory = QFileInfo(m_document->filePath()).absolutePath();
    auto model = CompiledModel::build(m_document->project(), {}, {}, directory);
    if (!model)
        report(model.errors(), tr("The main graph cannot be simulated"));
    else {
        Diagnostics notes = model->notes;
        notes.append(model->dimensions.problems);
        report(notes, tr("Opened %1").arg(QFileInfo(m_document->filePath()).fileName()));
    }
    statusBar()->showMessage(tr("%1 elements, %2 bonds, %3 experiments")
                                 .arg(m_document->project().graph.elements.size())
                                 .arg(m_document->project().graph.bonds.size())
                                 .arg(m_document->project().experiments.size()));
}

bool EditorWindow::saveProject(const QString& path)
{
    if (!m_document)
        return false;
    const Diagnostics problems = m_document->save(path);
    if (problems.hasErrors()) {
        report(problems, tr("Cannot save %1").arg(path));
        return false;
    }
    m_undoStack.setClean();
    statusBar()->showMessage(tr("Saved %1").arg(QFileInfo(path).fileName()));
    updateTitle();
    return true;
}

bool EditorWindow::runExperiment(const QString& name)
{
    if (!m_document)
        return false;
    const QString experiment = name.isEmpty() ? m_experiments->currentText() : name;
    const QString directory = QFileInfo(m_document->filePath()).absolutePath();
    if (experiment.isEmpty() || !m_runner->start(m_document->project(), experiment, directory))
        return false;
    m_runAction->setEnabled(false);
    m_cancelAction->setEnabled(true);
    statusBar()->showMessage(tr("Running %1...").arg(experiment));
    return true;
}

void EditorWindow::showResult(const QString& experiment, const Result<ExperimentResult>& result)
{
    m_runAction->setEnabled(true);
    m_cancelAction->setEnabled(false);
    if (!result) {
        report(result.errors(), tr("%1 failed").arg(experiment));
        statusBar()->showMessage(tr("%1 failed").arg(experiment));
        Q_EMIT runFinished(false);
        return;
    }
    m_lastResult = result.value();
    buildPlot(*m_plot, analysis::standardPlot(*m_lastResult));
    m_plot->replot();
    QStringList metrics;
    for (auto it = m_lastResult->metrics.begin(); it != m_lastResult->metrics.end(); ++it) {
        const QJsonObject m = it.value().toObject();
        metrics << QStringLiteral("  %1 = %2 %3").arg(it.key(), QString::number(m.value(QStringLiteral("value")).toDouble(), 'g', 8),
                       m.value(QStringLiteral("unit")).toString());
    }
    report(m_lastResult->notes, tr("%1: %2 steps (%3)").arg(experiment).arg(m_lastResult->statistics.steps).arg(m_lastResult->statistics.method));
    if (!metrics.isEmpty())
        m_messages->appendPlainText(metrics.join(QLatin1Char('\n')));
    statusBar()->showMessage(tr("%1 done").arg(experiment));
    Q_EMIT runFinished(true);
}

void EditorWindow::report(const Diagnostics& diagnostics, const QString& heading)
{
    m_messages->appendPlainText(heading);
    for (const Diagnostic& d : diagnostics)
        m_messages->appendPlainText(QStringLiteral("  ") + d.toString());
}

QString EditorWindow::messages() const
{
    return m_messages->toPlainText();
}

bool EditorWindow::maySwitchAway()
{
    if (!m_document || !m_document->isModified())
        return true;
    const auto answer = QMessageBox::question(this, tr("Unsaved changes"),
        tr("%1 has unsaved changes. Save them?").arg(QFileInfo(m_document->filePath()).fileName()),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Cancel)
        return false;
    if (answer == QMessageBox::Save)
        return !m_document->filePath().isEmpty() && saveProject(m_document->filePath());
    return true;
}

void EditorWindow::closeEvent(QCloseEvent* event)
{
    if (maySwitchAway()) {
        m_runner->cancel();
        event->accept();
    } else {
        event->ignore();
    }
}

void EditorWindow::updateTitle()
{
    const QString name = m_document ? QFileInfo(m_document->filePath()).fileName() : tr("no project");
    setWindowTitle(tr("%1[*] - Paynter").arg(name));
    setWindowModified(m_document && m_document->isModified());
}

} // namespace paynter::widgets
