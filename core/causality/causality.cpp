#include "core/causality/causality.h"

#include "core/model/validation.h"

#include <algorithm>
#include <array>
#include <deque>

namespace paynter::causality {

bool Assignment::isDerivative(ElementId storage) const
{
    return std::find(derivativeStorage.begin(), derivativeStorage.end(), storage) != derivativeStorage.end();
}

namespace {

    // Per bond: -1 open, 0 tail sets effort, 1 head sets effort.
    constexpr int kOpen = -1;

    struct PortSlot {
        int bond; // dense bond index
        int end; // 0 = element is the bond's tail, 1 = head
        bool secondPort; // two-ports: true for p2
    };

    class Solver {
    public:
        explicit Solver(const Graph& graph)
            : m_graph(graph)
        {
            for (const auto& [eid, element] : graph.elements) {
                m_elementIndex[eid] = static_cast<int>(m_elements.size());
                m_elements.push_back(&element);
            }
            m_slots.resize(m_elements.size());
            int index = 0;
            for (const auto& [id, bond] : graph.bonds) {
                m_bondIds.push_back(id);
                m_bondIndex[id] = index;
                m_state.push_back(kOpen);
                m_ends.push_back({ elementIndexOf(bond.from.element), elementIndexOf(bond.to.element) });
                m_slots[m_ends.back()[0]].push_back({ index, 0, bond.from.port == QLatin1String("p2") });
                m_slots[m_ends.back()[1]].push_back({ index, 1, bond.to.port == QLatin1String("p2") });
                ++index;
            }
        }

        Result<Assignment> run()
        {
            using K = ElementKind;
            // 1. sources: all at once, so that a conflict between two sources is seen at
            // the junction that joins them and both are named
            std::deque<int> queue;
            for (int e = 0; e < elementCount(); ++e) {
                const K k = kind(e);
                if (k == K::Se || k == K::MSe || k == K::Sf || k == K::MSf) {
                    const auto& slot = m_slots[e].front();
                    const bool setsEffort = k == K::Se || k == K::MSe;
                    if (!set(slot.bond, setterFor(slot, setsEffort), queue, e))
                        return Result<Assignment>(m_errors);
                }
            }
            if (!drain(queue))
                return Result<Assignment>(m_errors);
            // 2. storage, preferring integral causality
            for (int e = 0; e < elementCount(); ++e)
                if (isStorage(kind(e)) && m_state[m_slots[e].front().bond] == kOpen) {
                    const auto& slot = m_slots[e].front();
                    const int integralSetter = kind(e) == K::C ? slot.end : 1 - slot.end;
                    if (!tryChoice(slot.bond, integralSetter))
                        return Result<Assignment>(m_errors);
                }
            // 3. resistors: an arbitrary but deterministic choice (R takes flow, gives effort)
            for (int e = 0; e < elementCount(); ++e)
                if (kind(e) == K::R && m_state[m_slots[e].front().bond] == kOpen) {
                    const auto& slot = m_slots[e].front();
                    m_result.arbitraryElements.push_back(elementId(e));
                    if (!tryChoice(slot.bond, slot.end))
                        return Result<Assignment>(m_errors);
                }
            // 4. whatever is still open (loops of junctions and two-ports)
            for (int b = 0; b < static_cast<int>(m_state.size()); ++b)
                if (m_state[b] == kOpen) {
                    m_result.arbitraryBonds.push_back(m_bondIds[b]);
                    if (!tryChoice(b, 0))
                        return Result<Assignment>(m_errors);
                }
            for (int b = 0; b < static_cast<int>(m_state.size()); ++b)
                m_result.effortSetter[m_bondIds[b]] = m_state[b] == 0 ? End::Tail : End::Head;
            for (int e = 0; e < elementCount(); ++e)
                if (isStorage(kind(e))) {
                    const auto& slot = m_slots[e].front();
                    const bool setsEffort = m_state[slot.bond] == slot.end;
                    const bool integral = (kind(e) == K::C) == setsEffort;
                    (integral ? m_result.integralStorage : m_result.derivativeStorage)
                        .push_back(elementId(e));
                }
            return m_result;
        }

    private:
        int elementCount() const { return static_cast<int>(m_elements.size()); }
        ElementKind kind(int e) const { return m_elements[e]->kind; }
        ElementId elementId(int e) const { return m_elements[e]->id; }

        int elementIndexOf(ElementId id) const { return m_elementIndex.at(id); }

        // A free choice: try it; if it leads to a conflict, undo and take the other
        // causality (for storage: derivative causality). Only if both fail is it an error.
        bool tryChoice(int bond, int setter)
        {
            const std::size_t mark = m_trail.size();
            Diagnostics saved = m_errors;
            if (assignAndPropagate(bond, setter))
                return true;
            undoTo(mark);
            m_errors = saved;
            return assignAndPropagate(bond, 1 - setter);
        }

        void undoTo(std::size_t mark)
        {
            while (m_trail.size() > mark) {
                m_state[m_trail.back()] = kOpen;
                m_trail.pop_back();
            }
        }

        bool assignAndPropagate(int bond, int setter)
        {
            std::deque<int> queue;
            if (!set(bond, setter, queue, -1))
                return false;
            return drain(queue);
        }

        bool drain(std::deque<int>& queue)
        {
            while (!queue.empty()) {
                const int e = queue.front();
                queue.pop_front();
                if (!propagate(e, queue))
                    return false;
            }
            return true;
        }

        bool set(int bond, int setter, std::deque<int>& queue, int becauseOf)
        {
            if (m_state[bond] == setter)
                return true;
            if (m_state[bond] != kOpen) {
                reportConflict(becauseOf, bond);
                return false;
            }
            m_state[bond] = setter;
            m_trail.push_back(bond);
            queue.push_back(m_ends[bond][0]);
            queue.push_back(m_ends[bond][1]);
            return true;
        }

        // Does element e set the effort on its slot? -1 if the bond is open.
        int setsEffort(const PortSlot& slot) const
        {
            const int s = m_state[slot.bond];
            return s == kOpen ? -1 : (s == slot.end ? 1 : 0);
        }
        int setterFor(const PortSlot& slot, bool elementSetsEffort) const
        {
            return elementSetsEffort ? slot.end : 1 - slot.end;
        }

        bool propagate(int e, std::deque<int>& queue)
        {
            using K = ElementKind;
            const auto& slots = m_slots[e];
            switch (kind(e)) {
            case K::Se:
            case K::MSe:
                return setsEffort(slots.front()) != 0 || (reportSourceConflict(e), false);
            case K::Sf:
            case K::MSf:
                return setsEffort(slots.front()) != 1 || (reportSourceConflict(e), false);
            case K::TF:
            case K::MTF:
            case K::GY:
            case K::MGY: {
                if (slots.size() != 2)
                    return true;
                const bool gyrator = kind(e) == K::GY || kind(e) == K::MGY;
                for (int i = 0; i < 2; ++i) {
                    const int known = setsEffort(slots[i]);
                    if (known < 0)
                        continue;
                    const bool other = gyrator ? known == 1 : known == 0;
                    if (!set(slots[1 - i].bond, setterFor(slots[1 - i], other), queue, e))
                        return false;
                }
                return true;
            }
            case K::ZeroJunction:
            case K::OneJunction: {
                // A 0-junction has exactly one bond whose far side sets its effort; a
                // 1-junction exactly one bond on which it sets the effort (its flow comes in).
                const bool zero = kind(e) == K::ZeroJunction;
                int special = 0;
                int open = 0;
                int openSlot = -1;
                for (int i = 0; i < static_cast<int>(slots.size()); ++i) {
                    const int s = setsEffort(slots[i]);
                    if (s < 0) {
                        ++open;
                        openSlot = i;
                    } else if ((zero && s == 0) || (!zero && s == 1)) {
                        ++special;
                    }
                }
                if (special > 1) {
                    reportJunctionConflict(e, zero);
                    return false;
                }
                if (special == 1) {
                    for (const auto& slot : slots)
                        if (setsEffort(slot) < 0 && !set(slot.bond, setterFor(slot, zero), queue, e))
                            return false;
                    return true;
                }
                if (open == 1)
                    return set(slots[openSlot].bond, setterFor(slots[openSlot], !zero), queue, e);
                if (open == 0) {
                    reportJunctionConflict(e, zero);
                    return false;
                }
                return true;
            }
            case K::C:
            case K::I:
            case K::R:
            case K::Constant:
            case K::Step:
            case K::Ramp:
            case K::Sine:
            case K::CycloidalStep:
            case K::Chirp:
            case K::Table:
            case K::Gain:
            case K::Sum:
            case K::Product:
            case K::Integrator:
            case K::Sensor:
            case K::Submodel:
                return true; // nothing to propagate from these
            }
            return true; // not a kind
        }

        QString neighbours(int e) const
        {
            QStringList parts;
            for (const auto& slot : m_slots[e]) {
                const Bond& bond = m_graph.bonds.at(m_bondIds[slot.bond]);
                parts << describeBond(m_graph, bond);
            }
            return parts.join(QStringLiteral(", "));
        }

        void reportSourceConflict(int e)
        {
            m_errors.error(describeElement(*m_elements[e]),
                QStringLiteral("causality conflict: the source cannot impose its %1 on %2")
                    .arg(kind(e) == ElementKind::Se || kind(e) == ElementKind::MSe ? QStringLiteral("effort")
                                                                                   : QStringLiteral("flow"),
                        neighbours(e)));
        }

        void reportJunctionConflict(int e, bool zero)
        {
            QStringList setters;
            for (const auto& slot : m_slots[e]) {
                const int s = setsEffort(slot);
                if ((zero && s == 0) || (!zero && s == 1)) {
                    const int other = m_ends[slot.bond][1 - slot.end];
                    setters << QStringLiteral("'%1'").arg(m_elements[other]->name);
                }
            }
            const QString what = zero ? QStringLiteral("effort") : QStringLiteral("flow");
            if (setters.size() > 1)
                m_errors.error(describeElement(*m_elements[e]),
                    QStringLiteral(
                        "causality conflict: %1 of this %2 is imposed by more than one element (%3) on %4")
                        .arg(what, kindInfo(kind(e)).displayName, setters.join(QStringLiteral(", ")),
                            neighbours(e)));
            else
                m_errors.error(describeElement(*m_elements[e]),
                    QStringLiteral("causality conflict: no bond imposes the %1 of this %2 (%3)")
                        .arg(what, kindInfo(kind(e)).displayName, neighbours(e)));
        }

        void reportConflict(int becauseOf, int bond)
        {
            const Bond& b = m_graph.bonds.at(m_bondIds[bond]);
            const Subject who
                = becauseOf >= 0 ? describeElement(*m_elements[becauseOf]) : bondSubject(m_graph, b);
            m_errors.error(who, QStringLiteral("causality conflict on %1").arg(describeBond(m_graph, b)));
        }

        const Graph& m_graph;
        std::vector<const Element*> m_elements;
        std::map<ElementId, int> m_elementIndex;
        std::vector<BondId> m_bondIds;
        std::map<BondId, int> m_bondIndex;
        std::vector<std::array<int, 2>> m_ends;
        std::vector<std::vector<PortSlot>> m_slots;
        std::vector<int> m_state;
        std::vector<int> m_trail;
        Diagnostics m_errors;
        Assignment m_result;
    };

} // namespace

Result<Assignment> assign(const Graph& graph)
{
    Solver solver(graph);
    return solver.run();
}

} // namespace paynter::causality
