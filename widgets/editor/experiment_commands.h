#pragma once
// The editor's edits of a project's experiments, one QUndoCommand each: the whole list
// before and after, since a create, duplicate, rename, delete, reorder or a changed
// setting each replace it (experiments are small). A command whose first redo() the
// document refuses (an unchanged list, a duplicate or empty name) marks itself obsolete.
#include "core/model/document.h"

#include <QUndoCommand>

#include <functional>
#include <vector>

namespace paynter::widgets {

class SetExperimentsCommand : public QUndoCommand {
public:
    // `text` names the step in the undo menu ("rename experiment step").
    SetExperimentsCommand(Document& document, std::vector<Experiment> after, const QString& text);
    void redo() override;
    void undo() override;

private:
    Document& m_document;
    std::vector<Experiment> m_before, m_after;
};

// The list with one experiment changed by `edit` (by name); `experiments` unchanged when
// there is no such experiment.
std::vector<Experiment> withExperiment(
    std::vector<Experiment> experiments, const QString& name, const std::function<void(Experiment&)>& edit);

// A name like `base` not used by any of `experiments`: "base", "base-2", "base-3", ...
QString freeExperimentName(const std::vector<Experiment>& experiments, const QString& base);

} // namespace paynter::widgets
