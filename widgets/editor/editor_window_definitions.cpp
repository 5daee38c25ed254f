// Opening a submodel instance's definition from the canvas (double-click) and the breadcrumb
// back up. A definition is shown as its own read-only document: a library component's file is
// never rewritten from here, and a local definition is edited nowhere else yet either; the
// instance's parameters are overridden in the element panel of the level above.
#include "widgets/editor/editor_window.h"
#include "widgets/editor/messages_pane.h"

#include "core/io/library.h"
#include "widgets/editor/graph_scene.h"
#include "widgets/editor/graph_view.h"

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
    level->document = path.isEmpty() ? std::make_unique<Document>(std::move(project))
                                     : Document::recovered(std::move(project), path);
    level->scene = std::make_unique<GraphScene>(*level->document, m_undoStack);
    level->scene->setReadOnly(true);
    connect(level->scene.get(), &GraphScene::instanceOpened, this, &EditorWindow::openInstance);
    connect(level->scene.get(), &GraphScene::message, m_messages, &QPlainTextEdit::appendPlainText);
    from->clearSelection(); // the menus' Delete must not act on an element out of sight
    m_levels.push_back(std::move(level));
    m_view->setScene(m_levels.back()->scene.get());
    m_view->fitGraph();
    updateBreadcrumb();
    statusBar()->showMessage(tr("Definition of %1 (read-only; override its parameters on the instance). "
                                "Click the project's name above to go back")
                                 .arg(m_levels.back()->title));
    return true;
}

void EditorWindow::showLevel(int depth)
{
    if (depth < 0 || depth >= definitionDepth()) // shown already, or no such level
        return;
    while (definitionDepth() > depth) {
        m_view->setScene(nullptr);
        m_levels.pop_back();
    }
    m_view->setScene(shownScene());
    m_view->fitGraph();
    updateBreadcrumb();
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
