#include "widgets/editor/editor_window.h"

#include "core/analysis/plot_spec.h"
#include "core/experiment/compiled_model.h"
#include "core/experiment/live_result.h"
#include "core/io/bgt_import.h"
#include "core/io/project_format.h"
#include "core/kinds/run_experiment.h"
#include "core/model/auto_layout.h"
#include "core/model/element_kind.h"
#include "core/model/rename.h"
#include "widgets/editor/edit_commands.h"
#include "widgets/editor/element_inspector.h"
#include "widgets/editor/element_item.h"
#include "widgets/editor/element_parameter_model.h"
#include "widgets/editor/experiment_runner.h"
#include "widgets/editor/experiments_panel.h"
#include "widgets/editor/graph_scene.h"
#include "widgets/editor/graph_view.h"
#include "widgets/editor/live_rerun.h"
#include "widgets/editor/messages_pane.h"
#include "widgets/editor/output_table_model.h"
#include "widgets/editor/palette.h"
#include "widgets/editor/parameter_filter_model.h"
#include "widgets/editor/parameter_table_model.h"
#include "widgets/editor/power_flow_panel.h"
#include "widgets/editor/run_panel.h"
#include "widgets/editor/slider_panel.h"
#include "widgets/plots/display_units.h"
#include "widgets/plots/interactive_plot.h"
#include "widgets/plots/plot_builder.h"
#include "widgets/plots/qcustomplot_include.h"
#include "widgets/report/html_report.h"

#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QCloseEvent>
#include <QComboBox>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QGuiApplication>
#include <QHeaderView>
#include <QInputDialog>
#include <QLineEdit>
#include <QLocale>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSaveFile>
#include <QSplitter>
#include <QStatusBar>
#include <QTableView>
#include <QTimer>
#include <QToolBar>
#include <QUndoView>
#include <QVBoxLayout>

#include <memory>

namespace paynter::widgets {

EditorWindow::EditorWindow(QWidget* parent)
    : QMainWindow(parent)
    , m_runner(new ExperimentRunner(this))
    , m_liveTimer(new QTimer(this))
{
    m_liveTimer->setInterval(200);
    connect(m_liveTimer, &QTimer::timeout, this, &EditorWindow::showLiveRows);
    m_autosaveTimer = new QTimer(this);
    connect(m_autosaveTimer, &QTimer::timeout, this, &EditorWindow::autosaveNow);
    setAutosaveInterval(30000);
    installDefaultPrompts();
    buildCanvasAndRunPanel();
    QDockWidget* parametersDock = buildParametersDock();
    QDockWidget* elementDock = buildElementDock();
    QDockWidget* paletteDock = buildPaletteDock();
    QDockWidget* equationsDock = buildEquationsDock();
    buildHistoryDock();
    buildPowerFlowDock(elementDock);
    buildExperimentsDock(parametersDock);
    buildOutputsDock(parametersDock);
    QDockWidget* messagesDock = buildMessagesDock(equationsDock);
    resizeDocks({ parametersDock, paletteDock }, { 480, 190 }, Qt::Horizontal);
    resizeDocks({ messagesDock }, { 140 }, Qt::Vertical);

    buildActions();
    connect(m_runner, &ExperimentRunner::finished, this,
        [this](const QString& experiment, const std::shared_ptr<const Result<ExperimentResult>>& result) {
            showResult(experiment, *result);
        });
    resize(1400, 900);
    updateTitle();
}

EditorWindow::~EditorWindow()
{
    closeDocument();
}

void EditorWindow::closeDocument()
{
    // Commands refer to the document, the views to the models and the models to the
    // document: they go in that order, and nothing the scene emits on its way out reaches us.
    m_runner->cancel(); // a run of the old project would report into the new one
    m_liveRerun->cancel();
    m_sliders->setDocument(nullptr, nullptr);
    // Clearing makes the stack clean; that must not count as "back to the saved state" and
    // discard the autosave of unsaved edits (a crash, or closing without saving).
    disconnect(m_cleanConnection);
    m_undoStack.clear();
    if (m_scene)
        m_scene->disconnect(this);
    if (m_document)
        m_document->disconnect(this);
    m_powerFlow->cancel();
    m_powerFlow->setScene(nullptr, {});
    m_experimentsPanel->setDocument(nullptr, nullptr);
    m_view->setScene(nullptr);
    m_levels.clear(); // the definitions opened from this project
    updateBreadcrumb();
    m_parameterFilter->setSourceModel(nullptr);
    m_outputTable->setModel(nullptr);
    m_outputs.reset();
    m_elementTable->setModel(nullptr);
    m_inspector->showElement(nullptr, nullptr, {}, true);
    m_elementParameters.reset();
    m_parameters.reset();
    m_scene.reset();
    m_document.reset();
}

void EditorWindow::buildActions()
{
    buildFileMenu(menuBar()->addMenu(tr("&File")));

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = m_undoStack.createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = m_undoStack.createRedoAction(this, tr("&Redo"));
    redo->setShortcut(QKeySequence::Redo);
    edit->addAction(undo);
    edit->addAction(redo);
    edit->addSeparator();
    QAction* bond = edit->addAction(tr("&Bond the two selected elements"), this, [this] { bondSelected(); });
    bond->setShortcut(Qt::CTRL | Qt::Key_B);
    QAction* remove = edit->addAction(tr("&Delete"), this, [this] { deleteSelection(); });
    remove->setShortcut(QKeySequence::Delete);
    buildClipboardActions(edit);
    buildAlignMenu(edit);
    buildSubmodelAction(edit);
    QAction* reverse = edit->addAction(tr("&Reverse the selected bond"), this, [this] {
        if (GraphScene* scene = shownScene())
            scene->reverseSelectedBonds();
    });
    reverse->setShortcut(Qt::CTRL | Qt::Key_R);
    reverse->setObjectName(QStringLiteral("reverseBond"));
    QAction* selectAll = edit->addAction(tr("Select &all"), this, [this] {
        if (GraphScene* scene = shownScene())
            for (QGraphicsItem* item : scene->items())
                if (item->flags() & QGraphicsItem::ItemIsSelectable)
                    item->setSelected(true);
    });
    selectAll->setShortcut(QKeySequence::SelectAll);
    buildInsertMenu();
    buildViewAndHelpMenus();

    QToolBar* tools = addToolBar(tr("Simulation"));
    tools->setObjectName(QStringLiteral("simulation"));
    // Icons only: the undo action's text names the edit and would move every button after it.
    tools->setToolButtonStyle(Qt::ToolButtonIconOnly);
    undo->setIcon(style()->standardIcon(QStyle::SP_ArrowBack));
    redo->setIcon(style()->standardIcon(QStyle::SP_ArrowForward));
    tools->addAction(undo);
    tools->addAction(redo);
    tools->addSeparator();
    m_experiments = new QComboBox(tools);
    m_experiments->setObjectName(QStringLiteral("experimentChoice"));
    m_experiments->setMinimumContentsLength(24);
    m_experiments->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    tools->addWidget(m_experiments);
    m_runAction = tools->addAction(
        style()->standardIcon(QStyle::SP_MediaPlay), tr("Run"), this, [this] { runExperiment(); });
    m_runAction->setShortcut(Qt::Key_F5);
    QAction* runAll = tools->addAction(tr("Run all"), this, [this] { runAllExperiments(); });
    runAll->setObjectName(QStringLiteral("runAll"));
    m_cancelAction = tools->addAction(style()->standardIcon(QStyle::SP_MediaStop), tr("Stop"), this, [this] {
        m_runAllQueue.clear();
        m_runner->cancel();
    });
    m_cancelAction->setShortcut(Qt::Key_Escape);
    m_cancelAction->setToolTip(tr("Stop the run and keep what it computed (Esc)"));
    m_cancelAction->setEnabled(false);
    m_runAction->setObjectName(QStringLiteral("run"));
    m_cancelAction->setObjectName(QStringLiteral("cancel"));
    QMenu* simulation = menuBar()->addMenu(tr("&Simulation"));
    simulation->addAction(m_runAction);
    simulation->addAction(runAll);
    simulation->addAction(m_cancelAction);
    QAction* power = simulation->addAction(tr("&Power flow of the selected transient"), this, [this] {
        if (m_document)
            m_powerFlow->compute(m_document->project(), m_experiments->currentText(),
                QFileInfo(m_document->filePath()).absolutePath());
    });
    power->setObjectName(QStringLiteral("powerFlow"));
}

bool EditorWindow::saveAs()
{
    if (!m_document)
        return false;
    const QString path
        = m_chooseSave(tr("Save project"), tr("Bond graph projects (*.bgproj)"), m_document->filePath());
    return !path.isEmpty() && saveProject(path);
}

bool EditorWindow::writeReport(const QString& path)
{
    const Experiment* experiment
        = m_document && m_lastResult ? m_document->project().experiment(m_lastResult->experiment) : nullptr;
    if (!experiment) {
        m_messages->appendPlainText(tr("Run an experiment first: the report shows its result"));
        return false;
    }
    auto html = htmlReport({ m_document->project(), m_document->filePath(), *experiment, *m_lastResult,
        tr("Paynter %1").arg(QCoreApplication::applicationVersion()) });
    if (!html) {
        report(html.errors(), tr("Cannot make the report"));
        return false;
    }
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(*html) < 0 || !file.commit()) {
        m_messages->appendPlainText(tr("%1: cannot write: %2").arg(path, file.errorString()));
        return false;
    }
    statusBar()->showMessage(tr("Report written to %1").arg(QFileInfo(path).fileName()));
    return true;
}

void EditorWindow::buildHelpMenu()
{
    QMenu* help = menuBar()->addMenu(tr("&Help"));
    QAction* about = help->addAction(
        tr("&About Paynter"), this, [this] { QMessageBox::about(this, tr("About Paynter"), aboutText()); });
    about->setObjectName(QStringLiteral("about"));
}

QString EditorWindow::aboutText()
{
    // main() sets the application version to the program's (PAYNTER_VERSION).
    return tr(
        "<h3>Paynter %1</h3><p>Bond graph editor and simulator.</p><p>Project file format version %2.</p>"
        "<p>Draw: drag a kind from the palette (or type its symbol on the canvas: C, 1, TF); drag from an "
        "element's edge to another element to bond them; drag from a block to an input for a signal.</p>")
        .arg(QCoreApplication::applicationVersion())
        .arg(io::kFormatVersion);
}

void EditorWindow::buildInsertMenu()
{
    QMenu* insert = menuBar()->addMenu(tr("&Insert"));
    QMenu* signalMenu = insert->addMenu(tr("&Signal blocks"));
    for (const QString& type : allTypeNames()) {
        const auto kind = kindFromTypeName(type);
        if (!kind || isSubmodelInstance(*kind))
            continue;
        QMenu* menu = isSignalBlock(*kind) ? signalMenu : insert;
        menu->addAction(QStringLiteral("%1  (%2)").arg(type, kindInfo(*kind).displayName), this,
            [this, type] { addElement(type, m_view->mapToScene(m_view->viewport()->rect().center())); });
    }
}

ElementId EditorWindow::addElement(const QString& typeName, QPointF position)
{
    // Into the graph shown, or, when that is a read-only definition, the project's own graph.
    if (!m_levels.empty() && m_levels.back()->definition.isEmpty())
        showLevel(0);
    GraphScene* scene = shownScene();
    return scene ? scene->addElement(typeName, position) : ElementId {};
}

bool EditorWindow::bondSelected()
{
    GraphScene* scene = shownScene();
    if (!scene)
        return false;
    const std::vector<ElementId>& selected = scene->selectedElements();
    if (selected.size() != 2) {
        m_messages->appendPlainText(
            tr("To bond, select two elements: power flows from the first to the second"));
        return false;
    }
    return scene->connectElements(selected[0], {}, selected[1], {});
}

void EditorWindow::buildClipboardActions(QMenu* edit)
{
    // The clipboard carries project JSON: another window pastes it, a text editor shows it.
    static constexpr char kFragmentMime[] = "application/x-paynter-project";
    const auto copy = [this] {
        const QByteArray json = shownScene() ? shownScene()->copySelection() : QByteArray();
        if (json.isEmpty()) {
            statusBar()->showMessage(tr("Select the elements to copy first"), 4000);
            return false;
        }
        auto mime = std::make_unique<QMimeData>();
        mime->setData(QString::fromLatin1(kFragmentMime), json);
        mime->setText(QString::fromUtf8(json));
        QGuiApplication::clipboard()->setMimeData(mime.release()); // the clipboard owns it
        return true;
    };
    const auto paste = [this] {
        const QMimeData* mime = QGuiApplication::clipboard()->mimeData();
        GraphScene* scene = shownScene();
        if (!scene || !mime)
            return;
        if (scene->paste(mime->hasFormat(QString::fromLatin1(kFragmentMime))
                    ? mime->data(QString::fromLatin1(kFragmentMime))
                    : mime->text().toUtf8()))
            showSelection();
    };
    QAction* cut = edit->addAction(tr("Cu&t"), this, [this, copy] {
        if (copy())
            deleteSelection();
    });
    cut->setShortcut(QKeySequence::Cut);
    cut->setObjectName(QStringLiteral("cut"));
    QAction* copyAction = edit->addAction(tr("&Copy"), this, copy);
    copyAction->setShortcut(QKeySequence::Copy);
    copyAction->setObjectName(QStringLiteral("copy"));
    QAction* pasteAction = edit->addAction(tr("&Paste"), this, paste);
    pasteAction->setShortcut(QKeySequence::Paste);
    pasteAction->setObjectName(QStringLiteral("paste"));
    QAction* duplicate = edit->addAction(tr("D&uplicate"), this, [this] {
        GraphScene* scene = shownScene();
        if (scene && !scene->selectedElements().empty() && scene->paste(scene->copySelection()))
            showSelection();
    });
    duplicate->setShortcut(Qt::CTRL | Qt::Key_D);
    duplicate->setObjectName(QStringLiteral("duplicate"));
}

void EditorWindow::showSelection()
{
    QRectF shown;
    const GraphScene* scene = shownScene();
    for (ElementId id : scene->selectedElements())
        if (const ElementItem* item = scene->itemFor(id))
            shown = shown.united(item->sceneBoundingRect());
    if (!shown.isEmpty())
        m_view->ensureVisible(shown);
}

bool EditorWindow::deleteSelection()
{
    GraphScene* scene = shownScene();
    return scene && scene->deleteSelection();
}

bool EditorWindow::addOutputOfSelection(const QString& quantity)
{
    if (!m_scene || m_scene->selectedElements().empty()) {
        m_messages->appendPlainText(tr("To add an output, select its element first"));
        return false;
    }
    const Element* e = m_document->project().graph.element(m_scene->selectedElements().back());
    if (!e)
        return false;
    const QString suffix = quantity == QLatin1String("effort") ? QStringLiteral("e")
        : quantity == QLatin1String("flow")                    ? QStringLiteral("f")
                                                               : QStringLiteral("state");
    std::vector<OutputSpec> outputs = m_document->project().outputs;
    QString name = QStringLiteral("%1_%2").arg(e->name, suffix);
    for (int n = 2; m_document->project().output(name); ++n)
        name = QStringLiteral("%1_%2%3").arg(e->name, suffix).arg(n);
    outputs.push_back({ name, QStringLiteral("%1.%2").arg(e->name, suffix), {} });
    const int before = m_undoStack.count();
    m_undoStack.push(new SetOutputsCommand(*m_document, std::move(outputs))); // the stack owns it
    if (m_undoStack.count() == before)
        return false;
    statusBar()->showMessage(tr("Output %1 added").arg(name));
    return true;
}

void EditorWindow::showSelectedElement()
{
    // Of the graph shown: the project's, or a definition opened from an instance.
    const GraphScene* scene = shownScene();
    const Graph& graph = shownDocument()->project().graph;
    auto* model = static_cast<ElementParameterModel*>(m_elementTable->model());
    const std::vector<ElementId>& selected = scene->selectedElements();
    const ElementId id = selected.empty() ? ElementId {} : selected.back();
    if (model)
        model->showElement(id);
    if (m_makeSubmodelAction)
        m_makeSubmodelAction->setEnabled(!selected.empty() && definitionDepth() == 0);
    const Element* e = id.valid() ? graph.element(id) : nullptr;
    const Bond* bond
        = !e && scene->selectedBonds().size() == 1 ? graph.bond(*scene->selectedBonds().begin()) : nullptr;
    // In a local definition a rename reaches every path to it in the project ("Sub.C1.e");
    // a library component's names are its file's.
    const bool nameable = m_levels.empty() || !m_levels.back()->definition.isEmpty();
    m_elementName->setEnabled((e || bond) && nameable);
    m_elementName->setToolTip(nameable ? QString() : tr("A library component's names are its file's"));
    m_elementName->setPlaceholderText(bond ? tr("bond name (optional)") : tr("select an element"));
    m_elementName->setText(e ? e->name : bond ? bond->name : QString());
    m_elementTable->resizeColumnsToContents();
    if (m_levels.empty())
        m_inspector->showElement(m_document.get(), &m_undoStack, e ? id : ElementId {}, false);
    else
        m_inspector->showElement(m_levels.back()->document.get(), m_levels.back()->gestures.get(),
            e ? id : ElementId {}, m_levels.back()->definition.isEmpty());
    QString port; // of the open definition, leading to the element selected there
    if (e && !m_levels.empty())
        for (const SubmodelPort& p : m_levels.back()->document->project().ports)
            if (p.element == e->name && port.isEmpty())
                port = p.name;
    m_inspector->showPort(port);
}

bool EditorWindow::openProject(const QString& path)
{
    if (!maySwitchAway())
        return false;
    m_messages->clear();
    auto opened = openOrRecover(path);
    if (!opened) {
        report(opened.errors(), tr("Cannot open %1").arg(path));
        statusBar()->showMessage(tr("Cannot open %1").arg(QFileInfo(path).fileName()));
        return false;
    }
    adopt(std::move(opened.value()));
    addRecentFile(path);
    layOutIfUnplaced();
    return true;
}

void EditorWindow::layOutIfUnplaced()
{
    const Graph& graph = m_document->project().graph;
    if (!lacksLayout(graph))
        return;
    // One undoable edit, so the file changes only when the user keeps the layout and saves.
    Graph placed = graph;
    layoutGraph(placed);
    std::vector<ElementMove> moves;
    for (const auto& [id, element] : graph.elements)
        moves.push_back({ id, element.position, placed.elements.at(id).position });
    auto* command = new MoveElementsCommand(*m_document, std::move(moves)); // the stack owns it
    command->setText(tr("lay out the diagram"));
    m_undoStack.push(command);
    m_view->fitGraph();
    m_messages->appendPlainText(
        tr("The file has no positions for its elements: laid them out (Edit > Undo restores the file's)."));
}

bool EditorWindow::importBondGraphTools(const QString& path)
{
    if (!maySwitchAway())
        return false;
    m_messages->clear();
    Diagnostics notes;
    auto imported = io::importBondGraphToolsFile(path, &notes);
    if (!imported) {
        report(imported.errors(), tr("Cannot import %1").arg(path));
        statusBar()->showMessage(tr("Cannot import %1").arg(QFileInfo(path).fileName()));
        return false;
    }
    // A new document: not saved anywhere yet, so Save asks where (and never overwrites a
    // .bgproj next to the .bg unasked).
    auto document = std::make_unique<Document>(std::move(imported.value()));
    document->setModified(true);
    adopt(std::move(document));
    report(notes, tr("Imported %1; save it as a project to keep it").arg(QFileInfo(path).fileName()));
    return true;
}

void EditorWindow::adopt(std::unique_ptr<Document> document)
{
    closeDocument();
    m_document = std::move(document);
    m_lastResult.reset();
    m_runPanel->clear();
    showDocument();
}

void EditorWindow::showDocument()
{
    m_scene = std::make_unique<GraphScene>(*m_document, m_undoStack);
    m_scene->setSnapToGrid(snapsToGrid());
    m_view->setScene(m_scene.get());
    m_view->fitGraph();
    m_powerFlow->setScene(m_scene.get(), [this](const QString& name) {
        // A flattened name ("pzt_I.C_p") is drawn at its instance ("pzt_I").
        const Graph& graph = m_document->project().graph;
        const Element* e = graph.elementByName(name);
        if (!e)
            e = graph.elementByName(name.section(QLatin1Char('.'), 0, 0));
        const ElementItem* item = e && m_scene ? m_scene->itemFor(e->id) : nullptr;
        return item ? item->sceneBoundingRect() : QRectF();
    });
    m_parameters = std::make_unique<ParameterTableModel>(*m_document, m_undoStack);
    connect(m_parameters.get(), &ParameterTableModel::renameRefused, this,
        [this](const QString& from, const QString& to, const Diagnostics& reason) {
            report(reason, tr("Cannot rename parameter '%1' to '%2'").arg(from, to));
        });
    showParameterModel();
    m_outputs = std::make_unique<OutputTableModel>(*m_document, m_undoStack);
    connect(m_outputs.get(), &OutputTableModel::editRefused, m_messages, &QPlainTextEdit::appendPlainText);
    m_outputTable->setModel(m_outputs.get());
    m_outputTable->resizeColumnsToContents();
    m_table->resizeColumnsToContents();
    m_elementParameters = std::make_unique<ElementParameterModel>(*m_document, m_undoStack);
    m_elementParameters->setDefinitions(m_scene->definitions());
    m_elementTable->setModel(m_elementParameters.get());
    connect(m_scene.get(), &GraphScene::elementSelectionChanged, this, &EditorWindow::showSelectedElement);
    connect(m_scene.get(), &GraphScene::message, m_messages, &QPlainTextEdit::appendPlainText);
    connect(m_scene.get(), &GraphScene::instanceOpened, this, &EditorWindow::openInstance);
    connect(m_scene.get(), &GraphScene::labelEditRequested, this, &EditorWindow::editLabel);
    connect(m_scene.get(), &GraphScene::contextMenuRequested, this, &EditorWindow::showCanvasMenu);
    connect(m_document.get(), &Document::modelChanged, m_equationsTimer, qOverload<>(&QTimer::start));
    connect(m_document.get(), &Document::modelChanged, this, &EditorWindow::followDefinitions);
    connect(m_document.get(), &Document::modelChanged, this, [this] {
        statusBar()->showMessage(tr("%1 elements, %2 bonds")
                                     .arg(m_document->project().graph.elements.size())
                                     .arg(m_document->project().graph.bonds.size()));
    });
    m_palette->showLibrary(
        m_document->filePath().isEmpty() ? QString() : QFileInfo(m_document->filePath()).absolutePath());
    m_equationsTimer->start();
    connect(m_document.get(), &Document::elementChanged, this, [this](ElementId id, ElementChange change) {
        if (change == ElementChange::Name && id == m_elementParameters->element())
            showSelectedElement();
    });
    showSelectedElement();
    const auto fillExperimentChoices = [this] {
        const QString shown = m_experiments->currentText();
        m_experiments->clear();
        for (const Experiment& e : m_document->project().experiments) {
            m_experiments->addItem(e.name);
            m_experiments->setItemData(m_experiments->count() - 1, e.description, Qt::ToolTipRole);
        }
        const QString wanted = m_experimentsPanel->currentExperiment().isEmpty()
            ? shown
            : m_experimentsPanel->currentExperiment();
        if (const int index = m_experiments->findText(wanted); index >= 0)
            m_experiments->setCurrentIndex(index);
    };
    m_experimentsPanel->setDocument(m_document.get(), &m_undoStack);
    m_sliders->setDefinitions(m_scene->definitions());
    // A slider's mark widens the name cell; keep the names readable.
    connect(m_document.get(), &Document::uiChanged, m_table,
        [this] { m_table->resizeColumnToContents(ParameterTableModel::Name); });
    connect(m_document.get(), &Document::uiChanged, m_elementTable,
        [this] { m_elementTable->resizeColumnToContents(ElementParameterModel::Parameter); });
    m_sliders->setDocument(m_document.get(), &m_undoStack);
    if (auto* dock = qobject_cast<QDockWidget*>(m_sliders->parentWidget());
        dock && m_sliders->sliderCount() > 0)
        dock->raise(); // the project's sliders, where it was left
    fillExperimentChoices();
    connect(m_document.get(), &Document::experimentsChanged, this, fillExperimentChoices);
    // A recovered autosave or an upgraded file differs from the file on disk, and no undo
    // leads back to what is there.
    if (m_document->isModified())
        m_undoStack.resetClean();
    m_cleanConnection
        = connect(&m_undoStack, &QUndoStack::cleanChanged, this, &EditorWindow::cleanStateChanged);
    updateTitle();

    // What `paynter-cli check` would say about the main graph (nothing yet about a blank one).
    if (m_document->project().graph.elements.empty())
        return;
    const QString directory = QFileInfo(m_document->filePath()).absolutePath();
    auto model = CompiledModel::build(m_document->project(), {}, {}, directory);
    if (!model)
        report(model.errors(), tr("The main graph cannot be simulated"));
    else {
        Diagnostics notes = model->notes;
        notes.append(model->dimensions.problems);
        report(notes, tr("Opened %1").arg(documentName()));
    }
    statusBar()->showMessage(tr("%1 elements, %2 bonds, %3 experiments")
                                 .arg(m_document->project().graph.elements.size())
                                 .arg(m_document->project().graph.bonds.size())
                                 .arg(m_document->project().experiments.size()));
}

Result<std::unique_ptr<Document>> EditorWindow::openOrRecover(const QString& path)
{
    auto opened = Document::open(path);
    if (!opened)
        return opened;
    const QString absolute = QFileInfo(path).absoluteFilePath();
    for (const io::RecoverableFile& file : io::findRecoverable(QFileInfo(path).absolutePath())) {
        if (!file.newerThanProject || QFileInfo(file.projectPath).absoluteFilePath() != absolute)
            continue;
        if (!m_recoveryPrompt(file)) {
            report(io::discardAutosave({ path, {}, {} }),
                tr("Discarded the autosave of %1").arg(QFileInfo(path).fileName()));
            continue;
        }
        Diagnostics notes;
        auto recovered = io::recoverAutosave(file.autosavePath, &notes);
        if (!recovered) {
            report(recovered.errors(),
                tr("The autosave %1 cannot be read; opening the file as saved").arg(file.autosavePath));
            continue;
        }
        report(notes,
            tr("Recovered the unsaved edits of %1 (autosaved %2); save to keep them")
                .arg(QFileInfo(path).fileName(), QLocale().toString(file.autosaved, QLocale::ShortFormat)));
        return Document::recovered(std::move(recovered.value()), path);
    }
    return opened;
}

io::AutosaveSlot EditorWindow::autosaveSlot() const
{
    return { m_document ? m_document->filePath() : QString(), {}, {} };
}

void EditorWindow::setAutosaveInterval(int milliseconds)
{
    m_autosaveTimer->start(milliseconds);
}

bool EditorWindow::isModified() const
{
    return m_document && !m_undoStack.isClean();
}

void EditorWindow::cleanStateChanged(bool clean)
{
    m_document->setModified(!clean);
    // Back at what the file holds (saved, or undone to it): nothing is left to recover.
    if (const Diagnostics problems = clean ? io::discardAutosave(autosaveSlot()) : Diagnostics {};
        !problems.empty())
        report(problems, tr("Cannot remove the autosave"));
    updateTitle();
}

bool EditorWindow::autosaveNow()
{
    if (!isModified() || m_document->filePath().isEmpty())
        return false;
    const Diagnostics problems
        = io::writeAutosave(m_document->project(), autosaveSlot(), m_document->savedText());
    if (problems.hasErrors()) {
        report(problems, tr("Autosave failed"));
        return false;
    }
    statusBar()->showMessage(tr("Autosaved unsaved edits"), 3000);
    return true;
}

bool EditorWindow::saveProject(const QString& path)
{
    if (!m_document)
        return false;
    m_inspector->commitPendingEdits(); // typed but not yet left
    const Diagnostics problems = m_document->save(path);
    if (problems.hasErrors()) {
        report(problems, tr("Cannot save %1").arg(path));
        return false;
    }
    m_undoStack.setClean();
    addRecentFile(path);
    io::discardAutosave(autosaveSlot()); // the file holds the edits now
    statusBar()->showMessage(tr("Saved %1").arg(QFileInfo(path).fileName()));
    updateTitle();
    return true;
}

bool EditorWindow::runExperiment(const QString& name)
{
    if (!m_document)
        return false;
    const QString experiment = name.isEmpty() ? m_experiments->currentText() : name;
    if (const int shown = m_experiments->findText(experiment); shown >= 0)
        m_experiments->setCurrentIndex(shown); // the tool bar names what runs
    const QString directory = QFileInfo(m_document->filePath()).absolutePath();
    if (experiment.isEmpty() || !m_runner->start(m_document->project(), experiment, directory))
        return false;
    m_runAction->setEnabled(false);
    m_cancelAction->setEnabled(true);
    m_liveRowsShown = 0;
    m_runPanel->runStarted(experiment, RunPanel::runParameters(m_document->project(), experiment));
    m_liveTimer->start();
    statusBar()->showMessage(tr("Running %1...").arg(experiment));
    return true;
}

bool EditorWindow::runAllExperiments()
{
    if (!m_document || m_runner->isRunning() || m_document->project().experiments.empty())
        return false;
    m_runAllQueue.clear();
    for (const Experiment& e : m_document->project().experiments)
        m_runAllQueue << e.name;
    return runExperiment(m_runAllQueue.takeFirst());
}

void EditorWindow::showLiveRows()
{
    const int rows = m_runPanel->showLive(m_runner->live());
    if (rows <= 0)
        return;
    m_liveRowsShown = static_cast<std::size_t>(rows);
    Q_EMIT livePlotUpdated(rows);
}

void EditorWindow::showResult(const QString& experiment, const Result<ExperimentResult>& result)
{
    m_liveTimer->stop();
    m_runAction->setEnabled(true);
    m_cancelAction->setEnabled(false);
    if (!result) {
        report(result.errors(), tr("%1 failed").arg(experiment));
        statusBar()->showMessage(tr("%1 failed").arg(experiment));
        m_runPanel->runFailed(experiment);
        m_runAllQueue.clear();
        Q_EMIT runFinished(false);
        return;
    }
    m_lastResult = result.value();
    m_runPanel->showResult(*m_lastResult);
    QStringList metrics;
    for (const Metric& metric : m_lastResult->metrics)
        metrics << QStringLiteral("  %1 = %2").arg(metric.name, formatMetric(metric));
    report(m_lastResult->notes,
        tr("%1: %2 steps (%3)")
            .arg(experiment)
            .arg(m_lastResult->statistics.steps)
            .arg(m_lastResult->statistics.method));
    if (!metrics.isEmpty())
        m_messages->appendPlainText(metrics.join(QLatin1Char('\n')));
    const bool stopped = wasStopped(*m_lastResult);
    statusBar()->showMessage(stopped ? tr("%1 stopped; the plot shows what it computed").arg(experiment)
                                     : tr("%1 done").arg(experiment));
    Q_EMIT runFinished(true);
    if (!stopped && !m_runAllQueue.isEmpty())
        runExperiment(m_runAllQueue.takeFirst());
}

void EditorWindow::report(const Diagnostics& diagnostics, const QString& heading)
{
    m_messages->appendPlainText(heading);
    for (const Diagnostic& d : diagnostics)
        m_messages->appendDiagnostic(d);
}

QString EditorWindow::messages() const
{
    return m_messages->toPlainText();
}

bool EditorWindow::maySwitchAway()
{
    m_inspector->commitPendingEdits();
    if (!isModified())
        return true;
    const auto answer = QMessageBox::question(this, tr("Unsaved changes"),
        tr("%1 has unsaved changes. Save them?").arg(documentName()),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Cancel)
        return false;
    if (answer == QMessageBox::Save)
        return m_document->filePath().isEmpty() ? saveAs() : saveProject(m_document->filePath());
    io::discardAutosave(autosaveSlot()); // the user chose to lose these edits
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

QString EditorWindow::documentName() const
{
    if (m_document->filePath().isEmpty()) // imported or new
        return m_document->project().name.isEmpty() ? tr("untitled")
                                                    : tr("%1 (not saved)").arg(m_document->project().name);
    return QFileInfo(m_document->filePath()).fileName();
}

void EditorWindow::updateTitle()
{
    setWindowTitle(tr("%1[*] - Paynter").arg(m_document ? documentName() : tr("no project")));
    setWindowModified(isModified());
}

} // namespace paynter::widgets
