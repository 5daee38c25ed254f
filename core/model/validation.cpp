#include "core/model/validation.h"

#include "core/model/graph_index.h"
#include "core/model/limits.h"

#include <QSet>

namespace paynter {

namespace {

    const QStringList kSensorQuantities = { QStringLiteral("effort"), QStringLiteral("flow"),
        QStringLiteral("effort_integral"), QStringLiteral("flow_integral"), QStringLiteral("state") };

    void checkPorts(const Graph& graph, const GraphIndex& index, const Element& element, Diagnostics& out)
    {
        const auto where = describeElement(element);
        const auto info = kindInfo(element.kind);
        QMap<QString, int> perPort;
        for (BondId bondId : index.bondsOf(element.id)) {
            const Bond& b = *graph.bond(bondId);
            if (b.from.element == element.id)
                perPort[b.from.port] += 1;
            if (b.to.element == element.id)
                perPort[b.to.port] += 1;
        }
        switch (info.ports) {
        case PortArity::None:
            if (!perPort.isEmpty())
                out.error(where, QStringLiteral("a signal block cannot take power bonds"));
            break;
        case PortArity::OnePort:
            if (perPort.value(QStringLiteral("p")) == 0)
                out.error(where, QStringLiteral("port p is not connected"));
            else if (perPort.value(QStringLiteral("p")) > 1)
                out.error(where,
                    QStringLiteral("port p has %1 bonds; a %2 takes exactly one")
                        .arg(perPort.value(QStringLiteral("p")))
                        .arg(info.displayName));
            break;
        case PortArity::TwoPort:
            for (const auto& port : { QStringLiteral("p1"), QStringLiteral("p2") }) {
                const int n = perPort.value(port);
                if (n == 0)
                    out.error(where, QStringLiteral("port %1 is not connected").arg(port));
                else if (n > 1)
                    out.error(
                        where, QStringLiteral("port %1 has %2 bonds; it takes exactly one").arg(port).arg(n));
            }
            break;
        case PortArity::Junction:
            if (perPort.isEmpty())
                out.error(where, QStringLiteral("junction has no bonds"));
            break;
        case PortArity::Named:
            return; // the definition names the ports; flattening checks them
        }
        for (auto it = perPort.begin(); it != perPort.end(); ++it)
            if (!portNames(element.kind).contains(it.key()))
                out.error(where, QStringLiteral("has no port '%1'").arg(it.key()));
    }

    void checkSignals(const Graph& graph, const Element& element, Diagnostics& out)
    {
        const auto where = describeElement(element);
        const auto info = kindInfo(element.kind);
        const int n = static_cast<int>(element.inputs.size());
        if (info.signalInputs >= 0 && n != info.signalInputs)
            out.error(where,
                QStringLiteral("needs %1 signal input%2, has %3")
                    .arg(info.signalInputs)
                    .arg(info.signalInputs == 1 ? QString() : QStringLiteral("s"))
                    .arg(n));
        if (info.signalInputs < 0 && n == 0 && !isSubmodelInstance(element.kind))
            out.error(where, QStringLiteral("needs at least one signal input"));
        for (ElementId input : element.inputs) {
            const Element* source = graph.element(input);
            if (!source)
                out.error(
                    where, QStringLiteral("signal input refers to missing element id %1").arg(input.value));
            else if (!kindInfo(source->kind).hasSignalOutput)
                out.error(where, QStringLiteral("signal input '%1' is not a signal block").arg(source->name));
        }
        if (element.kind == ElementKind::Sum) {
            const QString signs = element.settings.value(QStringLiteral("signs"));
            if (!signs.isEmpty()
                && (signs.size() != n
                    || QString(signs).remove(QLatin1Char('+')).remove(QLatin1Char('-')).size() != 0))
                out.error(where,
                    QStringLiteral("setting 'signs' must be one '+' or '-' per input, got '%1'").arg(signs));
        }
        if (element.kind == ElementKind::Chirp) {
            const QString mode = element.settings.value(QStringLiteral("mode"), QStringLiteral("linear"));
            if (mode != QLatin1String("linear") && mode != QLatin1String("log"))
                out.error(
                    where, QStringLiteral("setting 'mode' must be 'linear' or 'log', got '%1'").arg(mode));
        }
        if (element.kind == ElementKind::Table) {
            if (element.table.empty())
                out.error(where, QStringLiteral("table has no points"));
            for (std::size_t i = 1; i < element.table.size(); ++i)
                if (!(element.table[i].first > element.table[i - 1].first)) {
                    out.error(where, QStringLiteral("table times must increase (row %1)").arg(i + 1));
                    break;
                }
        }
        if (element.kind == ElementKind::Sensor) {
            const QString quantity = element.settings.value(QStringLiteral("quantity"));
            if (!kSensorQuantities.contains(quantity))
                out.error(where,
                    QStringLiteral("setting 'quantity' must be one of %1, got '%2'")
                        .arg(kSensorQuantities.join(QStringLiteral(", ")), quantity));
            if (element.settings.value(QStringLiteral("of")).isEmpty())
                out.error(
                    where, QStringLiteral("setting 'of' must name the element, port or bond to measure"));
        }
    }

} // namespace

namespace {

    // [A-Za-z_][A-Za-z0-9_]* by hand: a regular expression per name showed in profiles of
    // 100,000-element models (bench/, row 3).
    bool isIdentifier(QStringView name)
    {
        if (name.isEmpty() || name.size() > limits::kMaxNameLength)
            return false;
        for (qsizetype i = 0; i < name.size(); ++i) {
            const char16_t c = name[i].unicode();
            const bool letter = (c >= u'A' && c <= u'Z') || (c >= u'a' && c <= u'z') || c == u'_';
            if (!letter && (i == 0 || c < u'0' || c > u'9'))
                return false;
        }
        return true;
    }

} // namespace

bool isValidName(const QString& name)
{
    return isIdentifier(name);
}

// Flattened submodels name their elements "instance.inner.name"; each segment is a name.
bool isValidHierarchicalName(const QString& name)
{
    if (name.isEmpty())
        return false;
    for (const QStringView segment : QStringView(name).split(QLatin1Char('.')))
        if (!isIdentifier(segment))
            return false;
    return true;
}

Subject describeElement(const Element& element)
{
    return Subject::element(element.name);
}

Subject bondSubject(const Graph& graph, const Bond& bond)
{
    const Element* from = graph.element(bond.from.element);
    const Element* to = graph.element(bond.to.element);
    const QString label = bond.name.isEmpty() ? QString::number(bond.id.value) : bond.name;
    return Subject::bond(label,
        QStringLiteral("%1 -> %2")
            .arg(from ? from->name : QStringLiteral("?"), to ? to->name : QStringLiteral("?")));
}

QString describeBond(const Graph& graph, const Bond& bond)
{
    return bondSubject(graph, bond).text();
}

Diagnostics validateStructure(const Graph& graph)
{
    Diagnostics out;
    const GraphIndex index(graph);
    QSet<QString> names;
    for (const auto& [id, element] : graph.elements) {
        if (!isValidHierarchicalName(element.name))
            out.error(QStringLiteral("element %1").arg(id.value),
                QStringLiteral(
                    "name '%1' is not valid: use letters, digits and '_', not starting with a digit")
                    .arg(element.name));
        else if (names.contains(element.name))
            out.error(describeElement(element), QStringLiteral("name is used by another element"));
        names.insert(element.name);
        checkPorts(graph, index, element, out);
        checkSignals(graph, element, out);
        if (!element.law.isEmpty() && element.kind != ElementKind::C && element.kind != ElementKind::I
            && element.kind != ElementKind::R)
            out.error(
                describeElement(element), QStringLiteral("only C, I and R elements take a nonlinear law"));
    }
    for (const auto& [id, bond] : graph.bonds) {
        if (!graph.element(bond.from.element) || !graph.element(bond.to.element))
            out.error(
                Subject::bond(QString::number(id.value)), QStringLiteral("refers to a missing element"));
        else if (bond.from.element == bond.to.element)
            out.error(bondSubject(graph, bond), QStringLiteral("connects an element to itself"));
    }
    if (graph.bonds.empty() && !graph.elements.empty()) {
        bool anyPower = false;
        for (const auto& [id, element] : graph.elements)
            anyPower = anyPower || !isSignalBlock(element.kind);
        if (anyPower)
            out.error(QStringLiteral("bonds"), QStringLiteral("the graph has elements but no bonds"));
    }
    return out;
}

} // namespace paynter
