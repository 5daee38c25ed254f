#include "widgets/editor/experiment_commands.h"

#include <algorithm>

namespace paynter::widgets {

SetExperimentsCommand::SetExperimentsCommand(
    Document& document, std::vector<Experiment> after, const QString& text)
    : m_document(document)
    , m_before(document.project().experiments)
    , m_after(std::move(after))
{
    setText(text);
}

void SetExperimentsCommand::redo()
{
    if (!m_document.setExperiments(m_after))
        setObsolete(true);
}

void SetExperimentsCommand::undo()
{
    m_document.setExperiments(m_before);
}

std::vector<Experiment> withExperiment(
    std::vector<Experiment> experiments, const QString& name, const std::function<void(Experiment&)>& edit)
{
    const auto it = std::find_if(
        experiments.begin(), experiments.end(), [&](const Experiment& e) { return e.name == name; });
    if (it != experiments.end())
        edit(*it);
    return experiments;
}

QString freeExperimentName(const std::vector<Experiment>& experiments, const QString& base)
{
    const auto taken = [&](const QString& name) {
        return std::any_of(
            experiments.begin(), experiments.end(), [&](const Experiment& e) { return e.name == name; });
    };
    if (!taken(base))
        return base;
    for (int n = 2;; ++n) {
        const QString candidate = QStringLiteral("%1-%2").arg(base).arg(n);
        if (!taken(candidate))
            return candidate;
    }
}

} // namespace paynter::widgets
