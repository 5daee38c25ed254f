// The window's parts, built once by the constructor (editor_window.cpp): the canvas above the
// run panel, and the docks around them.
#include "widgets/editor/editor_window.h"

#include "core/experiment/compiled_model.h"
#include "core/model/rename.h"
#include "widgets/editor/edit_commands.h"
#include "widgets/editor/element_parameter_model.h"
#include "widgets/editor/experiments_panel.h"
#include "widgets/editor/graph_scene.h"
#include "widgets/editor/graph_view.h"
#include "widgets/editor/messages_pane.h"
#include "widgets/editor/output_table_model.h"
#include "widgets/editor/palette.h"
#include "widgets/editor/parameter_table_model.h"
#include "widgets/editor/power_flow_panel.h"
#include "widgets/editor/run_panel.h"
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
#include <QPushButton>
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
    auto* elementPanel = new QWidget(this);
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
    elementLayout->addLayout(outputRow);
    auto* elementDock
        = addDock(tr("Element"), QStringLiteral("element"), elementPanel, Qt::RightDockWidgetArea);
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
    if (!m_elementParameters || !m_elementParameters->element().valid())
        return;
    const ElementId id = m_elementParameters->element();
    const Element* e = m_document->project().graph.element(id);
    const QString name = m_elementName->text().trimmed();
    if (!e || name == e->name)
        return;
    // The core says why a name is refused (taken, invalid, already referred to).
    if (const auto refused = paynter::renameElement(m_document->project(), id, name); !refused) {
        report(refused.errors(), tr("Cannot rename '%1' to '%2'").arg(e->name, name));
        m_elementName->setText(e->name);
        return;
    }
    m_undoStack.push(new RenameElementCommand(*m_document, id, name)); // the stack owns it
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
    m_equations = new QPlainTextEdit(this);
    m_equations->setObjectName(QStringLiteral("equationsListing"));
    m_equations->setReadOnly(true);
    m_equations->setLineWrapMode(QPlainTextEdit::NoWrap);
    m_equations->setToolTip(tr("Click an equation to select its element on the canvas"));
    connect(
        m_equations, &QPlainTextEdit::cursorPositionChanged, this, &EditorWindow::selectElementOfEquation);
    auto* equationsDock
        = addDock(tr("Equations"), QStringLiteral("equations"), m_equations, Qt::BottomDockWidgetArea);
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
