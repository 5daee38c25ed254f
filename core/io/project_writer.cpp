#include "core/io/project_writer.h"

#include "core/io/parameter_csv.h"
#include "core/io/project_format.h"

#include <cmath>

namespace paynter::io {

namespace {

    JsonTree string(const QString& text)
    {
        return JsonTree::ofString(text);
    }

    JsonTree treeNumber(double value)
    {
        return JsonTree::ofNumber(value);
    }

    void insertIfNotEmpty(JsonTree& object, const QString& key, const QString& text)
    {
        if (!text.isEmpty())
            object.insert(key, string(text));
    }

    void insertIfNotEmpty(JsonTree& object, const QString& key, JsonTree container)
    {
        if (!container.isEmptyContainer())
            object.insert(key, std::move(container));
    }

    void insertIfNot(JsonTree& object, const QString& key, double value, double defaultValue)
    {
        if (value != defaultValue)
            object.insert(key, treeNumber(value));
    }

    // Free-form maps (element parameters and settings, overrides, metric options) in QMap's
    // alphabetical order.
    JsonTree stringMap(const QMap<QString, QString>& map)
    {
        JsonTree object = JsonTree::object();
        for (auto it = map.constBegin(); it != map.constEnd(); ++it)
            object.insert(it.key(), string(it.value()));
        return object;
    }

    JsonTree parameterTree(const params::Parameter& p)
    {
        JsonTree object = JsonTree::object();
        object.insert(QStringLiteral("name"), string(p.name));
        object.insert(QStringLiteral("expression"), string(p.expression));
        insertIfNotEmpty(object, QStringLiteral("unit"), p.unit);
        insertIfNotEmpty(object, QStringLiteral("description"), p.description);
        if (p.tolerance != 0.0 || !p.toleranceIsRelative)
            object.insert(QStringLiteral("tolerance"),
                p.toleranceIsRelative ? string(formatTolerance(p)) : treeNumber(p.tolerance));
        if (p.distribution != params::Distribution::Uniform)
            object.insert(QStringLiteral("distribution"), string(distributionName(p.distribution)));
        return object;
    }

    JsonTree parametersTree(const std::vector<params::Parameter>& parameters)
    {
        JsonTree array = JsonTree::array();
        for (const auto& p : parameters)
            array.append(parameterTree(p));
        return array;
    }

    JsonTree elementTree(const Element& element)
    {
        JsonTree object = JsonTree::object();
        object.insert(QStringLiteral("id"), treeNumber(element.id.value));
        object.insert(QStringLiteral("type"), string(kindInfo(element.kind).typeName));
        object.insert(QStringLiteral("name"), string(element.name));
        if (element.position != QPointF()) {
            JsonTree position = JsonTree::array();
            position.append(treeNumber(element.position.x()));
            position.append(treeNumber(element.position.y()));
            object.insert(QStringLiteral("position"), std::move(position));
        }
        insertIfNotEmpty(object, QStringLiteral("parameters"), stringMap(element.parameters));
        insertIfNotEmpty(object, QStringLiteral("law"), element.law);
        JsonTree inputs = JsonTree::array();
        for (const ElementId input : element.inputs)
            inputs.append(treeNumber(input.value));
        insertIfNotEmpty(object, QStringLiteral("inputs"), std::move(inputs));
        insertIfNotEmpty(object, QStringLiteral("settings"), stringMap(element.settings));
        JsonTree table = JsonTree::array();
        for (const auto& [time, value] : element.table) {
            JsonTree row = JsonTree::array();
            row.append(treeNumber(time));
            row.append(treeNumber(value));
            table.append(std::move(row));
        }
        insertIfNotEmpty(object, QStringLiteral("table"), std::move(table));
        insertIfNotEmpty(object, QStringLiteral("notes"), element.notes);
        return object;
    }

    JsonTree portRefTree(const PortRef& ref)
    {
        JsonTree object = JsonTree::object();
        object.insert(QStringLiteral("element"), treeNumber(ref.element.value));
        insertIfNotEmpty(object, QStringLiteral("port"), ref.port);
        return object;
    }

    JsonTree bondTree(const Bond& bond)
    {
        JsonTree object = JsonTree::object();
        object.insert(QStringLiteral("id"), treeNumber(bond.id.value));
        insertIfNotEmpty(object, QStringLiteral("name"), bond.name);
        object.insert(QStringLiteral("from"), portRefTree(bond.from));
        object.insert(QStringLiteral("to"), portRefTree(bond.to));
        return object;
    }

    void insertGraph(JsonTree& object, const Graph& graph)
    {
        JsonTree elements = JsonTree::array();
        for (const auto& [id, element] : graph.elements)
            elements.append(elementTree(element));
        insertIfNotEmpty(object, QStringLiteral("elements"), std::move(elements));
        JsonTree bonds = JsonTree::array();
        for (const auto& [id, bond] : graph.bonds)
            bonds.append(bondTree(bond));
        insertIfNotEmpty(object, QStringLiteral("bonds"), std::move(bonds));
    }

    JsonTree portsTree(const std::vector<SubmodelPort>& ports)
    {
        JsonTree array = JsonTree::array();
        for (const auto& p : ports) {
            JsonTree object = JsonTree::object();
            object.insert(QStringLiteral("name"), string(p.name));
            object.insert(QStringLiteral("kind"), string(portKindName(p.kind)));
            insertIfNotEmpty(object, QStringLiteral("domain"), p.domain);
            object.insert(QStringLiteral("element"), string(p.element));
            insertIfNotEmpty(object, QStringLiteral("port"), p.port);
            insertIfNotEmpty(object, QStringLiteral("description"), p.description);
            array.append(std::move(object));
        }
        return array;
    }

    JsonTree submodelsTree(const std::vector<SubmodelDefinition>& submodels)
    {
        JsonTree array = JsonTree::array();
        for (const auto& d : submodels) {
            JsonTree object = JsonTree::object();
            object.insert(QStringLiteral("name"), string(d.name));
            insertIfNotEmpty(object, QStringLiteral("description"), d.description);
            insertIfNotEmpty(object, QStringLiteral("parameters"), parametersTree(d.parameters));
            insertIfNotEmpty(object, QStringLiteral("ports"), portsTree(d.ports));
            insertGraph(object, d.graph);
            array.append(std::move(object));
        }
        return array;
    }

    JsonTree solverTree(const SolverSettings& s)
    {
        const SolverSettings defaults;
        JsonTree object = JsonTree::object();
        if (s.method != defaults.method)
            object.insert(QStringLiteral("method"), string(methodName(s.method)));
        if (s.linearSolver != defaults.linearSolver)
            object.insert(QStringLiteral("linearSolver"), string(linearSolverName(s.linearSolver)));
        insertIfNot(object, QStringLiteral("relTol"), s.relTol, defaults.relTol);
        insertIfNot(object, QStringLiteral("absTol"), s.absTol, defaults.absTol);
        insertIfNot(object, QStringLiteral("maxStep"), s.maxStep, defaults.maxStep);
        insertIfNot(object, QStringLiteral("maxSteps"), static_cast<double>(s.maxSteps),
            static_cast<double>(defaults.maxSteps));
        insertIfNot(object, QStringLiteral("rk4Substeps"), s.rk4Substeps, defaults.rk4Substeps);
        return object;
    }

    JsonTree metricTree(const MetricSpec& m)
    {
        JsonTree object = JsonTree::object();
        object.insert(QStringLiteral("name"), string(m.name));
        object.insert(QStringLiteral("kind"), string(m.kind));
        insertIfNotEmpty(object, QStringLiteral("output"), m.output);
        if (std::isfinite(m.from))
            object.insert(QStringLiteral("from"), treeNumber(m.from));
        if (std::isfinite(m.to))
            object.insert(QStringLiteral("to"), treeNumber(m.to));
        insertIfNotEmpty(object, QStringLiteral("options"), stringMap(m.options));
        return object;
    }

    JsonTree experimentTree(const Experiment& e)
    {
        const Experiment defaults;
        JsonTree object = JsonTree::object();
        object.insert(QStringLiteral("name"), string(e.name));
        object.insert(QStringLiteral("kind"), string(e.kind));
        insertIfNotEmpty(object, QStringLiteral("description"), e.description);
        insertIfNot(object, QStringLiteral("start"), e.start, defaults.start);
        insertIfNot(object, QStringLiteral("stop"), e.stop, defaults.stop);
        insertIfNot(object, QStringLiteral("outputInterval"), e.outputInterval, defaults.outputInterval);
        insertIfNotEmpty(object, QStringLiteral("solver"), solverTree(e.solver));
        JsonTree outputs = JsonTree::array();
        for (const QString& output : e.outputs)
            outputs.append(string(output));
        insertIfNotEmpty(object, QStringLiteral("outputs"), std::move(outputs));
        insertIfNotEmpty(object, QStringLiteral("parameters"), stringMap(e.parameters));
        insertIfNotEmpty(object, QStringLiteral("model"), e.model);
        JsonTree metrics = JsonTree::array();
        for (const auto& m : e.metrics)
            metrics.append(metricTree(m));
        insertIfNotEmpty(object, QStringLiteral("metrics"), std::move(metrics));
        insertIfNotEmpty(object, QStringLiteral("analysis"), JsonTree::fromJson(e.analysis));
        return object;
    }

} // namespace

JsonTree projectTree(const Project& project)
{
    JsonTree root = JsonTree::object();
    root.insert(QStringLiteral("formatVersion"), treeNumber(kFormatVersion));
    insertIfNotEmpty(root, QStringLiteral("name"), project.name);
    insertIfNotEmpty(root, QStringLiteral("description"), project.description);
    insertIfNotEmpty(root, QStringLiteral("parameters"), parametersTree(project.parameters));
    insertIfNotEmpty(root, QStringLiteral("ports"), portsTree(project.ports));
    insertGraph(root, project.graph);
    insertIfNotEmpty(root, QStringLiteral("submodels"), submodelsTree(project.submodels));
    JsonTree outputs = JsonTree::array();
    for (const auto& o : project.outputs) {
        JsonTree object = JsonTree::object();
        object.insert(QStringLiteral("name"), string(o.name));
        object.insert(QStringLiteral("quantity"), string(o.quantity));
        insertIfNotEmpty(object, QStringLiteral("unit"), o.unit);
        outputs.append(std::move(object));
    }
    insertIfNotEmpty(root, QStringLiteral("outputs"), std::move(outputs));
    JsonTree experiments = JsonTree::array();
    for (const auto& e : project.experiments)
        experiments.append(experimentTree(e));
    insertIfNotEmpty(root, QStringLiteral("experiments"), std::move(experiments));
    insertIfNotEmpty(root, QStringLiteral("ui"), JsonTree::fromJson(project.ui));
    return root;
}

} // namespace paynter::io
