#include "core/io/project_format.h"

#include "core/io/json_reader.h"
#include "core/io/library_format.h"
#include "core/io/parameter_csv.h"
#include "core/io/project_reader.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonParseError>

#include <algorithm>
#include <cmath>
#include <limits>

namespace paynter::io {

QString linearSolverName(LinearSolverKind kind)
{
    switch (kind) {
    case LinearSolverKind::Auto:
        return QStringLiteral("auto");
    case LinearSolverKind::Dense:
        return QStringLiteral("dense");
    case LinearSolverKind::Band:
        return QStringLiteral("band");
    }
    return {};
}

bool linearSolverFromName(const QString& name, LinearSolverKind& kind)
{
    for (auto candidate : { LinearSolverKind::Auto, LinearSolverKind::Dense, LinearSolverKind::Band })
        if (linearSolverName(candidate) == name.toLower()) {
            kind = candidate;
            return true;
        }
    return false;
}

namespace {

QString quoted(const QString& text)
{
    return QLatin1Char('\'') + text + QLatin1Char('\'');
}

// Tolerance and distribution only when they differ from the defaults, so files without
// them are written as before.
QJsonObject writeParameter(const params::Parameter& p)
{
    QJsonObject object { { QStringLiteral("name"), p.name }, { QStringLiteral("expression"), p.expression },
        { QStringLiteral("unit"), p.unit }, { QStringLiteral("description"), p.description } };
    if (p.tolerance != 0.0 || !p.toleranceIsRelative) {
        if (p.toleranceIsRelative)
            object[QStringLiteral("tolerance")] = formatTolerance(p);
        else
            object[QStringLiteral("tolerance")] = p.tolerance;
    }
    if (p.distribution != params::Distribution::Uniform)
        object[QStringLiteral("distribution")] = distributionName(p.distribution);
    return object;
}

QJsonObject writeElement(const Element& element)
{
    QJsonObject object;
    object[QStringLiteral("id")] = static_cast<qint64>(element.id.value);
    object[QStringLiteral("type")] = kindInfo(element.kind).typeName;
    object[QStringLiteral("name")] = element.name;
    object[QStringLiteral("position")] = QJsonArray { element.position.x(), element.position.y() };
    QJsonObject parameters;
    for (auto it = element.parameters.constBegin(); it != element.parameters.constEnd(); ++it)
        parameters[it.key()] = it.value();
    object[QStringLiteral("parameters")] = parameters;
    if (!element.law.isEmpty())
        object[QStringLiteral("law")] = element.law;
    if (!element.inputs.empty()) {
        QJsonArray inputs;
        for (const ElementId input : element.inputs)
            inputs.append(static_cast<qint64>(input.value));
        object[QStringLiteral("inputs")] = inputs;
    }
    if (!element.settings.isEmpty()) {
        QJsonObject settings;
        for (auto it = element.settings.constBegin(); it != element.settings.constEnd(); ++it)
            settings[it.key()] = it.value();
        object[QStringLiteral("settings")] = settings;
    }
    if (!element.table.empty()) {
        QJsonArray table;
        for (const auto& [time, value] : element.table)
            table.append(QJsonArray { time, value });
        object[QStringLiteral("table")] = table;
    }
    return object;
}

QJsonObject writePortRef(const PortRef& ref)
{
    return QJsonObject { { QStringLiteral("element"), static_cast<qint64>(ref.element.value) },
        { QStringLiteral("port"), ref.port } };
}

QJsonObject writeBond(const Bond& bond)
{
    QJsonObject object;
    object[QStringLiteral("id")] = static_cast<qint64>(bond.id.value);
    if (!bond.name.isEmpty())
        object[QStringLiteral("name")] = bond.name;
    object[QStringLiteral("from")] = writePortRef(bond.from);
    object[QStringLiteral("to")] = writePortRef(bond.to);
    return object;
}

QJsonObject writeExperiment(const Experiment& experiment)
{
    const SolverSettings& s = experiment.solver;
    const QJsonObject solver { { QStringLiteral("method"), methodName(s.method) },
        { QStringLiteral("linearSolver"), linearSolverName(s.linearSolver) },
        { QStringLiteral("relTol"), s.relTol }, { QStringLiteral("absTol"), s.absTol },
        { QStringLiteral("maxStep"), s.maxStep },
        { QStringLiteral("maxSteps"), static_cast<qint64>(s.maxSteps) },
        { QStringLiteral("rk4Substeps"), s.rk4Substeps } };
    QJsonObject parameters;
    for (auto it = experiment.parameters.constBegin(); it != experiment.parameters.constEnd(); ++it)
        parameters[it.key()] = it.value();
    QJsonObject result { { QStringLiteral("name"), experiment.name },
        { QStringLiteral("kind"), experiment.kind },
        { QStringLiteral("description"), experiment.description },
        { QStringLiteral("start"), experiment.start }, { QStringLiteral("stop"), experiment.stop },
        { QStringLiteral("outputInterval"), experiment.outputInterval }, { QStringLiteral("solver"), solver },
        { QStringLiteral("outputs"), QJsonArray::fromStringList(experiment.outputs) },
        { QStringLiteral("parameters"), parameters } };
    if (!experiment.model.isEmpty())
        result.insert(QStringLiteral("model"), experiment.model);
    if (!experiment.metrics.empty()) {
        QJsonArray metrics;
        for (const auto& m : experiment.metrics) {
            QJsonObject metric { { QStringLiteral("name"), m.name }, { QStringLiteral("kind"), m.kind } };
            if (!m.output.isEmpty())
                metric.insert(QStringLiteral("output"), m.output);
            if (std::isfinite(m.from))
                metric.insert(QStringLiteral("from"), m.from);
            if (std::isfinite(m.to))
                metric.insert(QStringLiteral("to"), m.to);
            if (!m.options.isEmpty()) {
                QJsonObject options;
                for (auto it = m.options.constBegin(); it != m.options.constEnd(); ++it)
                    options[it.key()] = it.value();
                metric.insert(QStringLiteral("options"), options);
            }
            metrics.append(metric);
        }
        result.insert(QStringLiteral("metrics"), metrics);
    }
    if (!experiment.analysis.isEmpty())
        result.insert(QStringLiteral("analysis"), experiment.analysis);
    return result;
}

// Only when present, so that files without submodels keep their bytes.
void writeSubmodelSections(const Project& project, QJsonObject& root)
{
    if (!project.ports.empty())
        root.insert(QStringLiteral("ports"), writePorts(project.ports));
    if (project.submodels.empty())
        return;
    QJsonArray definitions;
    for (const auto& d : project.submodels) {
        QJsonArray parameters, elements, bonds;
        for (const auto& p : d.parameters)
            parameters.append(writeParameter(p));
        for (const auto& [id, element] : d.graph.elements)
            elements.append(writeElement(element));
        for (const auto& [id, bond] : d.graph.bonds)
            bonds.append(writeBond(bond));
        definitions.append(QJsonObject { { QStringLiteral("name"), d.name },
            { QStringLiteral("description"), d.description }, { QStringLiteral("parameters"), parameters },
            { QStringLiteral("elements"), elements }, { QStringLiteral("bonds"), bonds },
            { QStringLiteral("ports"), writePorts(d.ports) } });
    }
    root.insert(QStringLiteral("submodels"), definitions);
}

QString displayName(const QString& sourceName)
{
    return sourceName.isEmpty() ? QStringLiteral("the project") : quoted(sourceName);
}

// QJsonParseError gives a byte offset; people look for lines and columns.
QString describeOffset(const QByteArray& json, int offset)
{
    int line = 1;
    int column = 1;
    for (int i = 0; i < offset && i < json.size(); ++i) {
        if (json[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return QStringLiteral("line %1, column %2 (byte offset %3)").arg(line).arg(column).arg(offset);
}

} // namespace

std::span<const Migration> migrations()
{
    // Version 1 is the first format; add {1, &upgrade1To2} here when version 2 arrives.
    return {};
}

Diagnostics migrate(QJsonObject& root, int fromVersion, std::span<const Migration> chain, int toVersion)
{
    Diagnostics report;
    const QString location = QStringLiteral("formatVersion");
    for (int version = fromVersion; version < toVersion; ++version) {
        const auto step = std::find_if(
            chain.begin(), chain.end(), [version](const Migration& m) { return m.fromVersion == version; });
        if (step == chain.end()) {
            report.error(location,
                QStringLiteral("cannot upgrade file format version %1: this Paynter has no migration from it")
                    .arg(version));
            return report;
        }
        for (const QString& change : step->upgrade(root))
            report.warning(location,
                QStringLiteral("upgraded from format version %1 to %2: %3")
                    .arg(version)
                    .arg(version + 1)
                    .arg(change));
        root[location] = version + 1;
    }
    return report;
}

Result<Project> readProject(const QByteArray& json, const QString& sourceName, Diagnostics* notes)
{
    return readProject(json, sourceName, notes, migrations(), kFormatVersion, nullptr);
}

Result<Project> readProject(const QByteArray& json, const QString& sourceName, Diagnostics* notes,
    std::span<const Migration> chain, int currentVersion, int* fileVersion)
{
    QJsonParseError parseError;
    const QJsonDocument document = QJsonDocument::fromJson(json, &parseError);
    if (parseError.error != QJsonParseError::NoError)
        return Result<Project>::failure(QString(),
            QStringLiteral("%1 is not valid JSON: %2 at %3")
                .arg(displayName(sourceName), parseError.errorString(),
                    describeOffset(json, parseError.offset)));
    if (!document.isObject())
        return Result<Project>::failure(QString(),
            QStringLiteral("%1 is not a Paynter project: expected a JSON object at the top level, found %2")
                .arg(displayName(sourceName),
                    document.isArray() ? QStringLiteral("an array") : QStringLiteral("nothing")));

    QJsonObject root = document.object();
    Diagnostics errors;
    JsonReader versionReader(errors, nullptr);
    qint64 version = 0;
    const QString versionKey = QStringLiteral("formatVersion");
    if (!root.contains(versionKey))
        return Result<Project>::failure(versionKey,
            QStringLiteral("missing; expected the file format version, an integer (this Paynter writes %1)")
                .arg(kFormatVersion));
    if (!versionReader.readInteger(
            root, QString(), versionKey, Presence::Required, 1, std::numeric_limits<int>::max(), version))
        return errors;
    if (fileVersion)
        *fileVersion = static_cast<int>(version);
    if (version > currentVersion)
        return Result<Project>::failure(versionKey,
            QStringLiteral("file format version %1 is newer than this Paynter supports (%2); open it with a "
                           "newer Paynter")
                .arg(version)
                .arg(currentVersion));
    if (version < currentVersion) {
        const Diagnostics report = migrate(root, static_cast<int>(version), chain, currentVersion);
        if (report.hasErrors())
            return report;
        if (notes)
            notes->append(report);
    }

    Project project = readProjectObject(root, errors, notes);
    if (errors.hasErrors())
        return errors;
    return project;
}

QByteArray writeProject(const Project& project)
{
    QJsonArray parameters;
    for (const auto& p : project.parameters)
        parameters.append(writeParameter(p));
    QJsonArray elements;
    for (const auto& [id, element] : project.graph.elements)
        elements.append(writeElement(element));
    QJsonArray bonds;
    for (const auto& [id, bond] : project.graph.bonds)
        bonds.append(writeBond(bond));
    QJsonArray outputs;
    for (const auto& o : project.outputs)
        outputs.append(QJsonObject { { QStringLiteral("name"), o.name },
            { QStringLiteral("quantity"), o.quantity }, { QStringLiteral("unit"), o.unit } });
    QJsonArray experiments;
    for (const auto& e : project.experiments)
        experiments.append(writeExperiment(e));

    QJsonObject root { { QStringLiteral("formatVersion"), kFormatVersion },
        { QStringLiteral("name"), project.name }, { QStringLiteral("description"), project.description },
        { QStringLiteral("parameters"), parameters }, { QStringLiteral("elements"), elements },
        { QStringLiteral("bonds"), bonds }, { QStringLiteral("outputs"), outputs },
        { QStringLiteral("experiments"), experiments }, { QStringLiteral("ui"), project.ui } };
    writeSubmodelSections(project, root);
    return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

} // namespace paynter::io
