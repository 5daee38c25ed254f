// The window's parts, built once by the constructor (editor_window.cpp): the canvas above the
// run panel, and the docks around them.
#include "widgets/editor/editor_window.h"

#include "core/experiment/compiled_model.h"
#include "core/model/rename.h"
#include "widgets/editor/edit_commands.h"
#include "widgets/editor/element_commands.h"
#include "widgets/editor/element_inspector.h"
#include "widgets/editor/element_parameter_model.h"
#include "widgets/editor/equation_view.h"
#include "widgets/editor/experiments_panel.h"
#include "widgets/editor/graph_scene.h"
#include "widgets/editor/graph_view.h"
#include "widgets/editor/label_editor.h"
#include "widgets/editor/messages_pane.h"
#include "widgets/editor/output_table_model.h"
#include "widgets/editor/palette.h"
#include "widgets/editor/parameter_table_model.h"
#include "widgets/editor/power_flow_panel.h"
#include "widgets/editor/run_panel.h"
#include "widgets/editor/slider_settings.h"
#include "widgets/plots/interactive_plot.h"

#include <QComboBox>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QLineEdit>
#include <QLocale>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPointer>
#include <QPushButton>
#include <QScrollArea>
#include <QSplitter>
#include <QStatusBar>
#include <QTableView>
#include <QTimer>
#include <QToolButton>
#include <QUndoView>
#include <QVBoxLayout>

namespace paynter::widgets {

QDockWidget* EditorWindow::addDock(
    const QString& title, const QString& objectName, QWidget* content, Qt::DockWidgetArea area)
{
    auto* dock = new QDockWidget(title, this); // the window owns it
    dock->setObjectName(objectName); // QMainWindow::saveState keeps docks by it
    dock->setWidget(content);
    addDockWidget(area, dock);
    return dock;
}

void EditorWindow::installDefaultPrompts()
{
    // The dialogs a user answers; a test replaces them.
    m_recoveryPrompt = [this](const io::RecoverableFile& file) {
        return QMessageBox::question(this, tr("Recover unsaved edits?"),
                   tr("An autosave of %1 from %2 holds edits that were never saved. Recover them?")
                       .arg(QFileInfo(file.projectPath).fileName(),
                           QLocale().toString(file.autosaved, QLocale::ShortFormat)),
                   QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes)
            == QMessageBox::Yes;
    };
    m_chooseOpen = [this](const QString& caption, const QString& filter, const QString& start) {
        return QFileDialog::getOpenFileName(this, caption, start, filter);
    };
    m_chooseSave = [this](const QString& caption, const QString& filter, const QString& start) {
        return QFileDialog::getSaveFileName(this, caption, start, filter);
    };
    m_askSubmodelName = [this](const QString& suggested) {
        return QInputDialog::getText(this, tr("Make submodel"), tr("Name of the new submodel definition:"),
            QLineEdit::Normal, suggested)
            .trimmed();
    };
}

void EditorWindow::buildCanvasAndRunPanel()
{
    auto* splitter = new QSplitter(Qt::Vertical, this);
    // The canvas, under the breadcrumb of the submodel definitions opened from it.
    auto* canvas = new QWidget(splitter);
    auto* canvasLayout = new QVBoxLayout(canvas);
    canvasLayout->setContentsMargins(0, 0, 0, 0);
    canvasLayout->setSpacing(0);
    m_breadcrumb = new QWidget(canvas);
    m_breadcrumb->setObjectName(QStringLiteral("breadcrumb"));
    (new QHBoxLayout(m_breadcrumb))->setContentsMargins(4, 0, 4, 0);
    m_breadcrumb->hide();
    m_view = new GraphView(canvas);
    canvasLayout->addWidget(m_breadcrumb);
    canvasLayout->addWidget(m_view, 1);
    m_runPanel = new RunPanel(splitter);
    m_plot = m_runPanel->plot();
    splitter->addWidget(canvas);
    splitter->addWidget(m_runPanel);
    splitter->setSizes({ 420, 380 });
    setCentralWidget(splitter);
}

QDockWidget* EditorWindow::buildElementDock()
{
    auto* elementPanel = new QWidget;
    auto* elementLayout = new QVBoxLayout(elementPanel);
    elementLayout->setContentsMargins(2, 2, 2, 2);
    m_elementName = new QLineEdit(elementPanel);
    m_elementName->setObjectName(QStringLiteral("elementName"));
    m_elementName->setPlaceholderText(tr("select an element"));
    m_elementName->setEnabled(false);
    m_elementTable = new QTableView(elementPanel);
    m_elementTable->setObjectName(QStringLiteral("elementParameters"));
    m_elementTable->horizontalHeader()->setStretchLastSection(true);
    m_elementTable->verticalHeader()->hide();
    // Three rows at least (a C's two and room), however short the dock: the panel scrolls instead.
    m_elementTable->setMinimumHeight(m_elementTable->horizontalHeader()->sizeHint().height()
        + 3 * m_elementTable->verticalHeader()->defaultSectionSize() + 4);
    auto* outputRow = new QHBoxLayout;
    m_outputQuantity = new QComboBox(elementPanel);
    m_outputQuantity->addItems({ QStringLiteral("state"), QStringLiteral("effort"), QStringLiteral("flow") });
    m_outputQuantity->setToolTip(tr("state: charge or displacement of a C, momentum of an I"));
    auto* addOutput = new QPushButton(tr("Add output"), elementPanel);
    addOutput->setObjectName(QStringLiteral("addOutput"));
    outputRow->addWidget(m_outputQuantity);
    outputRow->addWidget(addOutput, 1);
    connect(addOutput, &QPushButton::clicked, this,
        [this] { addOutputOfSelection(m_outputQuantity->currentText()); });
    elementLayout->addWidget(m_elementName);
    elementLayout->addWidget(m_elementTable);
    m_inspector = new ElementInspector(elementPanel);
    connect(m_inspector, &ElementInspector::portRenameRequested, this,
        &EditorWindow::renamePortOfShownDefinition);
    elementLayout->addWidget(m_inspector);
    elementLayout->addLayout(outputRow);
    // Scrolled when the dock is short rather than squeezing the inspector's rows to nothing.
    auto* scroll = new QScrollArea(this);
    scroll->setObjectName(QStringLiteral("elementScroll"));
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setWidgetResizable(true);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    scroll->setWidget(elementPanel);
    auto* elementDock = addDock(tr("Element"), QStringLiteral("element"), scroll, Qt::RightDockWidgetArea);
    connect(m_elementName, &QLineEdit::editingFinished, this, &EditorWindow::renameFromElementPanel);
    return elementDock;
}

void EditorWindow::renameFromElementPanel()
{
    // The selected bond's name, or the selected element's (with every reference to it).
    if (m_scene && m_scene->selectedElements().empty() && m_scene->selectedBonds().size() == 1) {
        const BondId bond = *m_scene->selectedBonds().begin();
        const Bond* b = m_document->project().graph.bond(bond);
        const QString name = m_elementName->text().trimmed();
        if (!b || name == b->name)
            return;
        const int before = m_undoStack.count();
        m_undoStack.push(new RenameBondCommand(*m_document, bond, name)); // the stack owns it
        if (m_undoStack.count() == before) {
            m_messages->appendPlainText(
                tr("Cannot name the bond '%1': names are letters, digits and _, unique among bonds")
                    .arg(name));
            m_elementName->setText(b->name);
        }
        return;
    }
    // Of the graph shown: the project's, or a local definition's.
    const GraphScene* scene = shownScene();
    if (!scene || scene->selectedElements().empty())
        return;
    const ElementId id = scene->selectedElements().back();
    if (!renameElementTo(id, m_elementName->text().trimmed()))
        if (const Element* e = shownDocument()->project().graph.element(id))
            m_elementName->setText(e->name);
}

void EditorWindow::renamePortOfShownDefinition(const QString& from, const QString& to)
{
    const QString definition = m_levels.empty() ? QString() : m_levels.back()->definition;
    if (definition.isEmpty())
        return;
    // On the project: the instances' bonds and signals name the port.
    if (const auto refused = paynter::renamePort(m_document->project(), definition, from, to); !refused)
        report(refused.errors(), tr("Cannot rename the port '%1' of %2 to '%3'").arg(from, definition, to));
    else
        m_undoStack.push(new RenamePortCommand(*m_document, definition, from, to)); // the stack owns it
    showSelectedElement(); // the field shows the name the port has now
}

bool EditorWindow::renameElementTo(ElementId id, const QString& name)
{
    if (!m_levels.empty())
        return renameDefinitionElementTo(id, name);
    const Element* e = m_document->project().graph.element(id);
    if (!e || name == e->name)
        return false;
    // The core says why a name is refused (taken, invalid, already referred to).
    if (const auto refused = paynter::renameElement(m_document->project(), id, name); !refused) {
        report(refused.errors(), tr("Cannot rename '%1' to '%2'").arg(e->name, name));
        return false;
    }
    m_undoStack.push(new RenameElementCommand(*m_document, id, name)); // the stack owns it
    return true;
}

bool EditorWindow::renameDefinitionElementTo(ElementId id, const QString& name)
{
    const QString definition = m_levels.back()->definition;
    const Element* e = m_levels.back()->document->project().graph.element(id);
    if (definition.isEmpty() || !e || name == e->name)
        return false;
    const Project& project = m_document->project();
    auto renamed = paynter::renameDefinitionElement(project, definition, id, name);
    if (!renamed) {
        report(renamed.errors(), tr("Cannot rename '%1' in %2 to '%3'").arg(e->name, definition, name));
        return false;
    }
    Project after = std::move(renamed).value();
    for (const QString& path : instancePathsOf(project, project.graph, definition)) // their sliders follow
        after.ui = withRenamedSliders(
            after.ui, path + QLatin1Char('.') + e->name, path + QLatin1Char('.') + name, true);
    const QString text = tr("rename %1 to %2 in %3").arg(e->name, name, definition);
    m_undoStack.push(new ReplaceProjectCommand(*m_document, std::move(after), text)); // the stack owns it
    showSelectedElement(); // the level shows the new name now
    return true;
}

void EditorWindow::editLabel(ElementId id, ElementItem::LabelLine line)
{
    GraphScene* scene = shownScene();
    Document* document = m_levels.empty() ? m_document.get() : m_levels.back()->document.get();
    QUndoStack* stack = m_levels.empty() ? &m_undoStack : m_levels.back()->gestures.get();
    const ElementItem* item = scene ? scene->itemFor(id) : nullptr;
    const Element* e = item ? document->project().graph.element(id) : nullptr;
    if (!e)
        return;
    const auto& parameters = kindInfo(e->kind).parameters;
    const QString parameter = parameters.empty() ? QString() : parameters.front().name;
    const bool name = line == ElementItem::LabelLine::Name;
    auto* editor = new LabelEditor(name ? e->name : e->parameterExpression(parameter), m_view->viewport());
    const QRect over = m_view->mapFromScene(item->labelLineSceneRect(line)).boundingRect();
    const int width
        = std::max(over.width() + 16, editor->fontMetrics().horizontalAdvance(editor->text()) + 24);
    editor->setGeometry(over.center().x() - width / 2, over.top(), width,
        std::max(over.height(), editor->sizeHint().height()));
    editor->setToolTip(name
            ? tr("Name of %1: Enter renames it (with every reference), Esc leaves it").arg(e->name)
            : tr("%1 of %2: Enter sets it, Esc leaves it").arg(parameter, e->name));
    // The level may close while the editor is open (the breadcrumb clicked): then there is
    // nothing left to edit.
    connect(editor, &LabelEditor::committed, this,
        [this, id, name, parameter, target = QPointer<Document>(document), on = QPointer<QUndoStack>(stack)](
            const QString& text) {
            if (name)
                renameElementTo(id, text);
            else if (target && on)
                on->push(new SetElementParameterCommand(*target, id, parameter, text)); // the stack owns it
        });
    editor->show();
    editor->setFocus();
}

QDockWidget* EditorWindow::buildPaletteDock()
{
    m_palette = new Palette(this);
    auto* paletteDock = addDock(tr("Palette"), QStringLiteral("palette"), m_palette, Qt::LeftDockWidgetArea);
    connect(m_palette, &Palette::kindChosen, this, [this](const QString& kind) {
        if (GraphScene* scene = shownScene())
            scene->setPlacing(kind);
        statusBar()->showMessage(tr("Click the canvas to place %1 (Esc cancels)").arg(kind));
    });
    return paletteDock;
}

QDockWidget* EditorWindow::buildEquationsDock()
{
    auto* scroll = new QScrollArea(this);
    scroll->setObjectName(QStringLiteral("equationsScroll"));
    scroll->setWidgetResizable(true);
    m_equations = new EquationView(scroll);
    scroll->setWidget(m_equations);
    connect(m_equations, &EquationView::elementClicked, this, [this](const QString& name) {
        if (m_document && m_scene)
            selectDrawnElement(name);
    });
    auto* equationsDock
        = addDock(tr("Equations"), QStringLiteral("equations"), scroll, Qt::BottomDockWidgetArea);
    m_equationsTimer = new QTimer(this);
    m_equationsTimer->setSingleShot(true);
    m_equationsTimer->setInterval(250); // a burst of edits lists once
    connect(m_equationsTimer, &QTimer::timeout, this, &EditorWindow::refreshEquations);
    return equationsDock;
}

void EditorWindow::buildHistoryDock()
{
    auto* history = new QUndoView(&m_undoStack, this);
    history->setEmptyLabel(tr("<opened>"));
    history->setObjectName(QStringLiteral("history"));
    addDock(tr("Undo history"), QStringLiteral("historyDock"), history, Qt::LeftDockWidgetArea);
}

void EditorWindow::buildPowerFlowDock(QDockWidget* besides)
{
    m_powerFlow = new PowerFlowPanel(this);
    auto* powerDock
        = addDock(tr("Power flow"), QStringLiteral("powerFlow"), m_powerFlow, Qt::RightDockWidgetArea);
    tabifyDockWidget(besides, powerDock);
    buildSliders(powerDock);
    besides->raise();
}

void EditorWindow::buildExperimentsDock(QDockWidget* besides)
{
    m_experimentsPanel = new ExperimentsPanel(this);
    auto* experimentsDock = addDock(
        tr("Experiments"), QStringLiteral("experiments"), m_experimentsPanel, Qt::RightDockWidgetArea);
    tabifyDockWidget(besides, experimentsDock);
    besides->raise();
    // The panel's selection is what Run runs.
    connect(
        m_experimentsPanel, &ExperimentsPanel::currentExperimentChanged, this, [this](const QString& name) {
            if (const int index = m_experiments->findText(name); index >= 0)
                m_experiments->setCurrentIndex(index);
        });
}

void EditorWindow::buildOutputsDock(QDockWidget* besides)
{
    auto* panel = new QWidget(this);
    auto* layout = new QVBoxLayout(panel);
    layout->setContentsMargins(2, 2, 2, 2);
    auto* buttons = new QHBoxLayout;
    auto* remove = new QToolButton(panel);
    remove->setText(tr("Remove"));
    remove->setObjectName(QStringLiteral("removeOutput"));
    remove->setToolTip(tr("Remove the selected output (add outputs from an element's context menu)"));
    buttons->addWidget(remove);
    buttons->addStretch(1);
    layout->addLayout(buttons);
    m_outputTable = new QTableView(panel);
    m_outputTable->setObjectName(QStringLiteral("outputTable"));
    m_outputTable->horizontalHeader()->setStretchLastSection(true);
    m_outputTable->verticalHeader()->hide();
    layout->addWidget(m_outputTable, 1);
    connect(remove, &QToolButton::clicked, this, [this] {
        if (!m_outputs || !m_outputTable->currentIndex().isValid()
            || !m_outputs->removeOutput(m_outputTable->currentIndex().row()))
            statusBar()->showMessage(tr("Click the output to remove first"), 4000);
    });
    auto* dock = addDock(tr("Outputs"), QStringLiteral("outputs"), panel, Qt::RightDockWidgetArea);
    tabifyDockWidget(besides, dock);
    besides->raise();
}

QDockWidget* EditorWindow::buildMessagesDock(QDockWidget* besides)
{
    m_messages = new MessagesPane(this);
    m_messages->setObjectName(QStringLiteral("messagesPane"));
    connect(m_runPanel->plotView(), &InteractivePlot::message, m_messages, &QPlainTextEdit::appendPlainText);
    connect(m_messages, &MessagesPane::subjectActivated, this, &EditorWindow::showSubject);
    auto* messagesDock
        = addDock(tr("Messages"), QStringLiteral("messages"), m_messages, Qt::BottomDockWidgetArea);
    tabifyDockWidget(messagesDock, besides);
    messagesDock->raise();
    return messagesDock;
}

} // namespace paynter::widgets
