#include "widgets/editor/edit_commands.h"

#include "widgets/editor/slider_settings.h"

#include <algorithm>
#include <set>

namespace paynter::widgets {

MoveElementsCommand::MoveElementsCommand(Document& document, std::vector<ElementMove> moves)
    : m_document(document)
    , m_moves(std::move(moves))
{
    std::erase_if(m_moves, [](const ElementMove& m) { return m.from == m.to; });
    const Element* e
        = m_moves.size() == 1 ? document.project().graph.element(m_moves.front().element) : nullptr;
    setText(
        e ? QStringLiteral("move %1").arg(e->name) : QStringLiteral("move %1 elements").arg(m_moves.size()));
}

void MoveElementsCommand::redo()
{
    // The scene moved the items already; the document follows (a drag that moved nothing is dropped).
    if (m_moves.empty()) {
        setObsolete(true);
        return;
    }
    for (const ElementMove& move : m_moves)
        m_document.setElementPosition(move.element, move.to);
}

void MoveElementsCommand::undo()
{
    for (const ElementMove& move : m_moves)
        m_document.setElementPosition(move.element, move.from);
}

SetParameterCommand::SetParameterCommand(Document& document, int index, params::Parameter after)
    : m_document(document)
    , m_index(index)
    , m_after(std::move(after))
{
    const auto& parameters = document.project().parameters;
    if (index >= 0 && index < static_cast<int>(parameters.size()))
        m_before = parameters[static_cast<std::size_t>(index)];
    setText(QStringLiteral("edit parameter %1").arg(m_after.name));
}

void SetParameterCommand::redo()
{
    if (!m_document.setParameter(m_index, m_after))
        setObsolete(true);
}

void SetParameterCommand::undo()
{
    m_document.setParameter(m_index, m_before);
}

SetParameterListCommand::SetParameterListCommand(
    Document& document, std::vector<params::Parameter> after, const QString& text)
    : m_document(document)
    , m_before(document.project().parameters)
    , m_after(std::move(after))
{
    setText(text);
}

void SetParameterListCommand::redo()
{
    if (!m_document.setParameters(m_after))
        setObsolete(true);
}

void SetParameterListCommand::undo()
{
    m_document.setParameters(m_before);
}

SetElementParameterCommand::SetElementParameterCommand(
    Document& document, ElementId element, QString parameter, QString expression)
    : m_document(document)
    , m_element(element)
    , m_parameter(std::move(parameter))
    , m_after(std::move(expression))
{
    const Element* e = document.project().graph.element(element);
    m_before = e ? e->parameters.value(m_parameter) : QString();
    setText(QStringLiteral("set %1.%2").arg(e ? e->name : QString(), m_parameter));
}

void SetElementParameterCommand::redo()
{
    if (!m_document.setElementParameter(m_element, m_parameter, m_after))
        setObsolete(true);
}

void SetElementParameterCommand::undo()
{
    m_document.setElementParameter(m_element, m_parameter, m_before);
}

RenameElementCommand::RenameElementCommand(Document& document, ElementId element, QString name)
    : m_document(document)
    , m_element(element)
    , m_after(std::move(name))
{
    const Element* e = document.project().graph.element(element);
    m_before = e ? e->name : QString();
    setText(QStringLiteral("rename %1 to %2").arg(m_before, m_after));
}

void RenameElementCommand::redo()
{
    m_uiBefore = m_document.project().ui;
    if (m_document.renameElement(m_element, m_after).hasErrors()) {
        setObsolete(true);
        return;
    }
    m_document.setUi(
        withRenamedSliders(m_uiBefore, m_before, m_after, true)); // its parameters' sliders follow
}

void RenameElementCommand::undo()
{
    m_document.renameElement(m_element, m_before);
    m_document.setUi(m_uiBefore);
}

RenameParameterCommand::RenameParameterCommand(Document& document, QString from, QString to)
    : m_document(document)
    , m_from(std::move(from))
    , m_to(std::move(to))
{
    setText(QStringLiteral("rename parameter %1 to %2").arg(m_from, m_to));
}

void RenameParameterCommand::redo()
{
    m_uiBefore = m_document.project().ui;
    if (m_document.renameParameter(m_from, m_to).hasErrors()) {
        setObsolete(true);
        return;
    }
    m_document.setUi(withRenamedSliders(m_uiBefore, m_from, m_to, false)); // its slider follows
}

void RenameParameterCommand::undo()
{
    m_document.renameParameter(m_to, m_from);
    m_document.setUi(m_uiBefore);
}

AddElementCommand::AddElementCommand(Document& document, Element element)
    : m_document(document)
    , m_element(std::move(element))
{
    setText(QStringLiteral("add %1").arg(m_element.name));
}

void AddElementCommand::redo()
{
    const ElementId id = m_document.addElement(m_element);
    if (!id.valid()) {
        setObsolete(true);
        return;
    }
    m_element.id = id;
}

void AddElementCommand::undo()
{
    m_document.removeElement(m_element.id);
}

RemoveCommand::RemoveCommand(Document& document, std::vector<ElementId> elements, std::vector<BondId> bonds,
    const std::vector<SignalRef>& signalConnections)
    : m_document(document)
{
    const Graph& graph = document.project().graph;
    std::set<ElementId> removed(elements.begin(), elements.end());
    std::set<BondId> bondIds(bonds.begin(), bonds.end());
    const std::set<SignalRef> dropped(signalConnections.begin(), signalConnections.end());
    for (ElementId id : elements)
        if (const Element* e = graph.element(id))
            m_elements.push_back(*e);
    for (const auto& [id, bond] : graph.bonds)
        if (bondIds.contains(id) || removed.contains(bond.from.element) || removed.contains(bond.to.element))
            m_bonds.push_back(bond);
    int signalCount = 0;
    QString firstSignal; // "source -> consumer"
    for (const auto& [id, element] : graph.elements) {
        if (removed.contains(id))
            continue;
        const std::vector<QString> ports = element.inputSourcePorts();
        Inputs kept { id, {}, {} };
        for (std::size_t k = 0; k < element.inputs.size(); ++k)
            if (!dropped.contains(SignalRef { id, static_cast<int>(k) })) {
                kept.sources.push_back(element.inputs[k]);
                kept.sourcePorts.push_back(k < ports.size() ? ports[k] : QString());
            } else if (const Element* source = graph.element(element.inputs[k]);
                       source && firstSignal.isEmpty()) {
                firstSignal = QStringLiteral("%1 -> %2").arg(source->name, element.name);
            }
        const bool losesSelected = kept.sources.size() != element.inputs.size();
        signalCount += static_cast<int>(element.inputs.size() - kept.sources.size());
        if (losesSelected)
            m_inputsAfter.push_back(std::move(kept));
        if (losesSelected || std::any_of(element.inputs.begin(), element.inputs.end(), [&](ElementId in) {
                return removed.contains(in);
            }))
            m_inputsBefore.push_back({ id, element.inputs, ports });
    }
    setText(m_elements.size() + m_bonds.size() == 1 && !m_elements.empty() && signalCount == 0
            ? QStringLiteral("delete %1").arg(m_elements.front().name)
            : m_elements.empty() && m_bonds.empty() && signalCount == 1
            ? QStringLiteral("delete signal %1").arg(firstSignal)
            : signalCount > 0
            ? QStringLiteral("delete %1 elements, %2 bonds, %3 signals")
                  .arg(m_elements.size())
                  .arg(m_bonds.size())
                  .arg(signalCount)
            : QStringLiteral("delete %1 elements, %2 bonds").arg(m_elements.size()).arg(m_bonds.size()));
}

void RemoveCommand::redo()
{
    if (m_elements.empty() && m_bonds.empty() && m_inputsAfter.empty()) {
        setObsolete(true);
        return;
    }
    for (const Inputs& after : m_inputsAfter)
        m_document.setElementInputs(after.element, after.sources, after.sourcePorts);
    for (const Bond& bond : m_bonds)
        m_document.removeBond(bond.id);
    for (const Element& element : m_elements)
        m_document.removeElement(element.id);
}

void RemoveCommand::undo()
{
    for (const Element& element : m_elements)
        m_document.addElement(element);
    for (const Bond& bond : m_bonds)
        m_document.addBond(bond);
    for (const Inputs& before : m_inputsBefore)
        m_document.setElementInputs(before.element, before.sources, before.sourcePorts);
}

PasteCommand::PasteCommand(Document& document, PastePlan plan)
    : m_document(document)
    , m_plan(std::move(plan))
{
    setText(m_plan.elements.size() == 1 ? QStringLiteral("paste %1").arg(m_plan.elements.front().name)
                                        : QStringLiteral("paste %1 elements").arg(m_plan.elements.size()));
}

void PasteCommand::redo()
{
    std::vector<ElementId> added;
    bool refused = false;
    for (const Element& e : m_plan.elements) {
        Element withoutInputs = e;
        withoutInputs.inputs.clear();
        const ElementId id = m_document.addElement(std::move(withoutInputs));
        if (!id.valid()) {
            refused = true;
            break;
        }
        added.push_back(id);
    }
    for (const Element& e : m_plan.elements)
        if (!refused && !e.inputs.empty()
            && !m_document.setElementInputs(e.id, e.inputs, e.inputSourcePorts()))
            refused = true;
    for (const Bond& b : m_plan.bonds)
        if (!refused && !m_document.addBond(b).valid())
            refused = true;
    if (refused) { // the plan no longer fits the document: leave it as it was
        for (ElementId id : added)
            m_document.removeElement(id);
        setObsolete(true);
    }
}

void PasteCommand::undo()
{
    for (auto it = m_plan.elements.rbegin(); it != m_plan.elements.rend(); ++it)
        m_document.removeElement(it->id); // its bonds go with it
}

std::vector<ElementId> PasteCommand::elements() const
{
    std::vector<ElementId> ids;
    for (const Element& e : m_plan.elements)
        ids.push_back(e.id);
    return ids;
}

MakeSubmodelCommand::MakeSubmodelCommand(Document& document, SubmodelExtraction extraction)
    : m_document(document)
    , m_before(document.project())
    , m_after(std::move(extraction.project))
    , m_instance(extraction.instance)
{
    // The sliders of the moved elements' parameters follow them into the instance.
    for (const auto& [from, to] : extraction.renamed)
        m_after.ui = withRenamedSliders(m_after.ui, from, to, true);
    const Element* instance = m_after.graph.element(m_instance);
    setText(QStringLiteral("make submodel %1")
                .arg(instance ? instance->settings.value(kDefinitionSetting) : QString()));
}

void MakeSubmodelCommand::redo()
{
    if (!m_document.replaceProject(m_after))
        setObsolete(true);
}

void MakeSubmodelCommand::undo()
{
    m_document.replaceProject(m_before);
}

AddBondCommand::AddBondCommand(Document& document, Bond bond)
    : m_document(document)
    , m_bond(std::move(bond))
{
    const Graph& graph = document.project().graph;
    const Element* from = graph.element(m_bond.from.element);
    const Element* to = graph.element(m_bond.to.element);
    setText(QStringLiteral("bond %1 -> %2").arg(from ? from->name : QString(), to ? to->name : QString()));
}

void AddBondCommand::redo()
{
    const BondId id = m_document.addBond(m_bond);
    if (!id.valid()) {
        setObsolete(true);
        return;
    }
    m_bond.id = id;
}

void AddBondCommand::undo()
{
    m_document.removeBond(m_bond.id);
}

SetInputsCommand::SetInputsCommand(
    Document& document, ElementId element, std::vector<ElementId> inputs, std::vector<QString> sourcePorts)
    : m_document(document)
    , m_element(element)
    , m_after(std::move(inputs))
    , m_portsAfter(std::move(sourcePorts))
{
    const Element* e = document.project().graph.element(element);
    if (e) {
        m_before = e->inputs;
        m_portsBefore = e->inputSourcePorts();
    }
    setText(QStringLiteral("connect signals of %1").arg(e ? e->name : QString()));
}

void SetInputsCommand::redo()
{
    if (!m_document.setElementInputs(m_element, m_after, m_portsAfter))
        setObsolete(true);
}

void SetInputsCommand::undo()
{
    m_document.setElementInputs(m_element, m_before, m_portsBefore);
}

ReverseBondsCommand::ReverseBondsCommand(Document& document, std::vector<BondId> bonds)
    : m_document(document)
    , m_bonds(std::move(bonds))
{
    setText(m_bonds.size() == 1 ? QStringLiteral("reverse bond")
                                : QStringLiteral("reverse %1 bonds").arg(m_bonds.size()));
}

void ReverseBondsCommand::redo()
{
    bool any = false;
    for (BondId id : m_bonds)
        any = m_document.reverseBond(id) || any;
    if (!any)
        setObsolete(true);
}

void ReverseBondsCommand::undo()
{
    for (BondId id : m_bonds)
        m_document.reverseBond(id);
}

RenameBondCommand::RenameBondCommand(Document& document, BondId bond, QString name)
    : m_document(document)
    , m_bond(bond)
    , m_after(std::move(name))
{
    const Bond* b = document.project().graph.bond(bond);
    m_before = b ? b->name : QString();
    setText(QStringLiteral("name bond %1").arg(m_after));
}

void RenameBondCommand::redo()
{
    if (!m_document.setBondName(m_bond, m_after))
        setObsolete(true);
}

void RenameBondCommand::undo()
{
    m_document.setBondName(m_bond, m_before);
}

SetOutputsCommand::SetOutputsCommand(Document& document, std::vector<OutputSpec> outputs, const QString& text)
    : m_document(document)
    , m_before(document.project().outputs)
    , m_after(std::move(outputs))
{
    setText(!text.isEmpty()                    ? text
            : m_after.size() > m_before.size() ? QStringLiteral("add output %1").arg(m_after.back().name)
                                               : QStringLiteral("edit outputs"));
}

RenameOutputCommand::RenameOutputCommand(Document& document, QString from, QString to)
    : m_document(document)
    , m_from(std::move(from))
    , m_to(std::move(to))
{
    setText(QStringLiteral("rename output %1 to %2").arg(m_from, m_to));
}

void RenameOutputCommand::redo()
{
    if (m_document.renameOutput(m_from, m_to).hasErrors())
        setObsolete(true);
}

void RenameOutputCommand::undo()
{
    m_document.renameOutput(m_to, m_from);
}

void SetOutputsCommand::redo()
{
    if (!m_document.setOutputs(m_after))
        setObsolete(true);
}

void SetOutputsCommand::undo()
{
    m_document.setOutputs(m_before);
}

SetUiCommand::SetUiCommand(Document& document, QJsonObject ui, const QString& text)
    : m_document(document)
    , m_before(document.project().ui)
    , m_after(std::move(ui))
{
    setText(text);
}

void SetUiCommand::redo()
{
    if (!m_document.setUi(m_after))
        setObsolete(true);
}

void SetUiCommand::undo()
{
    m_document.setUi(m_before);
}

EditDefinitionCommand::EditDefinitionCommand(
    Document& document, SubmodelDefinition before, SubmodelDefinition after, const QString& text)
    : m_document(document)
    , m_before(std::move(before))
    , m_after(std::move(after))
{
    setText(text);
}

void EditDefinitionCommand::apply(const SubmodelDefinition& definition)
{
    Project project = m_document.project();
    for (SubmodelDefinition& d : project.submodels)
        if (d.name == definition.name)
            d = definition;
    m_document.replaceProject(std::move(project));
}

void EditDefinitionCommand::redo()
{
    apply(m_after);
}

void EditDefinitionCommand::undo()
{
    apply(m_before);
}

} // namespace paynter::widgets
