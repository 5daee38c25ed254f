#include "core/model/fragment.h"

#include "core/model/submodel.h"

#include <QRegularExpression>

#include <set>

namespace paynter {

namespace {

    // "C1" -> "C2", "C9" -> "C10", "pump" -> "pump_2": the first free name of the series.
    QString freeName(const QString& name, const std::set<QString>& taken)
    {
        if (!taken.count(name))
            return name;
        static const QRegularExpression numbered(QStringLiteral("^(.*?)(\\d+)$"));
        const auto match = numbered.match(name);
        const QString stem = match.hasMatch() ? match.captured(1) : name + QLatin1Char('_');
        for (qlonglong n = match.hasMatch() ? match.captured(2).toLongLong() + 1 : 2;; ++n) {
            const QString candidate = stem + QString::number(n);
            if (!taken.count(candidate))
                return candidate;
        }
    }

} // namespace

Project fragmentOf(const Project& project, const std::vector<ElementId>& elements)
{
    Project fragment;
    fragment.name = project.name;
    const std::set<ElementId> chosen(elements.begin(), elements.end());
    std::set<QString> definitions;
    for (ElementId id : chosen)
        if (const Element* e = project.graph.element(id)) {
            fragment.graph.elements.emplace(id, *e);
            if (isSubmodelInstance(e->kind) && e->settings.contains(kDefinitionSetting))
                definitions.insert(e->settings.value(kDefinitionSetting));
        }
    for (const auto& [id, bond] : project.graph.bonds)
        if (chosen.count(bond.from.element) && chosen.count(bond.to.element))
            fragment.graph.bonds.emplace(id, bond);
    for (const auto& definition : project.submodels)
        if (definitions.count(definition.name))
            fragment.submodels.push_back(definition);
    return fragment;
}

PastePlan planPaste(
    const Project& target, const Project& fragment, QPointF offset, ElementId firstElement, BondId firstBond)
{
    PastePlan plan;
    std::set<QString> taken;
    for (const auto& [id, e] : target.graph.elements)
        taken.insert(e.name);
    std::map<ElementId, ElementId> newId;
    std::map<QString, QString> newName;
    ElementId next = firstElement;
    for (const auto& [id, e] : fragment.graph.elements) {
        if (isSubmodelInstance(e.kind) && e.settings.contains(kDefinitionSetting)
            && !target.submodel(e.settings.value(kDefinitionSetting))) {
            plan.notes << QStringLiteral("'%1' is left out: this project has no submodel definition '%2'")
                              .arg(e.name, e.settings.value(kDefinitionSetting));
            continue;
        }
        Element pasted = e;
        pasted.id = next;
        next = ElementId { next.value + 1 };
        pasted.name = freeName(e.name, taken);
        pasted.position += offset;
        taken.insert(pasted.name);
        newId.emplace(e.id, pasted.id);
        newName.emplace(e.name, pasted.name);
        plan.elements.push_back(std::move(pasted));
    }
    for (Element& e : plan.elements) {
        std::vector<ElementId> inputs;
        for (ElementId input : e.inputs)
            if (auto it = newId.find(input); it != newId.end())
                inputs.push_back(it->second);
        e.inputs = std::move(inputs);
        if (auto it = newName.find(e.settings.value(QStringLiteral("of"))); it != newName.end())
            e.settings.insert(QStringLiteral("of"), it->second);
    }
    BondId nextBond = firstBond;
    for (const auto& [id, bond] : fragment.graph.bonds) {
        const auto from = newId.find(bond.from.element), to = newId.find(bond.to.element);
        if (from == newId.end() || to == newId.end())
            continue;
        Bond pasted = bond;
        pasted.id = nextBond;
        nextBond = BondId { nextBond.value + 1 };
        pasted.from.element = from->second;
        pasted.to.element = to->second;
        if (!pasted.name.isEmpty() && target.graph.bondByName(pasted.name))
            pasted.name.clear(); // bond names are optional; a taken one is not carried over
        plan.bonds.push_back(std::move(pasted));
    }
    return plan;
}

} // namespace paynter
