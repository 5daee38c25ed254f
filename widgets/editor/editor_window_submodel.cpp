// Edit > Make submodel from selection: the selected elements become a new local definition
// and one instance of it, as one undo step (core/model/extract_submodel.h does the work).
#include "widgets/editor/editor_window.h"
#include "widgets/editor/messages_pane.h"

#include "core/model/extract_submodel.h"
#include "widgets/editor/edit_commands.h"
#include "widgets/editor/element_item.h"
#include "widgets/editor/graph_scene.h"

#include <QPlainTextEdit>
#include <QStatusBar>

namespace paynter::widgets {

namespace {

    // "Submodel1", "Submodel2", ...: the first name neither a definition nor an element has,
    // so the instance can carry it too; the user's suggestion to start from.
    QString freeDefinitionName(const Project& project)
    {
        for (int n = 1;; ++n) {
            const QString name = QStringLiteral("Submodel%1").arg(n);
            if (!project.submodel(name) && !project.graph.elementByName(name))
                return name;
        }
    }

} // namespace

bool EditorWindow::makeSubmodelFromSelection()
{
    if (!m_document || !m_scene)
        return false;
    if (definitionDepth() > 0) {
        m_messages->appendPlainText(
            tr("Cannot make a submodel inside a definition: go back to the project's graph"));
        return false;
    }
    const Project& project = m_document->project();
    if (m_scene->selectedElements().empty()) {
        m_messages->appendPlainText(tr("To make a submodel, select its elements first"));
        return false;
    }
    const QString name
        = m_askSubmodelName ? m_askSubmodelName(freeDefinitionName(project)) : freeDefinitionName(project);
    if (name.isEmpty())
        return false; // cancelled
    auto extraction
        = extractSubmodel(project, m_scene->selectedElements(), name, m_document->nextElementId());
    if (!extraction) {
        report(extraction.errors(), tr("Cannot make a submodel from the selection:"));
        return false;
    }
    auto* command = new MakeSubmodelCommand(*m_document, std::move(extraction.value()));
    const ElementId instance = command->instance();
    const int before = m_undoStack.count();
    m_undoStack.push(command); // the stack owns it
    if (m_undoStack.count() == before)
        return false;
    m_scene->clearSelection();
    if (ElementItem* item = m_scene->itemFor(instance))
        item->setSelected(true);
    statusBar()->showMessage(
        tr("Made submodel %1; double-click the instance to see its definition").arg(name));
    return true;
}

} // namespace paynter::widgets
