#include "core/model/auto_layout.h"

#include <algorithm>
#include <deque>
#include <map>
#include <set>

namespace paynter {

namespace {

    std::map<ElementId, std::vector<ElementId>> neighbours(const Graph& graph)
    {
        std::map<ElementId, std::vector<ElementId>> next;
        const auto join = [&](ElementId a, ElementId b) {
            next[a].push_back(b);
            next[b].push_back(a);
        };
        for (const auto& [id, bond] : graph.bonds)
            join(bond.from.element, bond.to.element);
        for (const auto& [id, element] : graph.elements)
            for (ElementId input : element.inputs)
                join(input, id);
        for (auto& [id, list] : next) {
            std::sort(list.begin(), list.end());
            list.erase(std::unique(list.begin(), list.end()), list.end());
        }
        return next;
    }

} // namespace

void layoutGraph(Graph& graph)
{
    const auto next = neighbours(graph);
    const auto degree = [&](ElementId id) {
        const auto it = next.find(id);
        return it == next.end() ? std::size_t(0) : it->second.size();
    };
    std::set<ElementId> placed;
    double columnOffset = 0.0;
    while (placed.size() < graph.elements.size()) {
        // The most connected unplaced element starts the next part (lowest id on ties).
        ElementId start {};
        std::size_t best = 0;
        bool found = false;
        for (const auto& [id, element] : graph.elements)
            if (!placed.count(id) && (!found || degree(id) > best)) {
                start = id;
                best = degree(id);
                found = true;
            }
        std::vector<std::vector<ElementId>> layers;
        std::map<ElementId, std::size_t> layerOf { { start, 0 } };
        std::deque<ElementId> queue { start };
        placed.insert(start);
        while (!queue.empty()) {
            const ElementId id = queue.front();
            queue.pop_front();
            const std::size_t layer = layerOf.at(id);
            if (layers.size() <= layer)
                layers.resize(layer + 1);
            layers[layer].push_back(id);
            const auto it = next.find(id);
            if (it == next.end())
                continue;
            for (ElementId n : it->second)
                if (graph.elements.count(n) && placed.insert(n).second) {
                    layerOf[n] = layer + 1;
                    queue.push_back(n);
                }
        }
        for (std::size_t column = 0; column < layers.size(); ++column) {
            const auto& ids = layers[column];
            for (std::size_t row = 0; row < ids.size(); ++row)
                graph.elements.at(ids[row]).position
                    = QPointF(columnOffset + kLayoutColumnSpacing * double(column),
                        kLayoutRowSpacing * (double(row) - double(ids.size() - 1) / 2.0));
        }
        columnOffset += kLayoutColumnSpacing * double(layers.size() + 1);
    }
}

bool lacksLayout(const Graph& graph)
{
    if (graph.elements.size() < 2)
        return false;
    const QPointF first = graph.elements.begin()->second.position;
    return std::all_of(graph.elements.begin(), graph.elements.end(),
        [&](const auto& entry) { return entry.second.position == first; });
}

} // namespace paynter
