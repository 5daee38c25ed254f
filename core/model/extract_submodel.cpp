#include "core/model/extract_submodel.h"

#include "core/expression/calculus.h"
#include "core/expression/parser.h"
#include "core/model/rename.h"
#include "core/model/validation.h"
#include "core/units/unit.h"
#include "core/util/text.h"

#include <QHash>
#include <QLocale>
#include <QRegularExpression>
#include <QSet>

#include <algorithm>
#include <limits>
#include <map>
#include <optional>
#include <set>

namespace paynter {

namespace {

    using text::quoted;
    QString elementAt(const QString& name)
    {
        return QStringLiteral("element %1").arg(quoted(name));
    }

    // The names in an expression; text that does not parse has none (the checker reports it).
    std::set<QString> namesIn(const QString& expression)
    {
        if (expression.trimmed().isEmpty())
            return {};
        const auto parsed = expr::parse(expression);
        return parsed ? expr::symbolNames(*parsed) : std::set<QString> {};
    }

    // The names on the right of a law "e = R*f*abs(f)" (its left names a port variable); the
    // '=' is the first one that is not part of ==, <=, >= or !=.
    std::set<QString> namesInLaw(const QString& law)
    {
        for (qsizetype i = 0; i < law.size(); ++i) {
            if (law[i] != u'=')
                continue;
            const QChar before = i > 0 ? law[i - 1] : QChar();
            const QChar after = i + 1 < law.size() ? law[i + 1] : QChar();
            if (after == u'=' || before == u'=' || before == u'<' || before == u'>' || before == u'!')
                continue;
            return namesIn(law.mid(i + 1));
        }
        return {};
    }

    // A name for `wanted` that `taken` does not hold yet ("J1", then "J1_2", "J1_3").
    QString uniqueName(const QString& wanted, QSet<QString>& taken)
    {
        QString name = wanted;
        for (int n = 2; taken.contains(name); ++n)
            name = QStringLiteral("%1_%2").arg(wanted).arg(n);
        taken.insert(name);
        return name;
    }

    class Extractor {
    public:
        Extractor(const Project& project, const std::vector<ElementId>& selection,
            const QString& definitionName, ElementId instanceId)
            : m_project(project)
            , m_selection(selection.begin(), selection.end())
            , m_definitionName(definitionName)
            , m_instanceId(instanceId.valid() ? instanceId : project.graph.nextElementId())
        {
        }

        Result<SubmodelExtraction> run()
        {
            checkRequest();
            if (m_errors.hasErrors())
                return m_errors;
            const Graph& graph = m_project.graph;
            for (const auto& [id, bond] : graph.bonds) {
                const bool from = m_selection.contains(bond.from.element);
                const bool to = m_selection.contains(bond.to.element);
                if (from && to)
                    m_movedBonds.insert(id);
                else if (from || to)
                    m_crossingBonds.push_back(id);
            }
            checkSensorsInside();
            checkOwnPorts();
            if (m_errors.hasErrors())
                return m_errors;

            m_result = m_project;
            m_definition.name = m_definitionName;
            m_definition.description = QStringLiteral("made from %1 elements of %2")
                                           .arg(m_selection.size())
                                           .arg(quoted(m_project.name));
            for (const ElementId id : m_selection)
                m_definition.graph.elements.emplace(id, graph.elements.at(id));
            for (const BondId id : m_movedBonds)
                m_definition.graph.bonds.emplace(id, graph.bonds.at(id));

            m_instance.id = m_instanceId;
            m_instance.kind = ElementKind::Submodel;
            m_instance.name = instanceName();
            m_instance.position = selectionCentre();
            m_instance.settings.insert(kDefinitionSetting, m_definitionName);

            makePowerPorts();
            makeInputPorts();
            makeOutputPorts();
            if (m_errors.hasErrors())
                return m_errors;
            copyParameters();
            if (m_errors.hasErrors())
                return m_errors;

            for (const ElementId id : m_selection)
                m_result.graph.elements.erase(id);
            for (const BondId id : m_movedBonds)
                m_result.graph.bonds.erase(id);
            rewriteOuterReferences();
            m_result.graph.elements.emplace(m_instance.id, m_instance);
            m_result.submodels.push_back(std::move(m_definition));
            std::vector<std::pair<QString, QString>> renamed;
            for (const ElementId id : m_selection) {
                const QString& name = m_project.graph.elements.at(id).name;
                renamed.emplace_back(name, m_instance.name + QLatin1Char('.') + name);
            }
            return SubmodelExtraction { std::move(m_result), m_instanceId, std::move(renamed) };
        }

    private:
        void checkRequest()
        {
            const QString where = QStringLiteral("submodel %1").arg(quoted(m_definitionName));
            if (m_selection.empty())
                m_errors.error(where,
                    QStringLiteral("nothing is selected; select the elements the submodel is to hold"));
            if (!isValidName(m_definitionName))
                m_errors.error(where,
                    QStringLiteral("invalid name: expected an identifier (a letter or '_' followed by "
                                   "letters, digits or '_')"));
            if (m_project.submodel(m_definitionName))
                m_errors.error(
                    where, QStringLiteral("the project has a submodel definition of that name already"));
            for (const ElementId id : m_selection)
                if (!m_project.graph.element(id))
                    m_errors.error(QStringLiteral("element %1").arg(id.value),
                        QStringLiteral("is not in the main graph"));
            if (m_project.graph.element(m_instanceId))
                m_errors.error(
                    where, QStringLiteral("the id %1 for the instance is taken").arg(m_instanceId.value));
        }

        // What a sensor's "of" ("C1", "TF1.p2", a bond's name, "b3") measures lies inside.
        std::optional<bool> measuresInside(const QString& of) const
        {
            static const QRegularExpression bondId(QStringLiteral("^b([0-9]+)$"));
            const QString first = of.section(QLatin1Char('.'), 0, 0);
            const Graph& graph = m_project.graph;
            if (const Element* e = graph.elementByName(first))
                return m_selection.contains(e->id);
            if (const Bond* b = graph.bondByName(first))
                return m_movedBonds.contains(b->id);
            if (const auto match = bondId.match(first); match.hasMatch()) {
                const BondId id { match.captured(1).toUInt() };
                if (graph.bond(id))
                    return m_movedBonds.contains(id);
            }
            return std::nullopt; // dangling: the checker reports it wherever the sensor is
        }

        // A sensor measures by name, and no port carries a measurement into a submodel.
        void checkSensorsInside()
        {
            for (const ElementId id : m_selection) {
                const Element& e = m_project.graph.elements.at(id);
                if (e.kind != ElementKind::Sensor)
                    continue;
                const QString of = e.settings.value(QStringLiteral("of"));
                if (measuresInside(of) == false)
                    m_errors.error(elementAt(e.name),
                        QStringLiteral(
                            "the sensor measures %1, which stays outside the selection (a bond crossing the "
                            "border stays "
                            "outside too); select what it measures as well, or leave the sensor out")
                            .arg(quoted(of)));
            }
        }

        void checkOwnPorts()
        {
            for (const SubmodelPort& port : m_project.ports)
                if (const Element* e = m_project.graph.elementByName(port.element);
                    e && m_selection.contains(e->id))
                    m_errors.error(elementAt(e->name),
                        QStringLiteral("the project's port %1 leads to it; a port of the main graph cannot "
                                       "lead into a submodel instance")
                            .arg(quoted(port.name)));
        }

        QString instanceName() const
        {
            QSet<QString> taken;
            for (const auto& [id, element] : m_project.graph.elements)
                taken.insert(element.name);
            return uniqueName(m_definitionName, taken);
        }

        QPointF selectionCentre() const
        {
            double left = std::numeric_limits<double>::infinity(), right = -left, top = left, bottom = -left;
            for (const ElementId id : m_selection) {
                const QPointF p = m_project.graph.elements.at(id).position;
                left = std::min(left, p.x());
                right = std::max(right, p.x());
                top = std::min(top, p.y());
                bottom = std::max(bottom, p.y());
            }
            return { (left + right) / 2, (top + bottom) / 2 };
        }

        // One port per crossing bond; its outer end moves to the instance.
        void makePowerPorts()
        {
            for (const BondId id : m_crossingBonds) {
                Bond& bond = m_result.graph.bonds.at(id);
                PortRef& inner = m_selection.contains(bond.from.element) ? bond.from : bond.to;
                const Element& element = m_project.graph.elements.at(inner.element);
                SubmodelPort port;
                port.kind = PortKind::Power;
                port.element = element.name;
                const PortArity arity = kindInfo(element.kind).ports;
                if (arity == PortArity::TwoPort || arity == PortArity::Named)
                    port.port = inner.port;
                port.name = uniqueName(
                    port.port.isEmpty() ? element.name : element.name + QLatin1Char('_') + port.port,
                    m_portNames);
                inner = PortRef { m_instanceId, port.name };
                m_definition.ports.push_back(std::move(port));
            }
        }

        // An outer block read inside: an input port, led to a constant block of its name
        // that the moved readers read instead.
        void makeInputPorts()
        {
            std::map<ElementId, ElementId> constantFor; // outer block -> its constant inside
            std::vector<Element> constants;
            ElementId nextInner
                = m_project.graph.nextElementId(); // free in the definition, which holds a part of the graph
            for (auto& [id, reader] : m_definition.graph.elements)
                for (ElementId& input : reader.inputs) {
                    if (m_selection.contains(input))
                        continue;
                    const Element* source = m_project.graph.element(input);
                    if (!source)
                        continue; // a dangling input stays dangling; the checker reports it
                    if (isSubmodelInstance(source->kind)) {
                        m_errors.error(elementAt(reader.name),
                            QStringLiteral("it reads the output of instance %1 outside the selection; an "
                                           "input port cannot pass on the "
                                           "choice of that instance's output; select %1 as well, or leave "
                                           "this element out")
                                .arg(quoted(source->name)));
                        continue;
                    }
                    auto constant = constantFor.find(input);
                    if (constant == constantFor.end()) {
                        Element block;
                        block.id = nextInner;
                        nextInner = ElementId { nextInner.value + 1 };
                        block.kind = ElementKind::Constant;
                        block.name = source->name;
                        block.position = source->position;
                        constants.push_back(block);
                        constant = constantFor.emplace(input, block.id).first;
                        m_definition.ports.push_back({ uniqueName(source->name, m_portNames), PortKind::Input,
                            QString(), source->name, QString(),
                            QStringLiteral("the signal %1 of the enclosing graph")
                                .arg(quoted(source->name)) });
                        m_instance.inputs.push_back(input);
                    }
                    input = constant->second;
                }
            for (Element& block : constants)
                m_definition.graph.elements.emplace(block.id, std::move(block));
        }

        // An inner block read outside: an output port of its name; the readers read the
        // instance, naming the port when there are several.
        void makeOutputPorts()
        {
            std::map<ElementId, QString> portFor;
            struct Reading {
                ElementId reader;
                std::size_t input; // index into the reader's inputs
                QString port;
            };
            std::vector<Reading> readings;
            for (auto& [id, reader] : m_result.graph.elements) {
                if (m_selection.contains(id))
                    continue;
                for (std::size_t k = 0; k < reader.inputs.size(); ++k) {
                    const ElementId input = reader.inputs[k];
                    if (!m_selection.contains(input))
                        continue;
                    const Element& source = m_project.graph.elements.at(input);
                    if (isSubmodelInstance(source.kind)) {
                        m_errors.error(elementAt(reader.name),
                            QStringLiteral("it reads the output of instance %1 inside the selection; an "
                                           "output port cannot pass on the "
                                           "choice of that instance's output; select this element as well, "
                                           "or leave %1 out")
                                .arg(quoted(source.name)));
                        continue;
                    }
                    if (!portFor.contains(input)) {
                        const QString name = uniqueName(source.name, m_portNames);
                        portFor.emplace(input, name);
                        m_definition.ports.push_back(
                            { name, PortKind::Output, QString(), source.name, QString(), QString() });
                    }
                    reader.inputs[k] = m_instanceId;
                    readings.push_back({ id, k, portFor.at(input) });
                }
            }
            if (portFor.size() < 2)
                return;
            for (const Reading& r : readings)
                m_result.graph.elements.at(r.reader).settings.insert(inputSourcePortKey(r.input), r.port);
        }

        // The globals the moved elements use, directly or through other globals.
        void copyParameters()
        {
            QHash<QString, std::size_t> global;
            for (std::size_t i = 0; i < m_project.parameters.size(); ++i)
                global.insert(m_project.parameters[i].name, i);
            QStringList pending;
            for (const ElementId id : m_selection) {
                const Element& e = m_project.graph.elements.at(id);
                for (const QString& expression : e.parameters)
                    for (const QString& name : namesIn(expression))
                        pending << name;
                for (const QString& name : namesInLaw(e.law))
                    pending << name;
            }
            std::set<std::size_t> used;
            while (!pending.isEmpty()) {
                const auto entry = global.constFind(pending.takeLast());
                if (entry == global.constEnd() || !used.insert(*entry).second)
                    continue;
                for (const QString& name : namesIn(m_project.parameters[*entry].expression))
                    pending << name;
            }
            for (const std::size_t i : used) {
                params::Parameter copy = m_project.parameters[i];
                // The scatter belongs to the global; the copy follows it through the override.
                copy.tolerance = 0.0;
                copy.toleranceIsRelative = true;
                copy.distribution = params::Distribution::Uniform;
                inSiUnit(copy);
                m_definition.parameters.push_back(copy);
                m_instance.parameters.insert(copy.name, copy.name);
            }
        }

        // An entry's numbers are in its unit, but a name in its formula contributes an SI
        // value: the override "L" fits only an entry in SI units. So a copy of a global in
        // mH states its default in H ("100" mH becomes "0.1" H), as the same value.
        void inSiUnit(params::Parameter& parameter)
        {
            if (parameter.unit.isEmpty())
                return;
            const auto unit = units::parse(parameter.unit);
            if (!unit) {
                m_errors.error(QStringLiteral("parameter %1").arg(quoted(parameter.name)),
                    QStringLiteral("its unit %1 is not known, so the submodel cannot take its value")
                        .arg(quoted(parameter.unit)));
                return;
            }
            if (unit->scale == 1.0)
                return;
            const QString scale = QString::number(unit->scale, 'g', QLocale::FloatingPointShortest);
            bool plainNumber = false;
            const double number = parameter.expression.trimmed().toDouble(&plainNumber);
            parameter.expression = plainNumber
                ? QString::number(number * unit->scale, 'g', QLocale::FloatingPointShortest)
                : QStringLiteral("(%1)*%2").arg(parameter.expression, scale);
            parameter.unit = units::format(unit->dimension);
        }

        // Outside, a moved element or bond is now "instance.name".
        void rewriteOuterReferences()
        {
            const QString prefix = m_instance.name + QLatin1Char('.');
            for (const ElementId id : m_selection) {
                const QString& name = m_project.graph.elements.at(id).name;
                rewriteElementReferences(m_result, name, prefix + name);
            }
            for (const BondId id : m_movedBonds) {
                Bond& bond = m_definition.graph.bonds.at(id);
                if (!bond.name.isEmpty()) {
                    rewriteElementReferences(m_result, bond.name, prefix + bond.name);
                    continue;
                }
                // An unnamed bond is known outside as "b<id>"; inside the instance it needs a
                // name to be found by.
                const QString byId = QStringLiteral("b%1").arg(id.value);
                if (refersTo(m_result, byId) && !m_definition.graph.bondByName(byId)) {
                    bond.name = byId;
                    rewriteElementReferences(m_result, byId, prefix + byId);
                }
            }
        }

        static bool refersTo(const Project& project, const QString& name)
        {
            const auto names = [&](const QString& quantity) {
                return quantity == name || quantity.startsWith(name + QLatin1Char('.'));
            };
            for (const OutputSpec& o : project.outputs)
                if (names(o.quantity))
                    return true;
            for (const auto& [id, e] : project.graph.elements)
                if (e.kind == ElementKind::Sensor && names(e.settings.value(QStringLiteral("of"))))
                    return true;
            return false;
        }

        const Project& m_project;
        std::set<ElementId> m_selection;
        QString m_definitionName;
        ElementId m_instanceId;
        Diagnostics m_errors;
        std::set<BondId> m_movedBonds;
        std::vector<BondId> m_crossingBonds;
        Project m_result;
        SubmodelDefinition m_definition;
        Element m_instance;
        QSet<QString> m_portNames; // of the definition's ports, so far
    };

} // namespace

Result<SubmodelExtraction> extractSubmodel(const Project& project, const std::vector<ElementId>& selection,
    const QString& definitionName, ElementId instanceId)
{
    return Extractor(project, selection, definitionName, instanceId).run();
}

} // namespace paynter
