#include "core/model/document.h"

#include "core/io/project_file.h"
#include "core/model/limits.h"
#include "core/model/rename.h"
#include "core/model/validation.h"

#include <QSet>

#include <algorithm>
#include <cmath>
#include <utility>

namespace paynter {

namespace {

    bool isFinite(QPointF p)
    {
        return std::isfinite(p.x()) && std::isfinite(p.y());
    }

    // The same rules the file reader applies, so an accepted edit can always be saved and opened.
    template <typename Item, typename NameOf>
    bool namesNonEmptyAndUnique(const std::vector<Item>& items, NameOf nameOf)
    {
        QSet<QString> seen;
        for (const Item& item : items) {
            const QString name = nameOf(item);
            if (name.isEmpty() || name.size() > limits::kMaxNameLength || seen.contains(name))
                return false;
            seen.insert(name);
        }
        return true;
    }

    bool keysNonEmpty(const QMap<QString, QString>& map)
    {
        return std::none_of(map.keyBegin(), map.keyEnd(), [](const QString& key) { return key.isEmpty(); });
    }

    bool parametersValid(const std::vector<params::Parameter>& parameters)
    {
        return namesNonEmptyAndUnique(parameters, [](const params::Parameter& p) { return p.name; });
    }

    bool outputsValid(const std::vector<OutputSpec>& outputs)
    {
        return namesNonEmptyAndUnique(outputs, [](const OutputSpec& o) { return o.name; })
            && std::none_of(
                outputs.begin(), outputs.end(), [](const OutputSpec& o) { return o.quantity.isEmpty(); });
    }

    bool experimentValid(const Experiment& e)
    {
        const SolverSettings& s = e.solver;
        constexpr long kMaxCount = 1L << 53; // counts are stored as JSON doubles
        const auto finite = [](double v) { return std::isfinite(v); };
        return !e.kind.isEmpty() && finite(e.start) && finite(e.stop) && finite(e.outputInterval)
            && finite(s.relTol) && finite(s.absTol) && finite(s.maxStep) && s.maxSteps >= 1
            && s.maxSteps <= kMaxCount && s.rk4Substeps >= 1 && keysNonEmpty(e.parameters);
    }

    bool experimentsValid(const std::vector<Experiment>& experiments)
    {
        return namesNonEmptyAndUnique(experiments, [](const Experiment& e) { return e.name; })
            && std::all_of(experiments.begin(), experiments.end(), experimentValid);
    }

    bool tableValid(const std::vector<std::pair<double, double>>& table)
    {
        for (std::size_t i = 0; i < table.size(); ++i) {
            if (!std::isfinite(table[i].first) || !std::isfinite(table[i].second))
                return false;
            if (i > 0 && !(table[i].first > table[i - 1].first))
                return false;
        }
        return true;
    }

} // namespace

Document::Document(Project project, QObject* parent)
    : QObject(parent)
    , m_project(std::move(project))
{
    m_nextElementId = m_project.graph.nextElementId().value;
    m_nextBondId = m_project.graph.nextBondId().value;
}

Result<std::unique_ptr<Document>> Document::open(const QString& path)
{
    auto opened = io::openProjectForEditing(path);
    if (!opened)
        return opened.errors();
    auto document = std::make_unique<Document>(std::move(opened->project));
    document->m_filePath = path;
    document->m_savedText = std::move(opened->text);
    // An upgraded file differs from what is on disk until it is saved (its backup is kept).
    document->m_modified = opened->fileVersion < io::kFormatVersion;
    return document;
}

std::unique_ptr<Document> Document::recovered(Project project, const QString& path)
{
    auto document = std::make_unique<Document>(std::move(project));
    document->m_filePath = path;
    document->m_savedText = io::readProjectText(path);
    document->m_modified = true;
    return document;
}

Diagnostics Document::save(const QString& path)
{
    QByteArray written;
    Diagnostics errors = io::saveProjectFile(m_project, path, savedText(), &written);
    if (errors.hasErrors())
        return errors;
    m_filePath = path;
    m_savedText = io::ProjectText { std::move(written), m_project };
    setModified(false);
    return errors;
}

void Document::setModified(bool modified)
{
    if (m_modified == modified)
        return;
    m_modified = modified;
    Q_EMIT modifiedChanged(modified);
}

void Document::changedModel()
{
    setModified(true);
    Q_EMIT modelChanged();
}

void Document::elementChangedInModel(ElementId id, ElementChange change)
{
    Q_EMIT elementChanged(id, change);
    changedModel();
}

Element* Document::findElement(ElementId id)
{
    const auto it = m_project.graph.elements.find(id);
    return it == m_project.graph.elements.end() ? nullptr : &it->second;
}

Bond* Document::findBond(BondId id)
{
    const auto it = m_project.graph.bonds.find(id);
    return it == m_project.graph.bonds.end() ? nullptr : &it->second;
}

bool Document::nameIsFree(const QString& name, ElementId except) const
{
    const Element* owner = m_project.graph.elementByName(name);
    return owner == nullptr || owner->id == except;
}

bool Document::bondNameIsFree(const QString& name, BondId except) const
{
    const Bond* owner = m_project.graph.bondByName(name);
    return owner == nullptr || owner->id == except;
}

bool Document::inputsExist(const std::vector<ElementId>& inputs) const
{
    return std::all_of(inputs.begin(), inputs.end(),
        [this](ElementId input) { return m_project.graph.element(input) != nullptr; });
}

bool Document::resolvePort(PortRef& end) const
{
    const Element* element = m_project.graph.element(end.element);
    if (!element)
        return false;
    // An instance's ports are its definition's, which may live in a library file the core
    // does not read here: any name is kept, and flattening reports an unknown one.
    if (kindInfo(element->kind).ports == PortArity::Named)
        return isValidName(end.port);
    const QStringList ports = portNames(element->kind);
    if (end.port.isEmpty() && ports.size() == 1)
        end.port = ports.front();
    return ports.contains(end.port);
}

// ---- elements ----

ElementId Document::nextElementId() const
{
    return ElementId { std::max(m_nextElementId, m_project.graph.nextElementId().value) };
}

BondId Document::nextBondId() const
{
    return BondId { std::max(m_nextBondId, m_project.graph.nextBondId().value) };
}

ElementId Document::addElement(Element element)
{
    if (!element.id.valid())
        element.id = ElementId { std::max(m_nextElementId, m_project.graph.nextElementId().value) };
    if (m_project.graph.element(element.id) || !isValidName(element.name)
        || !nameIsFree(element.name, ElementId {}) || !inputsExist(element.inputs)
        || !isFinite(element.position) || !keysNonEmpty(element.parameters) || !keysNonEmpty(element.settings)
        || !tableValid(element.table))
        return ElementId {};
    const ElementId id = element.id;
    m_nextElementId = std::max(m_nextElementId, id.value + 1);
    m_project.graph.elements.emplace(id, std::move(element));
    Q_EMIT elementAdded(id);
    changedModel();
    return id;
}

bool Document::removeElement(ElementId id)
{
    if (!m_project.graph.element(id))
        return false;
    for (const BondId bondId : m_project.graph.bondsOf(id)) {
        m_project.graph.bonds.erase(bondId);
        Q_EMIT bondRemoved(bondId);
    }
    for (auto& [otherId, other] : m_project.graph.elements) {
        if (otherId == id)
            continue;
        if (std::find(other.inputs.begin(), other.inputs.end(), id) == other.inputs.end())
            continue;
        // The instance output each remaining input reads moves with it.
        std::vector<ElementId> sources;
        std::vector<QString> ports;
        const std::vector<QString> before = other.inputSourcePorts();
        for (std::size_t k = 0; k < other.inputs.size(); ++k)
            if (other.inputs[k] != id) {
                sources.push_back(other.inputs[k]);
                ports.push_back(before[k]);
            }
        other.setInputs(std::move(sources), ports);
        Q_EMIT elementChanged(otherId, ElementChange::Inputs);
    }
    m_project.graph.elements.erase(id);
    Q_EMIT elementRemoved(id);
    changedModel();
    return true;
}

bool Document::setElementName(ElementId id, const QString& name)
{
    Element* element = findElement(id);
    if (!element || element->name == name || !isValidName(name) || !nameIsFree(name, id))
        return false;
    element->name = name;
    elementChangedInModel(id, ElementChange::Name);
    return true;
}

Diagnostics Document::renameElement(ElementId id, const QString& name)
{
    return adoptRenamed(paynter::renameElement(m_project, id, name));
}

Diagnostics Document::renameParameter(const QString& from, const QString& to)
{
    return adoptRenamed(paynter::renameParameter(m_project, from, to));
}

Diagnostics Document::renameOutput(const QString& from, const QString& to)
{
    return adoptRenamed(paynter::renameOutput(m_project, from, to));
}

Diagnostics Document::renamePort(const QString& definition, const QString& from, const QString& to)
{
    return adoptRenamed(paynter::renamePort(m_project, definition, from, to));
}

Diagnostics Document::adoptRenamed(Result<Project> renamed)
{
    if (!renamed)
        return renamed.errors();
    Project next = std::move(renamed).value();
    std::vector<std::pair<ElementId, ElementChange>> changes;
    for (const auto& [id, element] : next.graph.elements) {
        const Element& old = m_project.graph.elements.at(id);
        if (old.name != element.name)
            changes.emplace_back(id, ElementChange::Name);
        if (old.parameters != element.parameters)
            changes.emplace_back(id, ElementChange::Parameters);
        if (old.law != element.law)
            changes.emplace_back(id, ElementChange::Law);
        if (old.settings != element.settings)
            changes.emplace_back(id, ElementChange::Settings);
    }
    std::vector<BondId> bonds;
    for (const auto& [id, bond] : next.graph.bonds)
        if (!(m_project.graph.bonds.at(id) == bond))
            bonds.push_back(id);
    const bool parameters = next.parameters != m_project.parameters;
    const bool outputs = next.outputs != m_project.outputs;
    const bool experiments = next.experiments != m_project.experiments;
    m_project = std::move(next);
    for (const auto& [id, change] : changes)
        Q_EMIT elementChanged(id, change);
    for (const BondId id : bonds)
        Q_EMIT bondChanged(id);
    if (parameters)
        Q_EMIT parametersChanged();
    if (outputs)
        Q_EMIT outputsChanged();
    if (experiments)
        Q_EMIT experimentsChanged();
    changedModel();
    return {};
}

bool Document::replaceProject(Project project)
{
    if (project == m_project)
        return false;
    Project old = std::exchange(m_project, std::move(project));
    const Graph& now = m_project.graph;
    m_nextElementId = std::max(m_nextElementId, now.nextElementId().value);
    m_nextBondId = std::max(m_nextBondId, now.nextBondId().value);
    for (const auto& [id, bond] : old.graph.bonds)
        if (!now.bond(id))
            Q_EMIT bondRemoved(id);
    for (const auto& [id, element] : old.graph.elements)
        if (!now.element(id))
            Q_EMIT elementRemoved(id);
    for (const auto& [id, element] : now.elements)
        if (!old.graph.element(id))
            Q_EMIT elementAdded(id);
    for (const auto& [id, bond] : now.bonds)
        if (!old.graph.bond(id))
            Q_EMIT bondAdded(id);
    for (const auto& [id, element] : now.elements) {
        const Element* before = old.graph.element(id);
        if (!before)
            continue;
        if (before->name != element.name)
            Q_EMIT elementChanged(id, ElementChange::Name);
        if (before->position.x() != element.position.x() || before->position.y() != element.position.y())
            Q_EMIT elementChanged(id, ElementChange::Position);
        if (before->parameters != element.parameters)
            Q_EMIT elementChanged(id, ElementChange::Parameters);
        if (before->law != element.law)
            Q_EMIT elementChanged(id, ElementChange::Law);
        if (before->inputs != element.inputs)
            Q_EMIT elementChanged(id, ElementChange::Inputs);
        if (before->settings != element.settings)
            Q_EMIT elementChanged(id, ElementChange::Settings);
        if (before->notes != element.notes)
            Q_EMIT elementChanged(id, ElementChange::Notes);
    }
    for (const auto& [id, bond] : now.bonds)
        if (const Bond* before = old.graph.bond(id); before && !(*before == bond))
            Q_EMIT bondChanged(id);
    if (old.parameters != m_project.parameters)
        Q_EMIT parametersChanged();
    if (old.outputs != m_project.outputs)
        Q_EMIT outputsChanged();
    if (old.experiments != m_project.experiments)
        Q_EMIT experimentsChanged();
    if (old.ui != m_project.ui)
        Q_EMIT uiChanged();
    changedModel();
    return true;
}

bool Document::setElementPosition(ElementId id, QPointF position)
{
    Element* element = findElement(id);
    // Exact comparison: QPointF's fuzzy operator== would swallow tiny but deliberate moves.
    if (!element || !isFinite(position)
        || (element->position.x() == position.x() && element->position.y() == position.y()))
        return false;
    element->position = position;
    Q_EMIT elementChanged(id, ElementChange::Position);
    setModified(true); // a position cannot change the equations, so no modelChanged()
    return true;
}

bool Document::setElementParameter(ElementId id, const QString& name, const QString& expression)
{
    Element* element = findElement(id);
    if (!element || name.isEmpty())
        return false;
    const auto it = element->parameters.find(name);
    if (expression.isEmpty()) {
        if (it == element->parameters.end())
            return false;
        element->parameters.erase(it);
    } else {
        if (it != element->parameters.end() && it.value() == expression)
            return false;
        element->parameters.insert(name, expression);
    }
    elementChangedInModel(id, ElementChange::Parameters);
    return true;
}

bool Document::setElementLaw(ElementId id, const QString& law)
{
    Element* element = findElement(id);
    if (!element || element->law == law)
        return false;
    element->law = law;
    elementChangedInModel(id, ElementChange::Law);
    return true;
}

bool Document::setElementNotes(ElementId id, const QString& notes)
{
    Element* element = findElement(id);
    if (!element || element->notes == notes || notes.size() > limits::kMaxNotesLength)
        return false;
    element->notes = notes;
    Q_EMIT elementChanged(id, ElementChange::Notes);
    setModified(true); // notes cannot change the equations, so no modelChanged()
    return true;
}

bool Document::setElementInputs(ElementId id, std::vector<ElementId> inputs, std::vector<QString> sourcePorts)
{
    Element* element = findElement(id);
    if (!element || !inputsExist(inputs))
        return false;
    sourcePorts.resize(inputs.size());
    if (element->inputs == inputs && element->inputSourcePorts() == sourcePorts)
        return false;
    element->setInputs(std::move(inputs), sourcePorts);
    elementChangedInModel(id, ElementChange::Inputs);
    return true;
}

bool Document::setElementSetting(ElementId id, const QString& key, const QString& value)
{
    Element* element = findElement(id);
    if (!element || key.isEmpty())
        return false;
    const auto it = element->settings.find(key);
    if (value.isEmpty()) {
        if (it == element->settings.end())
            return false;
        element->settings.erase(it);
    } else {
        if (it != element->settings.end() && it.value() == value)
            return false;
        element->settings.insert(key, value);
    }
    elementChangedInModel(id, ElementChange::Settings);
    return true;
}

// ---- bonds ----

BondId Document::addBond(Bond bond)
{
    if (!bond.id.valid())
        bond.id = BondId { std::max(m_nextBondId, m_project.graph.nextBondId().value) };
    if (m_project.graph.bond(bond.id) || !resolvePort(bond.from) || !resolvePort(bond.to)
        || bond.from.element == bond.to.element)
        return BondId {};
    if (!bond.name.isEmpty() && (!isValidName(bond.name) || !bondNameIsFree(bond.name, BondId {})))
        return BondId {};
    const BondId id = bond.id;
    m_nextBondId = std::max(m_nextBondId, id.value + 1);
    m_project.graph.bonds.emplace(id, std::move(bond));
    Q_EMIT bondAdded(id);
    changedModel();
    return id;
}

bool Document::removeBond(BondId id)
{
    if (m_project.graph.bonds.erase(id) == 0)
        return false;
    Q_EMIT bondRemoved(id);
    changedModel();
    return true;
}

bool Document::setBondName(BondId id, const QString& name)
{
    Bond* bond = findBond(id);
    if (!bond || bond->name == name)
        return false;
    if (!name.isEmpty() && (!isValidName(name) || !bondNameIsFree(name, id)))
        return false;
    bond->name = name;
    Q_EMIT bondChanged(id);
    changedModel();
    return true;
}

bool Document::reverseBond(BondId id)
{
    Bond* bond = findBond(id);
    if (!bond)
        return false; // the ends are always different elements, so a swap always changes it
    std::swap(bond->from, bond->to);
    Q_EMIT bondChanged(id);
    changedModel();
    return true;
}

// ---- parameters, outputs, experiments ----

bool Document::setParameters(std::vector<params::Parameter> parameters)
{
    if (m_project.parameters == parameters || !parametersValid(parameters))
        return false;
    m_project.parameters = std::move(parameters);
    Q_EMIT parametersChanged();
    changedModel();
    return true;
}

bool Document::setParameter(int index, params::Parameter parameter)
{
    if (index < 0 || index >= static_cast<int>(m_project.parameters.size()))
        return false;
    std::vector<params::Parameter> parameters = m_project.parameters;
    parameters[static_cast<std::size_t>(index)] = std::move(parameter);
    return setParameters(std::move(parameters));
}

int Document::addParameter(params::Parameter parameter)
{
    std::vector<params::Parameter> parameters = m_project.parameters;
    parameters.push_back(std::move(parameter));
    if (!setParameters(std::move(parameters)))
        return -1;
    return static_cast<int>(m_project.parameters.size()) - 1;
}

bool Document::removeParameter(int index)
{
    if (index < 0 || index >= static_cast<int>(m_project.parameters.size()))
        return false;
    std::vector<params::Parameter> parameters = m_project.parameters;
    parameters.erase(parameters.begin() + index);
    return setParameters(std::move(parameters));
}

bool Document::setOutputs(std::vector<OutputSpec> outputs)
{
    if (m_project.outputs == outputs || !outputsValid(outputs))
        return false;
    m_project.outputs = std::move(outputs);
    Q_EMIT outputsChanged();
    changedModel();
    return true;
}

bool Document::setExperiments(std::vector<Experiment> experiments)
{
    if (m_project.experiments == experiments || !experimentsValid(experiments))
        return false;
    m_project.experiments = std::move(experiments);
    Q_EMIT experimentsChanged();
    changedModel();
    return true;
}

bool Document::setUi(const QJsonObject& ui)
{
    if (m_project.ui == ui)
        return false;
    m_project.ui = ui;
    Q_EMIT uiChanged();
    setModified(true);
    return true;
}

} // namespace paynter
