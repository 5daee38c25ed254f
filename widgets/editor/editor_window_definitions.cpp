// Opening a submodel instance's definition from the canvas (double-click), editing it there
// when it is a local definition of the project, and the breadcrumb back up. A library
// component's definition is read-only (its file is never rewritten from here); an instance's
// parameters are overridden in the element panel of the level above.
#include "widgets/editor/editor_window.h"
#include "widgets/editor/messages_pane.h"

#include "core/io/library.h"
#include "widgets/editor/edit_commands.h"
#include "widgets/editor/element_parameter_model.h"
#include "widgets/editor/graph_scene.h"
#include "widgets/editor/graph_view.h"
#include "widgets/editor/parameter_filter_model.h"
#include "widgets/editor/parameter_table_model.h"

#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QPlainTextEdit>
#include <QStatusBar>
#include <QToolButton>

namespace paynter::widgets {

EditorWindow::DefinitionLevel::~DefinitionLevel() = default;

GraphScene* EditorWindow::shownScene() const
{
    return m_levels.empty() ? m_scene.get() : m_levels.back()->scene.get();
}

const Document* EditorWindow::shownDocument() const
{
    return m_levels.empty() ? m_document.get() : m_levels.back()->document.get();
}

void EditorWindow::showElementPanelOfLevel()
{
    followLevelInParameters();
    m_elementTable->setModel(
        m_levels.empty() ? m_elementParameters.get() : m_levels.back()->elementParameters.get());
    showSelectedElement();
}

bool EditorWindow::openInstance(ElementId id)
{
    GraphScene* from = shownScene();
    const Document& parent = m_levels.empty() ? *m_document : *m_levels.back()->document;
    const Element* instance = from ? parent.project().graph.element(id) : nullptr;
    if (!instance || !isSubmodelInstance(instance->kind))
        return false;
    const auto definition = from->definitions()(*instance);
    if (!definition) {
        m_messages->appendPlainText(
            tr("Cannot open '%1': its definition '%2' is not found")
                .arg(instance->name,
                    instance->settings.value(kLibrarySetting, instance->settings.value(kDefinitionSetting))));
        return false;
    }
    // The definition as a project of its own: its graph, parameters and ports, with the
    // enclosing project's local definitions so nested instances resolve too.
    Project project;
    project.name = definition->name;
    project.description = definition->description;
    project.parameters = definition->parameters;
    project.graph = definition->graph;
    project.ports = definition->ports;
    project.submodels = parent.project().submodels;
    const QString library = instance->settings.value(kLibrarySetting);
    // Editable when the definition is the project's own: a local one, opened from the
    // project's graph or from another editable level (not from inside a library component).
    const bool editable = library.isEmpty() && (m_levels.empty() || !m_levels.back()->definition.isEmpty());
    QString path = parent.filePath();
    if (!library.isEmpty()) {
        const QString directory = path.isEmpty() ? QString() : QFileInfo(path).absolutePath();
        if (auto component = io::findLibraryComponent(library, directory)) {
            path = component->path; // nested library references resolve from the component's folder
            project.submodels = component->project->submodels;
        }
    }
    auto level = std::make_unique<DefinitionLevel>();
    level->title = QStringLiteral("%1 : %2").arg(instance->name, definition->name);
    level->definition = editable ? definition->name : QString();
    level->document = path.isEmpty() ? std::make_unique<Document>(std::move(project))
                                     : Document::recovered(std::move(project), path);
    level->gestures = std::make_unique<QUndoStack>();
    level->scene = std::make_unique<GraphScene>(*level->document, *level->gestures);
    level->scene->setReadOnly(!editable);
    level->scene->setSnapToGrid(snapsToGrid());
    level->elementParameters = std::make_unique<ElementParameterModel>(*level->document, *level->gestures);
    level->elementParameters->setDefinitions(level->scene->definitions());
    level->elementParameters->setReadOnly(!editable);
    connect(
        level->scene.get(), &GraphScene::elementSelectionChanged, this, &EditorWindow::showSelectedElement);
    connect(level->gestures.get(), &QUndoStack::indexChanged, this,
        [this, shown = level.get()] { commitDefinitionEdit(*shown); });
    connect(level->scene.get(), &GraphScene::instanceOpened, this, &EditorWindow::openInstance);
    connect(level->scene.get(), &GraphScene::labelEditRequested, this, &EditorWindow::editLabel);
    connect(level->scene.get(), &GraphScene::message, m_messages, &QPlainTextEdit::appendPlainText);
    from->clearSelection(); // the menus' Delete must not act on an element out of sight
    m_levels.push_back(std::move(level));
    m_view->setScene(m_levels.back()->scene.get());
    m_view->fitGraph();
    updateBreadcrumb();
    showElementPanelOfLevel();
    statusBar()->showMessage(editable
            ? tr("Definition of %1: edits here change every instance of %2. "
                 "Click the project's name above to go back")
                  .arg(m_levels.back()->title, definition->name)
            : tr("Definition of %1 (a library component, read-only; override its parameters on the "
                 "instance). Click the project's name above to go back")
                  .arg(m_levels.back()->title));
    return true;
}

void EditorWindow::commitDefinitionEdit(DefinitionLevel& level)
{
    const SubmodelDefinition* current
        = level.definition.isEmpty() ? nullptr : m_document->project().submodel(level.definition);
    if (!current)
        return;
    const Project& edited = level.document->project();
    SubmodelDefinition after = *current;
    after.parameters = edited.parameters;
    after.graph = edited.graph;
    after.ports = edited.ports;
    if (after == *current) // a refused gesture
        return;
    const QString gesture = level.gestures->undoText();
    m_undoStack.push(new EditDefinitionCommand(*m_document, *current, std::move(after),
        tr("%1 in %2").arg(gesture.isEmpty() ? tr("edit") : gesture, level.definition))); // the stack owns it
}

void EditorWindow::followDefinitions()
{
    const Project& project = m_document->project();
    for (int depth = 0; depth < definitionDepth(); ++depth) {
        DefinitionLevel& level = *m_levels[static_cast<std::size_t>(depth)];
        if (level.definition.isEmpty())
            return; // a library component, and whatever was opened from inside it
        const SubmodelDefinition* definition = project.submodel(level.definition);
        if (!definition) { // an undo took the definition away
            showLevel(depth);
            return;
        }
        Project shown = level.document->project();
        shown.parameters = definition->parameters;
        shown.graph = definition->graph;
        shown.ports = definition->ports;
        shown.submodels = project.submodels; // nested instances see the project's definitions
        level.document->replaceProject(std::move(shown)); // nothing when it shows them already
    }
}

void EditorWindow::showLevel(int depth)
{
    if (depth < 0 || depth >= definitionDepth()) // shown already, or no such level
        return;
    m_elementTable->setModel(m_elementParameters.get()); // before any level's model goes
    if (m_parameterFilter)
        m_parameterFilter->setSourceModel(m_parameters.get());
    while (definitionDepth() > depth) {
        m_view->setScene(nullptr);
        m_levels.pop_back();
    }
    m_view->setScene(shownScene());
    m_view->fitGraph();
    updateBreadcrumb();
    showElementPanelOfLevel();
}

void EditorWindow::updateBreadcrumb()
{
    // "piezo-platform > pzt_I : pzt-actuator": every crumb but the last goes back to its level.
    auto* layout = static_cast<QHBoxLayout*>(m_breadcrumb->layout());
    while (QLayoutItem* item = layout->takeAt(0)) {
        if (QWidget* old = item->widget()) { // later: a crumb's own click may be the caller
            old->hide();
            old->setObjectName({});
            old->deleteLater();
        }
        delete item;
    }
    m_breadcrumb->setVisible(!m_levels.empty());
    if (m_levels.empty() || !m_document)
        return;
    QStringList titles { m_document->filePath().isEmpty()
            ? m_document->project().name
            : QFileInfo(m_document->filePath()).completeBaseName() };
    for (const auto& level : m_levels)
        titles << level->title;
    for (int i = 0; i < titles.size(); ++i) {
        if (i > 0)
            layout->addWidget(new QLabel(QStringLiteral("\u203A"), m_breadcrumb)); // the bar owns it
        auto* crumb = new QToolButton(m_breadcrumb); // the bar owns it
        crumb->setText(titles[i]);
        crumb->setObjectName(QStringLiteral("crumb%1").arg(i));
        crumb->setAutoRaise(true);
        const bool current = i == titles.size() - 1;
        crumb->setEnabled(!current);
        if (current) {
            QFont bold = crumb->font();
            bold.setBold(true);
            crumb->setFont(bold);
        }
        connect(crumb, &QToolButton::clicked, this, [this, i] { showLevel(i); });
        layout->addWidget(crumb);
    }
    layout->addStretch(1);
    for (QWidget* child : m_breadcrumb->findChildren<QWidget*>(Qt::FindDirectChildrenOnly))
        if (!child->objectName().isEmpty() || qobject_cast<QLabel*>(child))
            child->setVisible(true); // now, not when the layout gets round to it
}

} // namespace paynter::widgets
