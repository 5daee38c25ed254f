#include "core/io/project_reader.h"

#include "core/io/json_reader.h"
#include "core/io/library_format.h"
#include "core/io/parameter_csv.h"
#include "core/io/project_format.h"
#include "core/model/limits.h"
#include "core/model/validation.h"
#include "core/util/text.h"

#include <QHash>

#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <vector>

namespace paynter::io {

namespace {

    constexpr qint64 kMaxId = std::numeric_limits<std::uint32_t>::max();
    // Counts travel as JSON doubles, which hold integers exactly up to 2^53.
    constexpr qint64 kMaxCount = qint64(1) << 53;

    using text::quoted;
    QString describeKindAndName(const QString& name, ElementKind kind)
    {
        return QStringLiteral("element %1 (%2)").arg(quoted(name), kindInfo(kind).typeName);
    }

    // Turns a parsed JSON root object into a Project, collecting every problem it can find
    // rather than stopping at the first. Cross references (bond ends, signal inputs) are
    // checked against every element id seen, even of elements that had other errors, so one
    // mistake does not cascade into many.
    class ProjectReader {
    public:
        ProjectReader(Diagnostics& errors, Diagnostics* notes)
            : m_json(errors, notes)
            , m_notes(notes)
        {
        }

        Project read(const QJsonObject& root)
        {
            m_json.checkKeys(root, QString(),
                { "formatVersion", "name", "description", "parameters", "elements", "bonds", "outputs",
                    "experiments", "ui", "ports", "submodels" });
            Project project;
            m_json.readString(root, QString(), QStringLiteral("name"), Presence::Optional, project.name);
            m_json.readString(
                root, QString(), QStringLiteral("description"), Presence::Optional, project.description);
            forEachItem(root, QStringLiteral("parameters"),
                [&](const QJsonValue& v, const QString& path) { readParameter(v, path, project); });
            forEachItem(root, QStringLiteral("elements"),
                [&](const QJsonValue& v, const QString& path) { readElement(v, path, project); });
            checkInputReferences();
            forEachItem(root, QStringLiteral("bonds"),
                [&](const QJsonValue& v, const QString& path) { readBond(v, path, project); });
            forEachItem(root, QStringLiteral("outputs"),
                [&](const QJsonValue& v, const QString& path) { readOutput(v, path, project); });
            forEachItem(root, QStringLiteral("experiments"),
                [&](const QJsonValue& v, const QString& path) { readExperiment(v, path, project); });
            if (const auto ui = m_json.lookup(root, QString(), QStringLiteral("ui"), Presence::Optional, {}))
                if (const auto object = m_json.asObject(*ui, QStringLiteral("ui")))
                    project.ui = *object;
            warnAboutUnknownOutputs();
            return project;
        }

    private:
        struct SeenElement {
            QString path;
            QString name;
            std::optional<ElementKind> kind; // unknown if its type was wrong
        };

        JsonReader m_json;
        Diagnostics* m_notes;
        std::map<ElementId, SeenElement> m_elements;
        std::map<BondId, QString> m_bondIds; // id -> path of the bond using it
        // name -> path of the entry using it, one table per namespace
        QHash<QString, QString> m_parameterNames;
        QHash<QString, QString> m_elementNames;
        QHash<QString, QString> m_bondNames;
        QHash<QString, QString> m_outputNames;
        QHash<QString, QString> m_experimentNames;
        // References checked once everything they may refer to has been read: (path, target).
        std::vector<std::pair<QString, ElementId>> m_inputReferences;
        std::vector<std::pair<QString, QString>> m_experimentOutputReferences;

        template <typename ReadItem>
        void forEachItem(const QJsonObject& root, const QString& key, ReadItem readItem)
        {
            forEachItem(root, QString(), key, readItem);
        }

        template <typename ReadItem>
        void forEachItem(
            const QJsonObject& object, const QString& path, const QString& key, ReadItem readItem)
        {
            const auto value = m_json.lookup(object, path, key, Presence::Optional, {});
            if (!value)
                return;
            const QString arrayPath = path.isEmpty() ? key : memberPath(path, key);
            const auto array = m_json.asArray(*value, arrayPath);
            if (!array)
                return;
            if (array->size() > limits::kMaxItems) {
                m_json.error(arrayPath,
                    QStringLiteral("%1 entries; at most %2 are supported")
                        .arg(array->size())
                        .arg(limits::kMaxItems));
                return;
            }
            for (qsizetype i = 0; i < array->size(); ++i)
                readItem(array->at(i), itemPath(arrayPath, i));
        }

        // Reports a name already used by another entry of the same kind; remembers it otherwise.
        bool claimName(QHash<QString, QString>& used, const QString& name, const QString& what,
            const QString& ownerPath, const QString& namePath)
        {
            if (name.size() > limits::kMaxNameLength) {
                m_json.error(namePath,
                    QStringLiteral("%1 name is %2 characters long; the limit is %3")
                        .arg(what)
                        .arg(name.size())
                        .arg(limits::kMaxNameLength));
                return false;
            }
            const auto it = used.constFind(name);
            if (it != used.constEnd()) {
                m_json.error(namePath,
                    QStringLiteral("duplicate %1 name %2 (also used by %3); names must be unique")
                        .arg(what, quoted(name), it.value()));
                return false;
            }
            used.insert(name, ownerPath);
            return true;
        }

        void checkIdentifier(const QString& name, const QString& path)
        {
            // Over-long names are reported by claimName, with their length rather than their text.
            if (name.size() <= limits::kMaxNameLength && !isValidName(name))
                m_json.error(path,
                    QStringLiteral("invalid name %1: expected an identifier (a letter or '_' followed by "
                                   "letters, digits or '_')")
                        .arg(quoted(name)));
        }

        void readParameter(const QJsonValue& value, const QString& path, Project& project)
        {
            const auto object = m_json.asObject(value, path);
            if (!object)
                return;
            m_json.checkKeys(
                *object, path, { "name", "expression", "unit", "description", "tolerance", "distribution" });
            params::Parameter parameter;
            if (m_json.readString(
                    *object, path, QStringLiteral("name"), Presence::Required, parameter.name)) {
                if (parameter.name.isEmpty())
                    m_json.error(memberPath(path, QStringLiteral("name")),
                        QStringLiteral("expected a non-empty name"));
                else
                    claimName(m_parameterNames, parameter.name, QStringLiteral("parameter"), path,
                        memberPath(path, QStringLiteral("name")));
            }
            if (const auto v = m_json.lookup(*object, path, QStringLiteral("expression"), Presence::Required,
                    QStringLiteral("an expression (a string or a number)")))
                parameter.expression = m_json.asExpression(*v, memberPath(path, QStringLiteral("expression")))
                                           .value_or(QString());
            m_json.readString(*object, path, QStringLiteral("unit"), Presence::Optional, parameter.unit);
            m_json.readString(
                *object, path, QStringLiteral("description"), Presence::Optional, parameter.description);
            readTolerance(*object, path, parameter);
            project.parameters.push_back(std::move(parameter));
        }

        // "20%" is relative (stored as 0.2), a number or "0.5" absolute; see core/io/parameter_csv.h.
        void readTolerance(const QJsonObject& object, const QString& path, params::Parameter& parameter)
        {
            if (const auto v
                = m_json.lookup(object, path, QStringLiteral("tolerance"), Presence::Optional, {})) {
                const QString where = memberPath(path, QStringLiteral("tolerance"));
                QString error;
                if (v->isDouble() && std::isfinite(v->toDouble()) && v->toDouble() >= 0.0) {
                    parameter.tolerance = v->toDouble();
                    parameter.toleranceIsRelative = false;
                } else if (!v->isString()) {
                    m_json.error(where,
                        QStringLiteral("expected a tolerance such as \"20%\" or 0.5, found %1")
                            .arg(describeJsonType(*v)));
                } else if (const auto tolerance = parseTolerance(v->toString(), &error)) {
                    parameter.tolerance = tolerance->tolerance;
                    parameter.toleranceIsRelative = tolerance->relative;
                } else {
                    m_json.error(where, error);
                }
            }
            QString distribution;
            if (m_json.readString(
                    object, path, QStringLiteral("distribution"), Presence::Optional, distribution)
                && !distribution.isEmpty() && !distributionFromName(distribution, parameter.distribution))
                m_json.error(memberPath(path, QStringLiteral("distribution")),
                    QStringLiteral("unknown distribution %1; expected uniform or normal")
                        .arg(quoted(distribution)));
        }

        void readElement(const QJsonValue& value, const QString& path, Project& project)
        {
            const auto object = m_json.asObject(value, path);
            if (!object)
                return;
            m_json.checkKeys(*object, path,
                { "id", "type", "name", "position", "parameters", "law", "inputs", "settings", "table",
                    "notes" });
            Element element;
            bool idUsable = false;
            qint64 id = 0;
            if (m_json.readInteger(*object, path, QStringLiteral("id"), Presence::Required, 1, kMaxId, id)) {
                element.id = ElementId { static_cast<std::uint32_t>(id) };
                const auto seen = m_elements.find(element.id);
                if (seen != m_elements.end())
                    m_json.error(memberPath(path, QStringLiteral("id")),
                        QStringLiteral("duplicate element id %1 (also used by %2); ids must be unique")
                            .arg(id)
                            .arg(seen->second.path));
                else
                    idUsable = true;
            }
            std::optional<ElementKind> kind;
            QString typeName;
            if (m_json.readString(*object, path, QStringLiteral("type"), Presence::Required, typeName)) {
                kind = kindFromTypeName(typeName);
                if (!kind)
                    m_json.error(memberPath(path, QStringLiteral("type")),
                        QStringLiteral("unknown element type %1; expected one of: %2")
                            .arg(quoted(typeName), allTypeNames().join(QStringLiteral(", "))));
            }
            if (m_json.readString(*object, path, QStringLiteral("name"), Presence::Required, element.name)) {
                checkIdentifier(element.name, memberPath(path, QStringLiteral("name")));
                claimName(m_elementNames, element.name, QStringLiteral("element"), path,
                    memberPath(path, QStringLiteral("name")));
            }
            if (const auto position
                = m_json.lookup(*object, path, QStringLiteral("position"), Presence::Optional, {}))
                if (const auto xy = m_json.asNumberPair(
                        *position, memberPath(path, QStringLiteral("position")), QStringLiteral("[x, y]")))
                    element.position = QPointF(xy->first, xy->second);
            element.parameters = m_json.readExpressionMap(*object, path, QStringLiteral("parameters"));
            if (kind && !isSubmodelInstance(*kind)) // an instance's overrides are checked when flattening
                warnAboutUnknownParameters(
                    *kind, element.parameters, memberPath(path, QStringLiteral("parameters")));
            if (m_json.readString(*object, path, QStringLiteral("law"), Presence::Optional, element.law)
                && element.law.size() > limits::kMaxExpressionLength)
                m_json.error(memberPath(path, QStringLiteral("law")),
                    QStringLiteral("law is %1 characters long; the limit is %2")
                        .arg(element.law.size())
                        .arg(limits::kMaxExpressionLength));
            readInputs(*object, path, element);
            readSettings(*object, path, element);
            readTable(*object, path, element);
            if (m_json.readString(*object, path, QStringLiteral("notes"), Presence::Optional, element.notes)
                && element.notes.size() > limits::kMaxNotesLength)
                m_json.error(memberPath(path, QStringLiteral("notes")),
                    QStringLiteral("notes are %1 characters long; the limit is %2")
                        .arg(element.notes.size())
                        .arg(limits::kMaxNotesLength));

            if (!idUsable)
                return;
            m_elements[element.id] = SeenElement { path, element.name, kind };
            if (kind) {
                element.kind = *kind;
                project.graph.elements.emplace(element.id, std::move(element));
            }
        }

        // A parameter the kind does not define is most likely a misspelling. The file stays
        // loadable (so it can be opened and fixed); the equation builder refuses it.
        void warnAboutUnknownParameters(
            ElementKind kind, const QMap<QString, QString>& parameters, const QString& path)
        {
            if (!m_notes)
                return;
            QStringList known;
            for (const auto& spec : kindInfo(kind).parameters)
                known << spec.name;
            for (auto it = parameters.constBegin(); it != parameters.constEnd(); ++it)
                if (!known.contains(it.key()))
                    m_notes->warning(memberPath(path, it.key()),
                        QStringLiteral("%1 elements have no parameter %2 (%3)")
                            .arg(kindInfo(kind).typeName, quoted(it.key()),
                                known.isEmpty()
                                    ? QStringLiteral("they have none")
                                    : QStringLiteral("they have ") + known.join(QStringLiteral(", "))));
        }

        void readInputs(const QJsonObject& object, const QString& path, Element& element)
        {
            const auto value = m_json.lookup(object, path, QStringLiteral("inputs"), Presence::Optional, {});
            if (!value)
                return;
            const QString inputsPath = memberPath(path, QStringLiteral("inputs"));
            const auto array = m_json.asArray(*value, inputsPath);
            if (!array)
                return;
            for (qsizetype i = 0; i < array->size(); ++i) {
                const QString inputPath = itemPath(inputsPath, i);
                if (const auto id = m_json.asInteger(array->at(i), inputPath, 1, kMaxId)) {
                    const ElementId input { static_cast<std::uint32_t>(*id) };
                    element.inputs.push_back(input);
                    m_inputReferences.emplace_back(inputPath, input);
                }
            }
        }

        void checkInputReferences()
        {
            for (const auto& [path, id] : m_inputReferences)
                if (!m_elements.contains(id))
                    m_json.error(path, QStringLiteral("no element has id %1").arg(id.value));
        }

        void readSettings(const QJsonObject& object, const QString& path, Element& element)
        {
            const auto value
                = m_json.lookup(object, path, QStringLiteral("settings"), Presence::Optional, {});
            if (!value)
                return;
            const QString settingsPath = memberPath(path, QStringLiteral("settings"));
            const auto settings = m_json.asObject(*value, settingsPath);
            if (!settings)
                return;
            for (auto it = settings->constBegin(); it != settings->constEnd(); ++it) {
                if (it.key().isEmpty()) {
                    m_json.error(settingsPath, QStringLiteral("a setting name is empty"));
                    continue;
                }
                if (const auto text = m_json.asString(it.value(), memberPath(settingsPath, it.key())))
                    element.settings.insert(it.key(), *text);
            }
        }

        void readTable(const QJsonObject& object, const QString& path, Element& element)
        {
            const auto value = m_json.lookup(object, path, QStringLiteral("table"), Presence::Optional, {});
            if (!value)
                return;
            const QString tablePath = memberPath(path, QStringLiteral("table"));
            const auto rows = m_json.asArray(*value, tablePath);
            if (!rows)
                return;
            for (qsizetype i = 0; i < rows->size(); ++i) {
                const QString rowPath = itemPath(tablePath, i);
                const auto row = m_json.asNumberPair(rows->at(i), rowPath, QStringLiteral("[time, value]"));
                if (!row)
                    continue;
                // Interpolation divides by the time step, so equal times would divide by zero.
                if (!element.table.empty() && !(row->first > element.table.back().first))
                    m_json.error(rowPath,
                        QStringLiteral("times must increase: %1 does not come after %2")
                            .arg(row->first)
                            .arg(element.table.back().first));
                element.table.push_back(*row);
            }
        }

        std::optional<PortRef> readBondEnd(
            const QJsonObject& bond, const QString& bondPath, const QString& key)
        {
            const auto value = m_json.lookup(bond, bondPath, key, Presence::Required,
                QStringLiteral("an object {\"element\": id, \"port\": name}"));
            if (!value)
                return std::nullopt;
            const QString endPath = memberPath(bondPath, key);
            const auto end = m_json.asObject(*value, endPath);
            if (!end)
                return std::nullopt;
            m_json.checkKeys(*end, endPath, { "element", "port" });
            qint64 id = 0;
            const bool idOk = m_json.readInteger(
                *end, endPath, QStringLiteral("element"), Presence::Required, 1, kMaxId, id);
            const bool hasPort = end->contains(QStringLiteral("port"));
            PortRef ref;
            if (!m_json.readString(*end, endPath, QStringLiteral("port"), Presence::Optional, ref.port))
                return std::nullopt;
            if (!idOk)
                return std::nullopt;
            ref.element = ElementId { static_cast<std::uint32_t>(id) };
            const auto seen = m_elements.find(ref.element);
            if (seen == m_elements.end()) {
                m_json.error(memberPath(endPath, QStringLiteral("element")),
                    QStringLiteral("no element has id %1").arg(id));
                return std::nullopt;
            }
            if (!seen->second.kind)
                return ref; // its type was already reported as wrong
            const ElementKind kind = *seen->second.kind;
            const QStringList ports = portNames(kind);
            const QString what = describeKindAndName(seen->second.name, kind);
            if (isSubmodelInstance(kind)) {
                // The definition, perhaps a library file, names the ports; flattening checks them.
                if (ref.port.isEmpty())
                    m_json.error(memberPath(endPath, QStringLiteral("port")),
                        QStringLiteral("missing; %1 is a submodel instance, so the port must be named")
                            .arg(what));
                return ref;
            }
            if (ports.isEmpty()) {
                m_json.error(memberPath(endPath, QStringLiteral("element")),
                    QStringLiteral(
                        "%1 is a signal block and has no power ports; bonds connect power elements")
                        .arg(what));
                return std::nullopt;
            }
            const QString portPath = memberPath(endPath, QStringLiteral("port"));
            if (!hasPort) {
                if (ports.size() == 1)
                    ref.port = ports.front();
                else
                    m_json.error(portPath,
                        QStringLiteral("missing; %1 has ports %2, so the port must be named")
                            .arg(what, ports.join(QStringLiteral(", "))));
            } else if (!ports.contains(ref.port)) {
                m_json.error(portPath,
                    QStringLiteral("%1 has no port %2; expected one of: %3")
                        .arg(what, quoted(ref.port), ports.join(QStringLiteral(", "))));
            }
            return ref;
        }

        void readBond(const QJsonValue& value, const QString& path, Project& project)
        {
            const auto object = m_json.asObject(value, path);
            if (!object)
                return;
            m_json.checkKeys(*object, path, { "id", "name", "from", "to" });
            Bond bond;
            bool idUsable = false;
            qint64 id = 0;
            if (m_json.readInteger(*object, path, QStringLiteral("id"), Presence::Required, 1, kMaxId, id)) {
                bond.id = BondId { static_cast<std::uint32_t>(id) };
                const auto seen = m_bondIds.find(bond.id);
                if (seen != m_bondIds.end())
                    m_json.error(memberPath(path, QStringLiteral("id")),
                        QStringLiteral("duplicate bond id %1 (also used by %2); ids must be unique")
                            .arg(id)
                            .arg(seen->second));
                else
                    idUsable = true;
            }
            if (m_json.readString(*object, path, QStringLiteral("name"), Presence::Optional, bond.name)
                && !bond.name.isEmpty()) {
                checkIdentifier(bond.name, memberPath(path, QStringLiteral("name")));
                claimName(m_bondNames, bond.name, QStringLiteral("bond"), path,
                    memberPath(path, QStringLiteral("name")));
            }
            const auto from = readBondEnd(*object, path, QStringLiteral("from"));
            const auto to = readBondEnd(*object, path, QStringLiteral("to"));
            if (from && to && from->element == to->element)
                m_json.error(memberPath(memberPath(path, QStringLiteral("to")), QStringLiteral("element")),
                    QStringLiteral("a bond must connect two different elements, but both ends are element %1")
                        .arg(from->element.value));
            if (!idUsable)
                return;
            m_bondIds[bond.id] = path;
            if (from && to) {
                bond.from = *from;
                bond.to = *to;
                project.graph.bonds.emplace(bond.id, std::move(bond));
            }
        }

        void readOutput(const QJsonValue& value, const QString& path, Project& project)
        {
            const auto object = m_json.asObject(value, path);
            if (!object)
                return;
            m_json.checkKeys(*object, path, { "name", "quantity", "unit" });
            OutputSpec output;
            if (m_json.readString(*object, path, QStringLiteral("name"), Presence::Required, output.name)) {
                if (output.name.isEmpty())
                    m_json.error(memberPath(path, QStringLiteral("name")),
                        QStringLiteral("expected a non-empty name"));
                else
                    claimName(m_outputNames, output.name, QStringLiteral("output"), path,
                        memberPath(path, QStringLiteral("name")));
            }
            if (m_json.readString(
                    *object, path, QStringLiteral("quantity"), Presence::Required, output.quantity)
                && output.quantity.isEmpty())
                m_json.error(memberPath(path, QStringLiteral("quantity")),
                    QStringLiteral(
                        "expected a quantity such as \"C1.e\", \"B3.f\" or a signal block's name"));
            m_json.readString(*object, path, QStringLiteral("unit"), Presence::Optional, output.unit);
            project.outputs.push_back(std::move(output));
        }

        void readSolver(const QJsonObject& experiment, const QString& path, SolverSettings& solver)
        {
            const auto value
                = m_json.lookup(experiment, path, QStringLiteral("solver"), Presence::Optional, {});
            if (!value)
                return;
            const QString solverPath = memberPath(path, QStringLiteral("solver"));
            const auto object = m_json.asObject(*value, solverPath);
            if (!object)
                return;
            m_json.checkKeys(*object, solverPath,
                { "method", "linearSolver", "relTol", "absTol", "maxStep", "maxSteps", "rk4Substeps" });
            QString method;
            if (m_json.readString(*object, solverPath, QStringLiteral("method"), Presence::Optional, method)
                && !method.isEmpty() && !methodFromName(method, solver.method))
                m_json.error(memberPath(solverPath, QStringLiteral("method")),
                    QStringLiteral("unknown method %1; expected one of: auto, exact, adams, bdf, rk4 "
                                   "(cvode-adams, cvode-bdf), arkode-esdirk4, arkode-sdirk4, arkode-kvaerno5")
                        .arg(quoted(method)));
            QString linearSolver;
            if (m_json.readString(
                    *object, solverPath, QStringLiteral("linearSolver"), Presence::Optional, linearSolver)
                && !linearSolver.isEmpty() && !linearSolverFromName(linearSolver, solver.linearSolver))
                m_json.error(memberPath(solverPath, QStringLiteral("linearSolver")),
                    QStringLiteral("unknown linear solver %1; expected one of: auto, dense, band")
                        .arg(quoted(linearSolver)));
            m_json.readNumber(
                *object, solverPath, QStringLiteral("relTol"), Presence::Optional, solver.relTol);
            m_json.readNumber(
                *object, solverPath, QStringLiteral("absTol"), Presence::Optional, solver.absTol);
            m_json.readNumber(
                *object, solverPath, QStringLiteral("maxStep"), Presence::Optional, solver.maxStep);
            qint64 maxSteps = solver.maxSteps;
            if (m_json.readInteger(*object, solverPath, QStringLiteral("maxSteps"), Presence::Optional, 1,
                    kMaxCount, maxSteps))
                solver.maxSteps = static_cast<long>(maxSteps);
            qint64 substeps = solver.rk4Substeps;
            if (m_json.readInteger(*object, solverPath, QStringLiteral("rk4Substeps"), Presence::Optional, 1,
                    std::numeric_limits<int>::max(), substeps))
                solver.rk4Substeps = static_cast<int>(substeps);
        }

        void readExperiment(const QJsonValue& value, const QString& path, Project& project)
        {
            const auto object = m_json.asObject(value, path);
            if (!object)
                return;
            m_json.checkKeys(*object, path,
                { "name", "kind", "description", "start", "stop", "outputInterval", "solver", "outputs",
                    "parameters", "model", "metrics", "analysis" });
            Experiment experiment;
            if (m_json.readString(
                    *object, path, QStringLiteral("name"), Presence::Required, experiment.name)) {
                if (experiment.name.isEmpty())
                    m_json.error(memberPath(path, QStringLiteral("name")),
                        QStringLiteral("expected a non-empty name"));
                else
                    claimName(m_experimentNames, experiment.name, QStringLiteral("experiment"), path,
                        memberPath(path, QStringLiteral("name")));
            }
            if (m_json.readString(*object, path, QStringLiteral("kind"), Presence::Optional, experiment.kind)
                && experiment.kind.isEmpty())
                m_json.error(memberPath(path, QStringLiteral("kind")),
                    QStringLiteral("expected a kind such as \"transient\""));
            m_json.readString(
                *object, path, QStringLiteral("description"), Presence::Optional, experiment.description);
            m_json.readNumber(*object, path, QStringLiteral("start"), Presence::Optional, experiment.start);
            m_json.readNumber(*object, path, QStringLiteral("stop"), Presence::Optional, experiment.stop);
            m_json.readNumber(*object, path, QStringLiteral("outputInterval"), Presence::Optional,
                experiment.outputInterval);
            readSolver(*object, path, experiment.solver);
            if (const auto outputs
                = m_json.lookup(*object, path, QStringLiteral("outputs"), Presence::Optional, {})) {
                const QString outputsPath = memberPath(path, QStringLiteral("outputs"));
                if (const auto array = m_json.asArray(*outputs, outputsPath))
                    for (qsizetype i = 0; i < array->size(); ++i)
                        if (const auto name = m_json.asString(array->at(i), itemPath(outputsPath, i))) {
                            experiment.outputs << *name;
                            m_experimentOutputReferences.emplace_back(itemPath(outputsPath, i), *name);
                        }
            }
            experiment.parameters = m_json.readExpressionMap(*object, path, QStringLiteral("parameters"));
            m_json.readString(*object, path, QStringLiteral("model"), Presence::Optional, experiment.model);
            forEachItem(*object, path, QStringLiteral("metrics"),
                [&](const QJsonValue& v, const QString& metricPath) {
                    readMetric(v, metricPath, experiment);
                });
            if (const auto analysis
                = m_json.lookup(*object, path, QStringLiteral("analysis"), Presence::Optional, {})) {
                if (analysis->isObject())
                    experiment.analysis = analysis->toObject();
                else
                    m_json.error(
                        memberPath(path, QStringLiteral("analysis")), QStringLiteral("expected an object"));
            }
            project.experiments.push_back(std::move(experiment));
        }

        void readMetric(const QJsonValue& value, const QString& path, Experiment& experiment)
        {
            const auto object = m_json.asObject(value, path);
            if (!object)
                return;
            m_json.checkKeys(*object, path, { "name", "kind", "output", "from", "to", "options" });
            MetricSpec metric;
            m_json.readString(*object, path, QStringLiteral("name"), Presence::Required, metric.name);
            m_json.readString(*object, path, QStringLiteral("kind"), Presence::Required, metric.kind);
            m_json.readString(*object, path, QStringLiteral("output"), Presence::Optional, metric.output);
            m_json.readNumber(*object, path, QStringLiteral("from"), Presence::Optional, metric.from);
            m_json.readNumber(*object, path, QStringLiteral("to"), Presence::Optional, metric.to);
            metric.options = m_json.readExpressionMap(*object, path, QStringLiteral("options"));
            experiment.metrics.push_back(std::move(metric));
        }

        // A dangling output name only matters when the experiment runs, and editing the outputs
        // must not make a file unloadable, so it is a warning.
        void warnAboutUnknownOutputs()
        {
            if (!m_notes)
                return;
            for (const auto& [path, name] : m_experimentOutputReferences)
                if (!m_outputNames.contains(name))
                    m_notes->warning(path, QStringLiteral("no output is named %1").arg(quoted(name)));
        }
    };

} // namespace

Project readProjectObject(const QJsonObject& root, Diagnostics& errors, Diagnostics* notes)
{
    Project project = ProjectReader(errors, notes).read(root);
    readSubmodelSections(root, project, errors, notes);
    return project;
}

} // namespace paynter::io
