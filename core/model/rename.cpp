#include "core/model/rename.h"

#include "core/model/limits.h"
#include "core/model/validation.h"
#include "core/util/text.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QSet>

#include <algorithm>

namespace paynter {

namespace {

    using text::quoted;
    enum class NameKind { Element, Parameter, Output, Port };

    // Rewrites the references to one name, counting how many it rewrote. With from == to it
    // only counts, which is how a rename finds references to its new name.
    class Renamer {
    public:
        Renamer(NameKind kind, QString from, QString to)
            : m_kind(kind)
            , m_from(std::move(from))
            , m_to(std::move(to))
        {
        }

        int hits() const { return m_hits; }

        // A `--set` style name: a global parameter `k`, an element's `C1.C`, an instance's
        // `pzt_I.C_p`; element names are its first component.
        QString setName(const QString& name)
        {
            if (m_kind == NameKind::Parameter && name == m_from)
                return hit(m_to);
            if (m_kind == NameKind::Element && name.startsWith(m_from + QLatin1Char('.')))
                return hit(m_to + name.mid(m_from.size()));
            return name;
        }

        // An output quantity (`C1.e`, `u_in`, `bridge_I.spring.e`) or a sensor's "of".
        QString quantity(const QString& name)
        {
            if (m_kind == NameKind::Element && (name == m_from || name.startsWith(m_from + QLatin1Char('.'))))
                return hit(m_to + name.mid(m_from.size()));
            return name;
        }

        QString elementName(const QString& name)
        {
            return m_kind == NameKind::Element && name == m_from ? hit(m_to) : name;
        }

        QString outputName(const QString& name)
        {
            return m_kind == NameKind::Output && name == m_from ? hit(m_to) : name;
        }

        // Names in an expression, token by token; numbers (`1.5e-3`) are skipped whole.
        QString expression(const QString& text)
        {
            if (m_kind != NameKind::Parameter && m_kind != NameKind::Element)
                return text;
            QString out;
            const auto isNameStart = [](QChar c) { return c.isLetter() || c == u'_'; };
            const auto isNameChar = [](QChar c) { return c.isLetterOrNumber() || c == u'_' || c == u'.'; };
            qsizetype i = 0;
            while (i < text.size()) {
                const QChar c = text[i];
                if (c.isDigit() || (c == u'.' && i + 1 < text.size() && text[i + 1].isDigit())) {
                    const qsizetype start = i;
                    while (i < text.size() && (text[i].isDigit() || text[i] == u'.'))
                        ++i;
                    if (i < text.size() && (text[i] == u'e' || text[i] == u'E')) {
                        qsizetype j = i + 1;
                        if (j < text.size() && (text[j] == u'+' || text[j] == u'-'))
                            ++j;
                        if (j < text.size() && text[j].isDigit()) {
                            i = j;
                            while (i < text.size() && text[i].isDigit())
                                ++i;
                        }
                    }
                    out += text.mid(start, i - start);
                } else if (isNameStart(c)) {
                    const qsizetype start = i;
                    while (i < text.size() && isNameChar(text[i]))
                        ++i;
                    out += setName(text.mid(start, i - start));
                } else {
                    out += c;
                    ++i;
                }
            }
            return out;
        }

        QMap<QString, QString> expressionMap(const QMap<QString, QString>& map)
        {
            QMap<QString, QString> out;
            for (auto it = map.constBegin(); it != map.constEnd(); ++it)
                out.insert(it.key(), expression(it.value()));
            return out;
        }

        // Overrides: keys are `--set` names, values expressions.
        QMap<QString, QString> overrides(const QMap<QString, QString>& map)
        {
            QMap<QString, QString> out;
            for (auto it = map.constBegin(); it != map.constEnd(); ++it)
                out.insert(setName(it.key()), expression(it.value()));
            return out;
        }

        // A study's settings: `parameters` entries name `--set` names, `input(s)` sources,
        // `output(s)` outputs; other strings are expressions unless their key says they are a
        // name or a choice of the kind.
        QJsonValue analysis(const QJsonValue& value, const QString& key, const QString& parentKey)
        {
            if (value.isObject()) {
                QJsonObject out;
                const QJsonObject object = value.toObject();
                for (auto it = object.constBegin(); it != object.constEnd(); ++it) {
                    if (it.key() == QLatin1String("parameters") && it.value().isObject()) {
                        QJsonObject map;
                        const QJsonObject overrides = it.value().toObject();
                        for (auto o = overrides.constBegin(); o != overrides.constEnd(); ++o)
                            map.insert(setName(o.key()),
                                o.value().isString() ? QJsonValue(expression(o.value().toString()))
                                                     : o.value());
                        out.insert(it.key(), map);
                    } else {
                        out.insert(it.key(), analysis(it.value(), it.key(), key));
                    }
                }
                return out;
            }
            if (value.isArray()) {
                QJsonArray out;
                for (const QJsonValue& item : value.toArray())
                    out.append(analysis(item, key, parentKey));
                return out;
            }
            if (!value.isString())
                return value;
            const QString text = value.toString();
            if (key == QLatin1String("name")) {
                if (parentKey == QLatin1String("parameters"))
                    return setName(text);
                if (parentKey == QLatin1String("input") || parentKey == QLatin1String("inputs"))
                    return elementName(text);
                return text;
            }
            if (key == QLatin1String("output") || key == QLatin1String("outputs"))
                return outputName(text);
            static const QSet<QString> notExpressions { QStringLiteral("unit"), QStringLiteral("mode"),
                QStringLiteral("spacing"), QStringLiteral("method"), QStringLiteral("distribution"),
                QStringLiteral("axis"), QStringLiteral("rankBy"), QStringLiteral("description"),
                QStringLiteral("experiment"), QStringLiteral("metric"), QStringLiteral("metrics"),
                QStringLiteral("child"), QStringLiteral("kind"), QStringLiteral("tolerance"),
                QStringLiteral("linearSolver") };
            return notExpressions.contains(key) ? text : expression(text);
        }

        void experiment(Experiment& e)
        {
            for (QString& output : e.outputs)
                output = outputName(output);
            e.parameters = overrides(e.parameters);
            for (MetricSpec& m : e.metrics) {
                m.output = outputName(m.output);
                m.options = expressionMap(m.options);
            }
            e.analysis = analysis(e.analysis, {}, {}).toObject();
        }

        void element(Element& e)
        {
            e.parameters = expressionMap(e.parameters);
            e.law = expression(e.law);
            if (const auto of = e.settings.find(QStringLiteral("of")); of != e.settings.end())
                of.value() = quantity(of.value());
        }

        void parameters(std::vector<params::Parameter>& table)
        {
            for (params::Parameter& p : table)
                p.expression = expression(p.expression);
        }

    private:
        NameKind m_kind;
        QString m_from;
        QString m_to;
        int m_hits = 0;

        QString hit(const QString& replaced)
        {
            ++m_hits;
            return replaced;
        }
    };

    bool defines(const SubmodelDefinition& d, const QString& parameter)
    {
        return std::any_of(
            d.parameters.begin(), d.parameters.end(), [&](const auto& p) { return p.name == parameter; });
    }

    // Every reference in the project; definitions only where the name means the global one.
    void rewriteReferences(Project& p, Renamer& r, NameKind kind, const QString& from)
    {
        r.parameters(p.parameters);
        for (auto& [id, element] : p.graph.elements)
            r.element(element);
        for (OutputSpec& o : p.outputs)
            o.quantity = r.quantity(o.quantity);
        for (SubmodelPort& port : p.ports)
            port.element = r.elementName(port.element);
        for (Experiment& e : p.experiments)
            if (e.model.isEmpty() || kind != NameKind::Element) // another model has other elements
                r.experiment(e);
        if (kind != NameKind::Parameter)
            return;
        for (SubmodelDefinition& d : p.submodels) {
            if (defines(d, from))
                continue;
            r.parameters(d.parameters);
            for (auto& [id, element] : d.graph.elements)
                r.element(element);
        }
    }

    // A definition with its own `to` would capture the global references it has to `from`.
    Diagnostics shadowing(const Project& p, const QString& from, const QString& to)
    {
        Diagnostics errors;
        for (const SubmodelDefinition& d : p.submodels) {
            if (defines(d, from) || !defines(d, to))
                continue;
            Project only;
            only.parameters = d.parameters;
            only.graph = d.graph;
            Renamer probe(NameKind::Parameter, from, from);
            rewriteReferences(only, probe, NameKind::Parameter, from);
            if (probe.hits() > 0)
                errors.error(QStringLiteral("parameter %1").arg(quoted(from)),
                    QStringLiteral(
                        "cannot rename to %1: submodel %2 has its own parameter %1, so its references to the "
                        "global %3 would mean that one")
                        .arg(quoted(to), quoted(d.name), quoted(from)));
        }
        return errors;
    }

    Result<Project> renamed(
        const Project& project, NameKind kind, const QString& what, const QString& from, const QString& to)
    {
        const QString location = QStringLiteral("%1 %2").arg(what, quoted(from));
        Renamer probe(kind, to, to);
        Project scratch = project;
        rewriteReferences(scratch, probe, kind, to);
        if (probe.hits() > 0)
            return Result<Project>::failure(location,
                QStringLiteral(
                    "cannot rename to %1: the project already refers to a %2 of that name (%3 %4), and the "
                    "rename would merge those references with these")
                    .arg(quoted(to), what)
                    .arg(probe.hits())
                    .arg(probe.hits() == 1 ? QStringLiteral("reference") : QStringLiteral("references")));
        Project result = project;
        Renamer renamer(kind, from, to);
        rewriteReferences(result, renamer, kind, from);
        return result;
    }

    Result<Project> refuse(const QString& what, const QString& from, const QString& message)
    {
        return Result<Project>::failure(QStringLiteral("%1 %2").arg(what, quoted(from)), message);
    }

    QString invalidName(const QString& name)
    {
        if (name.isEmpty())
            return QStringLiteral("a name cannot be empty");
        if (name.size() > limits::kMaxNameLength)
            return QStringLiteral("the name is %1 characters long; the limit is %2")
                .arg(name.size())
                .arg(limits::kMaxNameLength);
        if (!isValidName(name))
            return QStringLiteral("invalid name %1: expected an identifier (a letter or '_' followed by "
                                  "letters, digits or '_')")
                .arg(quoted(name));
        return {};
    }

} // namespace

Result<Project> renameElement(const Project& project, ElementId id, const QString& name)
{
    const Element* element = project.graph.element(id);
    if (!element)
        return Result<Project>::failure(
            QStringLiteral("element %1").arg(id.value), QStringLiteral("no such element"));
    const QString what = QStringLiteral("element");
    if (const QString problem = invalidName(name); !problem.isEmpty())
        return refuse(what, element->name, problem);
    if (name == element->name)
        return refuse(what, element->name, QStringLiteral("it is called %1 already").arg(quoted(name)));
    if (project.graph.elementByName(name))
        return refuse(what, element->name, QStringLiteral("another element is called %1").arg(quoted(name)));
    auto result = renamed(project, NameKind::Element, what, element->name, name);
    if (result)
        result->graph.elements.at(id).name = name;
    return result;
}

namespace {

    void collectInstancePaths(const Project& project, const Graph& graph, const QString& definition,
        const QString& prefix, int depth, QStringList& paths)
    {
        constexpr int kMaxDepth = 32; // FlattenOptions::maxDepth: deeper (or a cycle) does not flatten
        if (depth > kMaxDepth)
            return;
        for (const auto& [id, e] : graph.elements) {
            if (!isSubmodelInstance(e.kind) || e.settings.contains(kLibrarySetting))
                continue;
            const QString used = e.settings.value(kDefinitionSetting);
            if (used == definition)
                paths << prefix + e.name;
            if (const SubmodelDefinition* inner = project.submodel(used); inner && used != definition)
                collectInstancePaths(
                    project, inner->graph, definition, prefix + e.name + QLatin1Char('.'), depth + 1, paths);
        }
    }

    // A definition's body as a project of its own, and back.
    Project asScope(const SubmodelDefinition& d)
    {
        Project scope;
        scope.parameters = d.parameters;
        scope.graph = d.graph;
        scope.ports = d.ports;
        return scope;
    }

    void adoptScope(SubmodelDefinition& d, Project scope)
    {
        d.parameters = std::move(scope.parameters);
        d.graph = std::move(scope.graph);
        d.ports = std::move(scope.ports);
    }

} // namespace

QStringList instancePathsOf(const Project& project, const Graph& graph, const QString& definition)
{
    QStringList paths;
    collectInstancePaths(project, graph, definition, QString(), 0, paths);
    return paths;
}

Result<Project> renameDefinitionElement(
    const Project& project, const QString& definition, ElementId id, const QString& name)
{
    const SubmodelDefinition* d = project.submodel(definition);
    const Element* element = d ? d->graph.element(id) : nullptr;
    if (!element)
        return Result<Project>::failure(QStringLiteral("submodel %1").arg(quoted(definition)),
            QStringLiteral("has no element %1").arg(id.value));
    const QString what = QStringLiteral("element");
    const QString from = element->name;
    if (const QString problem = invalidName(name); !problem.isEmpty())
        return refuse(what, from, problem);
    if (name == from)
        return refuse(what, from, QStringLiteral("it is called %1 already").arg(quoted(name)));
    if (d->graph.elementByName(name))
        return refuse(what, from,
            QStringLiteral("another element of %1 is called %2").arg(quoted(definition), quoted(name)));
    auto inside = renamed(asScope(*d), NameKind::Element, what, from, name);
    if (!inside)
        return inside.errors();
    inside->graph.elements.at(id).name = name;

    Project result = project;
    for (const QString& path : instancePathsOf(result, result.graph, definition))
        rewriteElementReferences(result, path + QLatin1Char('.') + from, path + QLatin1Char('.') + name);
    for (SubmodelDefinition& other : result.submodels) {
        if (other.name == definition)
            continue;
        const QStringList paths = instancePathsOf(result, other.graph, definition);
        if (paths.isEmpty())
            continue;
        Project scope = asScope(other);
        for (const QString& path : paths)
            rewriteElementReferences(scope, path + QLatin1Char('.') + from, path + QLatin1Char('.') + name);
        adoptScope(other, std::move(scope));
    }
    for (SubmodelDefinition& target : result.submodels)
        if (target.name == definition)
            adoptScope(target, std::move(inside).value());
    return result;
}

Result<Project> renameParameter(const Project& project, const QString& from, const QString& to)
{
    const QString what = QStringLiteral("parameter");
    const auto entry = std::find_if(
        project.parameters.begin(), project.parameters.end(), [&](const auto& p) { return p.name == from; });
    if (entry == project.parameters.end())
        return refuse(what, from, QStringLiteral("no global parameter has that name"));
    if (const QString problem = invalidName(to); !problem.isEmpty())
        return refuse(what, from, problem);
    if (to == from)
        return refuse(what, from, QStringLiteral("it is called %1 already").arg(quoted(to)));
    if (std::any_of(project.parameters.begin(), project.parameters.end(),
            [&](const auto& p) { return p.name == to; }))
        return refuse(what, from, QStringLiteral("another parameter is called %1").arg(quoted(to)));
    if (const Diagnostics shadowed = shadowing(project, from, to); shadowed.hasErrors())
        return shadowed;
    auto result = renamed(project, NameKind::Parameter, what, from, to);
    if (result)
        result->parameters[static_cast<std::size_t>(entry - project.parameters.begin())].name = to;
    return result;
}

Result<Project> renameOutput(const Project& project, const QString& from, const QString& to)
{
    const QString what = QStringLiteral("output");
    const auto entry = std::find_if(
        project.outputs.begin(), project.outputs.end(), [&](const auto& o) { return o.name == from; });
    if (entry == project.outputs.end())
        return refuse(what, from, QStringLiteral("no output has that name"));
    if (to.isEmpty() || to.size() > limits::kMaxNameLength)
        return refuse(what, from,
            QStringLiteral("an output name must have 1 to %1 characters").arg(limits::kMaxNameLength));
    if (to == from)
        return refuse(what, from, QStringLiteral("it is called %1 already").arg(quoted(to)));
    if (std::any_of(
            project.outputs.begin(), project.outputs.end(), [&](const auto& o) { return o.name == to; }))
        return refuse(what, from, QStringLiteral("another output is called %1").arg(quoted(to)));
    auto result = renamed(project, NameKind::Output, what, from, to);
    if (result)
        result->outputs[static_cast<std::size_t>(entry - project.outputs.begin())].name = to;
    return result;
}

void rewriteElementReferences(Project& project, const QString& from, const QString& to)
{
    Renamer renamer(NameKind::Element, from, to);
    rewriteReferences(project, renamer, NameKind::Element, from);
}

Result<Project> renamePort(
    const Project& project, const QString& definition, const QString& from, const QString& to)
{
    const QString what = QStringLiteral("port");
    Project result = project;
    std::vector<SubmodelPort>* ports = &result.ports;
    if (!definition.isEmpty()) {
        const auto d = std::find_if(result.submodels.begin(), result.submodels.end(),
            [&](const auto& s) { return s.name == definition; });
        if (d == result.submodels.end())
            return refuse(
                what, from, QStringLiteral("no submodel definition is called %1").arg(quoted(definition)));
        ports = &d->ports;
    }
    const auto port
        = std::find_if(ports->begin(), ports->end(), [&](const auto& p) { return p.name == from; });
    if (port == ports->end())
        return refuse(what, from, QStringLiteral("no such port"));
    if (const QString problem = invalidName(to); !problem.isEmpty())
        return refuse(what, from, problem);
    if (std::any_of(ports->begin(), ports->end(), [&](const auto& p) { return p.name == to; }))
        return refuse(what, from, QStringLiteral("another port is called %1").arg(quoted(to)));
    port->name = to;
    if (definition.isEmpty())
        return result; // the project's own ports are named by the files that use it as a component
    // Bond ends at instances of the definition, in the main graph and in every definition.
    const auto renameEnds = [&](Graph& graph) {
        for (auto& [id, bond] : graph.bonds)
            for (PortRef* end : { &bond.from, &bond.to }) {
                const Element* e = graph.element(end->element);
                if (e && isSubmodelInstance(e->kind) && e->settings.value(kDefinitionSetting) == definition
                    && end->port == from)
                    end->port = to;
            }
    };
    renameEnds(result.graph);
    for (SubmodelDefinition& d : result.submodels)
        renameEnds(d.graph);
    return result;
}

} // namespace paynter
