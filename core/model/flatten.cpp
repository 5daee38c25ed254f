#include "core/model/flatten.h"

#include "core/model/flatten_scope.h"
#include "core/util/text.h"

#include <QHash>
#include <QRegularExpression>
#include <QSet>

#include <map>
#include <optional>

namespace paynter {

namespace {

    using text::quoted;
    QString joined(const QString& prefix, const QString& name)
    {
        return prefix.isEmpty() ? name : prefix + QLatin1Char('.') + name;
    }
    QString flatElementAt(const QString& name)
    {
        return QStringLiteral("element %1").arg(quoted(name));
    }

    // Where the definitions an instance names are looked up.
    struct DefinitionScope {
        const std::vector<SubmodelDefinition>* locals = nullptr;
        QString directory; // searched first for library components
        QString file; // identity of the file holding `locals` ("" = the project)
    };

    struct Resolved {
        SubmodelDefinition definition;
        DefinitionScope scope; // for the definition's own instances
        QString key; // identity, for recursion
        QString source; // "local" or the library file
    };

    struct PowerTarget {
        ElementId element;
        QString port;
    };

    // What an expanded instance offers its outer graph, in ids of the flat graph.
    struct Interface {
        QString path;
        QString definition;
        std::map<QString, PowerTarget> power;
        std::map<QString, ElementId> inputs; // port -> the constant block it replaces
        QStringList inputOrder;
        std::map<QString, ElementId> outputs;
        QStringList outputNames;
        QStringList powerNames;
    };

    // A graph level's element ids -> the flat graph's, or the instance they became.
    struct LevelMap {
        std::map<ElementId, ElementId> plain;
        std::map<ElementId, std::size_t> instance; // index into Flattener::m_interfaces
    };

    const QRegularExpression& bondIdPattern()
    {
        static const QRegularExpression pattern(QStringLiteral("^b([0-9]+)$"));
        return pattern;
    }

    class Flattener {
    public:
        Flattener(const Project& project, const FlattenOptions& options)
            : m_project(project)
            , m_options(options)
        {
        }

        Result<FlatModel> run()
        {
            const Graph* top = &m_project.graph;
            m_parameters = m_project.parameters;
            QStringList stack;
            QStringList names;
            if (!m_options.model.isEmpty()) {
                const SubmodelDefinition* model = m_project.submodel(m_options.model);
                if (!model) {
                    QStringList have;
                    for (const auto& d : m_project.submodels)
                        have << d.name;
                    return Result<FlatModel>::failure(QStringLiteral("model %1").arg(quoted(m_options.model)),
                        QStringLiteral("the project has no submodel definition of that name (it has: %1)")
                            .arg(text::listOrNone(have)));
                }
                top = &model->graph;
                // The model's own parameters take the place of globals of the same name.
                for (const auto& p : model->parameters) {
                    auto same = std::find_if(m_parameters.begin(), m_parameters.end(),
                        [&](const auto& g) { return g.name == p.name; });
                    if (same != m_parameters.end())
                        *same = p;
                    else
                        m_parameters.push_back(p);
                }
                stack << QStringLiteral("#") + model->name;
                names << model->name;
            }
            m_parameterScope.assign(m_parameters.size(), std::nullopt);
            for (const auto& [id, e] : top->elements)
                m_nextElement = std::max(m_nextElement, id.value + 1);
            for (const auto& [id, b] : top->bonds)
                m_nextBond = std::max(m_nextBond, b.id.value + 1);

            const DefinitionScope scope { &m_project.submodels, m_options.directory, QString() };
            LevelMap map;
            expandGraph(*top, QString(), scope, 0, stack, names, map);
            if (m_errors.hasErrors())
                return m_errors;
            // The model's own ports lead nowhere outside, but their domains hold inside: a
            // library component run on its own is checked as when it is instantiated.
            const std::vector<SubmodelPort>& topPorts
                = m_options.model.isEmpty() ? m_project.ports : m_project.submodel(m_options.model)->ports;
            if (!topPorts.empty()) {
                const SubmodelDefinition self { m_options.model.isEmpty() ? QStringLiteral("main graph")
                                                                          : m_options.model,
                    {}, {}, *top, topPorts };
                Interface face;
                face.definition = self.name;
                for (const SubmodelPort& port : topPorts)
                    addPort(face, port, self, map);
                if (m_errors.hasErrors())
                    return m_errors;
            }
            finish();
            if (m_errors.hasErrors())
                return m_errors;

            FlatModel flat;
            flat.project.name = m_project.name;
            flat.project.description = m_project.description;
            flat.project.outputs = m_project.outputs;
            flat.project.experiments = m_project.experiments;
            flat.project.ui = m_project.ui;
            // No ports and no submodels: their domains now sit on the elements, so the flat
            // project flattens to itself.
            flat.project.parameters = std::move(m_parameters);
            flat.project.graph = std::move(m_out);
            flat.instances = std::move(m_instances);
            return flat;
        }

    private:
        // ---- one graph level ------------------------------------------------------------
        void expandGraph(const Graph& graph, const QString& path, const DefinitionScope& scope, int depth,
            QStringList& stack, QStringList& names, LevelMap& map)
        {
            std::map<std::uint32_t, QString> forcedBondNames; // bonds a sensor names "b<id>"
            // Instances of instances multiply: a few levels of wide fan-out would otherwise
            // build a graph no machine holds.
            if (m_out.elements.size() + graph.elements.size() > m_options.maxElements) {
                if (!m_errors.hasErrors())
                    m_errors.error(path.isEmpty() ? QString() : flatElementAt(path),
                        QStringLiteral("flattening would make more than %1 elements")
                            .arg(m_options.maxElements));
                return;
            }
            for (const auto& [id, element] : graph.elements) {
                if (isSubmodelInstance(element.kind))
                    continue;
                Element copy = element;
                copy.id = path.isEmpty() ? id : ElementId { m_nextElement++ };
                copy.name = joined(path, element.name);
                if (!path.isEmpty() && element.kind == ElementKind::Sensor)
                    prefixSensor(graph, path, copy, forcedBondNames);
                map.plain[id] = copy.id;
                m_byName.insert(copy.name, copy.id);
                m_out.elements.emplace(copy.id, std::move(copy));
            }
            for (const auto& [id, element] : graph.elements)
                if (isSubmodelInstance(element.kind))
                    if (const auto index = expandInstance(element, path, scope, depth, stack, names))
                        map.instance[id] = *index;
            if (m_errors.hasErrors())
                return;
            wireSignals(graph, path, map);
            for (const auto& [id, bond] : graph.bonds) {
                Bond copy;
                copy.id = path.isEmpty() ? id : BondId { m_nextBond++ };
                const auto from = bondEnd(bond.from, graph, path, map, bond);
                const auto to = bondEnd(bond.to, graph, path, map, bond);
                if (!from || !to)
                    continue;
                copy.from = *from;
                copy.to = *to;
                if (!bond.name.isEmpty())
                    copy.name = joined(path, bond.name);
                else if (const auto forced = forcedBondNames.find(id.value); forced != forcedBondNames.end())
                    copy.name = forced->second;
                else if (!path.isEmpty())
                    m_unnamedInnerBonds.emplace_back(
                        copy.id, joined(path, QStringLiteral("b%1").arg(id.value)));
                m_out.bonds.emplace(copy.id, std::move(copy));
            }
        }

        // A sensor inside an instance measures something inside it.
        void prefixSensor(const Graph& graph, const QString& path, Element& sensor,
            std::map<std::uint32_t, QString>& forcedBondNames)
        {
            const auto of = sensor.settings.find(QStringLiteral("of"));
            if (of == sensor.settings.end() || of->isEmpty())
                return;
            const auto match = bondIdPattern().match(*of);
            if (match.hasMatch()) {
                const BondId bondId { match.captured(1).toUInt() };
                if (const Bond* bond = graph.bond(bondId)) {
                    const QString name = bond->name.isEmpty() ? *of : bond->name;
                    if (bond->name.isEmpty())
                        forcedBondNames[bondId.value] = joined(path, name);
                    *of = joined(path, name);
                    return;
                }
            }
            *of = joined(path, *of);
        }

        std::optional<PortRef> bondEnd(const PortRef& end, const Graph& graph, const QString& path,
            const LevelMap& map, const Bond& bond)
        {
            if (const auto plain = map.plain.find(end.element); plain != map.plain.end())
                return PortRef { plain->second, end.port };
            const auto instance = map.instance.find(end.element);
            if (instance == map.instance.end()) {
                m_errors.error(
                    QStringLiteral("bond %1").arg(joined(
                        path, bond.name.isEmpty() ? QStringLiteral("b%1").arg(bond.id.value) : bond.name)),
                    QStringLiteral("refers to a missing element id %1").arg(end.element.value));
                return std::nullopt;
            }
            const Interface& face = m_interfaces[instance->second];
            const auto port = face.power.find(end.port);
            if (port == face.power.end()) {
                const Element* e = graph.element(end.element);
                m_errors.error(flatElementAt(face.path),
                    QStringLiteral("submodel '%1' has no power port %2 (a bond of %3 attaches there; its "
                                   "power ports: %4)")
                        .arg(face.definition, quoted(end.port),
                            e ? quoted(path.isEmpty() ? e->name : joined(path, e->name)) : QString(),
                            text::listOrNone(face.powerNames)));
                return std::nullopt;
            }
            return PortRef { port->second.element, port->second.port };
        }

        // The flat id of the signal that input k (0-based) of `consumer` reads.
        std::optional<ElementId> signalSource(const LevelMap& map, ElementId local, const QString& consumer,
            QMap<QString, QString>& settings, std::size_t k)
        {
            if (const auto plain = map.plain.find(local); plain != map.plain.end())
                return plain->second;
            const auto instance = map.instance.find(local);
            if (instance == map.instance.end()) {
                m_errors.error(flatElementAt(consumer),
                    QStringLiteral("signal input %1 refers to a missing element id %2")
                        .arg(k + 1)
                        .arg(local.value));
                return std::nullopt;
            }
            const Interface& face = m_interfaces[instance->second];
            const QString key = inputSourcePortKey(k);
            QString port;
            if (settings.contains(key)) {
                port = settings.take(key);
            } else if (face.outputNames.size() == 1) {
                port = face.outputNames.front();
            } else {
                m_errors.error(flatElementAt(consumer),
                    QStringLiteral("signal input %1 comes from submodel instance %2, which has %3; name the "
                                   "output with the setting '%4'")
                        .arg(k + 1)
                        .arg(quoted(face.path),
                            face.outputNames.isEmpty() ? QStringLiteral("no outputs")
                                                       : QStringLiteral("the outputs ")
                                    + face.outputNames.join(QStringLiteral(", ")),
                            key));
                return std::nullopt;
            }
            const auto found = face.outputs.find(port);
            if (found == face.outputs.end()) {
                m_errors.error(flatElementAt(consumer),
                    QStringLiteral("setting '%1': submodel instance %2 has no output %3 (it has: %4)")
                        .arg(key, quoted(face.path), quoted(port), text::listOrNone(face.outputNames)));
                return std::nullopt;
            }
            return found->second;
        }

        void wireSignals(const Graph& graph, const QString& path, const LevelMap& map)
        {
            for (const auto& [id, element] : graph.elements) {
                if (element.inputs.empty())
                    continue;
                const QString name = joined(path, element.name);
                if (!isSubmodelInstance(element.kind)) {
                    Element& flat = m_out.elements.at(map.plain.at(id));
                    for (std::size_t k = 0; k < element.inputs.size(); ++k)
                        if (const auto source = signalSource(map, element.inputs[k], name, flat.settings, k))
                            flat.inputs[k] = *source;
                    continue;
                }
                const auto instance = map.instance.find(id);
                if (instance == map.instance.end())
                    continue;
                const Interface& face = m_interfaces[instance->second];
                QMap<QString, QString> settings = element.settings;
                if (element.inputs.size() > static_cast<std::size_t>(face.inputOrder.size())) {
                    m_errors.error(flatElementAt(name),
                        QStringLiteral("has %1 signal inputs but submodel '%2' has %3 input ports%4")
                            .arg(element.inputs.size())
                            .arg(face.definition)
                            .arg(face.inputOrder.size())
                            .arg(face.inputOrder.isEmpty() ? QString()
                                                           : QStringLiteral(" (%1)").arg(
                                                               face.inputOrder.join(QStringLiteral(", ")))));
                    continue;
                }
                for (std::size_t k = 0; k < element.inputs.size(); ++k)
                    if (const auto source = signalSource(map, element.inputs[k], name, settings, k))
                        m_forward[face.inputs.at(face.inputOrder[static_cast<qsizetype>(k)])] = *source;
            }
        }

        // ---- one instance -----------------------------------------------------------------
        std::optional<Resolved> resolve(
            const Element& instance, const QString& where, const DefinitionScope& scope)
        {
            const QString local = instance.settings.value(kDefinitionSetting);
            const QString library = instance.settings.value(kLibrarySetting);
            if (local.isEmpty() == library.isEmpty()) {
                m_errors.error(where,
                    local.isEmpty()
                        ? QStringLiteral("a submodel instance needs the setting 'definition' (a submodel of "
                                         "this file) or 'library' (a library component)")
                        : QStringLiteral("give either the setting 'definition' or 'library', not both"));
                return std::nullopt;
            }
            if (!local.isEmpty()) {
                const SubmodelDefinition* found = nullptr;
                if (scope.locals)
                    for (const auto& d : *scope.locals)
                        if (d.name == local)
                            found = &d;
                if (!found) {
                    QStringList have;
                    if (scope.locals)
                        for (const auto& d : *scope.locals)
                            have << d.name;
                    m_errors.error(where,
                        QStringLiteral("no submodel definition %1 in %2 (it has: %3)")
                            .arg(quoted(local),
                                scope.file.isEmpty() ? QStringLiteral("the project") : scope.file,
                                text::listOrNone(have)));
                    return std::nullopt;
                }
                return Resolved { *found, scope, scope.file + QLatin1Char('#') + local,
                    scope.file.isEmpty() ? QStringLiteral("local")
                                         : QStringLiteral("local in %1").arg(scope.file) };
            }
            if (!m_options.library) {
                m_errors.error(where,
                    QStringLiteral("library component %1: no library is available here")
                        .arg(quoted(library)));
                return std::nullopt;
            }
            const QString cacheKey = scope.directory + QChar(0) + library;
            auto cached = m_library.find(cacheKey);
            if (cached == m_library.end()) {
                Result<LibraryComponent> loaded = m_options.library(library, scope.directory);
                if (!loaded) {
                    for (const auto& d : loaded.errors())
                        m_errors.error(where,
                            d.location.isEmpty() ? d.message : d.location + QStringLiteral(": ") + d.message);
                    return std::nullopt;
                }
                cached = m_library.emplace(cacheKey, std::move(loaded.value())).first;
            }
            const LibraryComponent& component = cached->second;
            const Project& p = *component.project;
            SubmodelDefinition definition { library, p.description, p.parameters, p.graph, p.ports };
            const qsizetype slash = component.path.lastIndexOf(QLatin1Char('/'));
            DefinitionScope inner { &p.submodels, slash < 0 ? QString() : component.path.left(slash),
                component.path };
            return Resolved { std::move(definition), inner, component.path, component.path };
        }

        std::optional<std::size_t> expandInstance(const Element& instance, const QString& outerPath,
            const DefinitionScope& scope, int depth, QStringList& stack, QStringList& names)
        {
            const QString path = joined(outerPath, instance.name);
            const QString where = flatElementAt(path);
            if (depth + 1 > m_options.maxDepth) {
                m_errors.error(
                    where, QStringLiteral("submodels nest deeper than %1 levels").arg(m_options.maxDepth));
                return std::nullopt;
            }
            std::optional<Resolved> resolved = resolve(instance, where, scope);
            if (!resolved)
                return std::nullopt;
            const SubmodelDefinition& definition = resolved->definition;
            if (stack.contains(resolved->key)) {
                const qsizetype first = stack.indexOf(resolved->key);
                QStringList cycle = names.mid(first);
                cycle << definition.name;
                m_errors.error(where,
                    QStringLiteral("recursive submodel definition: %1")
                        .arg(cycle.join(QStringLiteral(" -> "))));
                return std::nullopt;
            }
            m_instances.push_back({ path, definition.name, resolved->source, depth + 1 });

            const std::size_t firstParameter = m_parameters.size();
            for (const auto& p : definition.parameters) {
                params::Parameter entry = p;
                entry.name = joined(path, p.name);
                m_parameters.push_back(std::move(entry));
                m_parameterScope.push_back(std::nullopt);
            }
            LevelMap inner;
            stack << resolved->key;
            names << definition.name;
            expandGraph(definition.graph, path, resolved->scope, depth + 1, stack, names, inner);
            stack.removeLast();
            names.removeLast();
            if (m_errors.hasErrors())
                return std::nullopt;

            Interface face;
            face.path = path;
            face.definition = definition.name;
            for (const SubmodelPort& port : definition.ports)
                addPort(face, port, definition, inner);
            applyOverrides(instance, path, outerPath, definition, firstParameter);
            m_interfaces.push_back(std::move(face));
            return m_interfaces.size() - 1;
        }

        void addPort(Interface& face, const SubmodelPort& port, const SubmodelDefinition& definition,
            const LevelMap& inner)
        {
            const QString where = face.path.isEmpty() ? QStringLiteral("ports") : flatElementAt(face.path);
            const QString what
                = QStringLiteral("port %1 of submodel '%2'").arg(quoted(port.name), definition.name);
            const Element* local = definition.graph.elementByName(port.element);
            if (!local) {
                m_errors.error(where,
                    QStringLiteral("%1 leads to element %2, which the submodel does not have")
                        .arg(what, quoted(port.element)));
                return;
            }
            const auto instance = inner.instance.find(local->id);
            const Interface* innerFace
                = instance == inner.instance.end() ? nullptr : &m_interfaces[instance->second];
            const ElementId flatId = innerFace ? ElementId {} : inner.plain.at(local->id);
            switch (port.kind) {
            case PortKind::Power: {
                PowerTarget target;
                if (innerFace) {
                    const auto found = innerFace->power.find(port.port);
                    if (found == innerFace->power.end()) {
                        m_errors.error(where,
                            QStringLiteral("%1 leads to power port %2 of instance %3, which has none of that "
                                           "name (it has: %4)")
                                .arg(what, quoted(port.port), quoted(innerFace->path),
                                    text::listOrNone(innerFace->powerNames)));
                        return;
                    }
                    target = found->second;
                } else if (!powerTarget(what, where, *local, port, definition.graph, flatId, target)) {
                    return;
                }
                if (!port.domain.isEmpty() && !stateDomain(where, what, target, port.domain))
                    return;
                face.power[port.name] = target;
                face.powerNames << port.name;
                return;
            }
            case PortKind::Input:
                if (innerFace || local->kind != ElementKind::Constant) {
                    m_errors.error(where,
                        QStringLiteral("%1 is an input, so it must lead to a constant block (its value is "
                                       "the default), not %2")
                            .arg(what, quoted(port.element)));
                    return;
                }
                face.inputs[port.name] = flatId;
                face.inputOrder << port.name;
                return;
            case PortKind::Output:
                if (innerFace) {
                    const auto found = innerFace->outputs.find(port.port);
                    if (found == innerFace->outputs.end()) {
                        m_errors.error(where,
                            QStringLiteral("%1 leads to output %2 of instance %3, which has none of that "
                                           "name (it has: %4)")
                                .arg(what, quoted(port.port), quoted(innerFace->path),
                                    text::listOrNone(innerFace->outputNames)));
                        return;
                    }
                    face.outputs[port.name] = found->second;
                } else if (!isSignalBlock(local->kind)) {
                    m_errors.error(where,
                        QStringLiteral("%1 is an output, so it must lead to a signal block, not %2")
                            .arg(what, quoted(port.element)));
                    return;
                } else {
                    face.outputs[port.name] = flatId;
                }
                face.outputNames << port.name;
                return;
            }
        }

        bool powerTarget(const QString& what, const QString& where, const Element& local,
            const SubmodelPort& port, const Graph& graph, ElementId flatId, PowerTarget& target)
        {
            const PortArity arity = kindInfo(local.kind).ports;
            if (arity == PortArity::Junction) {
                if (!port.port.isEmpty() && port.port != QLatin1String("p")) {
                    m_errors.error(where,
                        QStringLiteral("%1 leads to junction %2, which has only the port p")
                            .arg(what, quoted(port.element)));
                    return false;
                }
                target = { flatId, QStringLiteral("p") };
                return true;
            }
            if (arity != PortArity::OnePort && arity != PortArity::TwoPort) {
                m_errors.error(where,
                    QStringLiteral("%1 leads to %2, which has no power ports")
                        .arg(what, quoted(port.element)));
                return false;
            }
            QString innerPort = port.port;
            if (innerPort.isEmpty() && arity == PortArity::OnePort)
                innerPort = QStringLiteral("p");
            if (!portNames(local.kind).contains(innerPort)) {
                m_errors.error(where,
                    QStringLiteral("%1 leads to %2 port %3; it has the ports %4")
                        .arg(what, quoted(port.element), quoted(innerPort),
                            portNames(local.kind).join(QStringLiteral(", "))));
                return false;
            }
            for (const auto& [id, bond] : graph.bonds)
                if ((bond.from.element == local.id && bond.from.port == innerPort)
                    || (bond.to.element == local.id && bond.to.port == innerPort)) {
                    m_errors.error(where,
                        QStringLiteral("%1 leads to %2 port %3, which already has a bond inside the "
                                       "submodel; lead the port to a junction instead")
                            .arg(what, quoted(port.element), innerPort));
                    return false;
                }
            target = { flatId, innerPort };
            return true;
        }

        // The port's domain becomes a setting of the element it leads to.
        bool stateDomain(
            const QString& where, const QString& what, const PowerTarget& target, const QString& domain)
        {
            Element& element = m_out.elements.at(target.element);
            QString key = QStringLiteral("domain");
            if (isTwoPort(element.kind)) {
                key = target.port == QLatin1String("p1") ? QStringLiteral("domain1")
                                                         : QStringLiteral("domain2");
                if (const auto both = element.settings.find(QStringLiteral("domain"));
                    both != element.settings.end()) {
                    const QString value = both.value();
                    element.settings.erase(both);
                    element.settings.insert(QStringLiteral("domain1"), value);
                    element.settings.insert(QStringLiteral("domain2"), value);
                }
            }
            const QString stated = element.settings.value(key);
            if (!stated.isEmpty() && stated.compare(domain, Qt::CaseInsensitive) != 0) {
                m_errors.error(where,
                    QStringLiteral("%1 has domain %2, but element %3 it leads to states %4")
                        .arg(what, quoted(domain), quoted(element.name), quoted(stated)));
                return false;
            }
            element.settings.insert(key, domain);
            return true;
        }

        void applyOverrides(const Element& instance, const QString& path, const QString& outerPath,
            const SubmodelDefinition& definition, std::size_t firstParameter)
        {
            for (auto it = instance.parameters.constBegin(); it != instance.parameters.constEnd(); ++it) {
                const QString target = joined(path, it.key());
                bool done = false;
                for (std::size_t i = firstParameter; i < m_parameters.size() && !done; ++i)
                    if (m_parameters[i].name == target) {
                        m_parameters[i].expression = it.value();
                        m_parameterScope[i] = outerPath;
                        done = true;
                    }
                const qsizetype dot = target.lastIndexOf(QLatin1Char('.'));
                const auto element = m_byName.constFind(target.left(dot));
                if (!done && it.key().contains(QLatin1Char('.')) && element != m_byName.constEnd()) {
                    Element& e = m_out.elements.at(*element);
                    const QString parameter = target.mid(dot + 1);
                    const auto& specs = kindInfo(e.kind).parameters;
                    if (std::any_of(specs.begin(), specs.end(),
                            [&](const ParameterSpec& s) { return s.name == parameter; })) {
                        e.parameters.insert(parameter, it.value());
                        m_elementScope[{ e.id, parameter }] = outerPath;
                        done = true;
                    }
                }
                if (!done) {
                    QStringList have;
                    for (const auto& p : definition.parameters)
                        have << p.name;
                    m_errors.error(flatElementAt(path),
                        QStringLiteral("cannot override %1: submodel '%2' has no such parameter (its "
                                       "parameters: %3; an inner element's "
                                       "parameter is set as 'element.parameter')")
                            .arg(quoted(it.key()), definition.name, text::listOrNone(have)));
                }
            }
        }

        // ---- after all levels -------------------------------------------------------------
        void finish()
        {
            // Connected input constants give way to the signals feeding them.
            for (auto& [id, element] : m_out.elements)
                for (ElementId& input : element.inputs) {
                    int hops = 0;
                    for (auto next = m_forward.find(input); next != m_forward.end();
                         next = m_forward.find(input)) {
                        input = next->second;
                        if (++hops > static_cast<int>(m_forward.size())) {
                            m_errors.error(flatElementAt(element.name),
                                QStringLiteral(
                                    "its signal input loops through submodel ports back to itself"));
                            return;
                        }
                    }
                }
            for (const auto& [constant, source] : m_forward)
                m_out.elements.erase(constant);
            for (const auto& [id, name] : m_unnamedInnerBonds) {
                const Bond& bond = m_out.bonds.at(id);
                const Element* from = m_out.element(bond.from.element);
                const Element* to = m_out.element(bond.to.element);
                if (from && to && isJunction(from->kind) && isJunction(to->kind))
                    m_out.bonds.at(id).name = name;
            }
            rewriteOverrideScopes(m_out, m_parameters, m_parameterScope, m_elementScope, m_errors);
        }

        const Project& m_project;
        const FlattenOptions& m_options;
        Diagnostics m_errors;
        Graph m_out;
        QHash<QString, ElementId> m_byName;
        std::vector<params::Parameter> m_parameters;
        std::vector<std::optional<QString>> m_parameterScope; // where an override was written
        ElementScopes m_elementScope;
        std::vector<Interface> m_interfaces;
        std::map<ElementId, ElementId> m_forward;
        std::vector<std::pair<BondId, QString>> m_unnamedInnerBonds;
        std::map<QString, LibraryComponent> m_library;
        std::vector<InstanceInfo> m_instances;
        std::uint32_t m_nextElement = 1;
        std::uint32_t m_nextBond = 1;
    };

} // namespace

bool isFlat(const Graph& graph)
{
    return std::none_of(graph.elements.begin(), graph.elements.end(),
        [](const auto& entry) { return isSubmodelInstance(entry.second.kind); });
}

bool needsFlattening(const Project& project, const QString& model)
{
    return !model.isEmpty() || !isFlat(project.graph)
        || std::any_of(project.ports.begin(), project.ports.end(),
            [](const SubmodelPort& p) { return !p.domain.isEmpty(); });
}

Result<FlatModel> flatten(const Project& project, const FlattenOptions& options)
{
    return Flattener(project, options).run();
}

} // namespace paynter
