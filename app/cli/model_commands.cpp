// `list`: a project's models, experiments, instance tree, parameter table and outputs;
// `parameters export|import`: the parameter table as CSV.
#include "cli_support.h"
#include "commands.h"

#include "core/experiment/compiled_model.h"
#include "core/io/library.h"
#include "core/io/parameter_csv.h"
#include "core/io/project_file.h"
#include "core/util/text.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>

namespace paynter::cli {

namespace {

    QString siUnitOf(const CompiledModel& model, int index)
    {
        const auto& d = model.dimensions.parameters;
        if (index < 0 || index >= static_cast<int>(d.size()) || !d[static_cast<std::size_t>(index)])
            return {};
        return units::describe(*d[static_cast<std::size_t>(index)]);
    }

    QString toleranceText(const params::Parameter& p)
    {
        const QString tolerance = io::formatTolerance(p);
        if (tolerance.isEmpty())
            return {};
        return QStringLiteral("+-%1 (%2)").arg(tolerance, io::distributionName(p.distribution));
    }

    QJsonArray instancesJson(const std::vector<InstanceInfo>& instances)
    {
        QJsonArray array;
        for (const auto& i : instances)
            array.append(QJsonObject { { QStringLiteral("path"), i.path },
                { QStringLiteral("definition"), i.definition }, { QStringLiteral("source"), i.source },
                { QStringLiteral("depth"), i.depth } });
        return array;
    }

    // The parameter list a command edits: the globals or a local definition's.
    std::vector<params::Parameter>* tableOf(Project& project, const QString& submodel)
    {
        if (submodel.isEmpty())
            return &project.parameters;
        for (auto& d : project.submodels)
            if (d.name == submodel)
                return &d.parameters;
        return nullptr;
    }

    bool writeBytes(const QString& path, const QByteArray& bytes)
    {
        QSaveFile file(path);
        if (file.open(QIODevice::WriteOnly) && file.write(bytes) == bytes.size() && file.commit())
            return true;
        err() << path << ": cannot write: " << file.errorString() << "\n";
        return false;
    }

} // namespace

int list(const QStringList& arguments)
{
    QCommandLineParser parser;
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("print JSON"));
    const QCommandLineOption modelOption(QStringLiteral("model"),
        QStringLiteral("list this model, a submodel definition of the project (default: the main graph)"),
        QStringLiteral("NAME"));
    parser.addOptions({ json, modelOption });
    int code = Ok;
    const auto path = parseProjectArgument(parser, arguments,
        QStringLiteral("Lists a project's models, experiments, submodel instances, parameters (with SI "
                       "values and units) and outputs."),
        code);
    if (!path)
        return code;
    const auto project = load(*path);
    if (!project)
        return ModelError;
    const QString modelName = parser.value(modelOption);
    auto flat = io::flattenProject(*project, modelName, QFileInfo(*path).absolutePath());
    if (!flat) {
        printDiagnostics(*path, flat.errors());
        return ModelError;
    }
    auto model = CompiledModel::build(flat->project);
    if (!model) {
        printDiagnostics(*path, model.errors());
        return ModelError;
    }
    const auto& table = model->system.parameters;
    QStringList definitions;
    for (const auto& d : project->submodels)
        definitions << d.name;
    if (parser.isSet(json)) {
        QJsonArray experiments, parameters, outputs;
        for (const auto& e : project->experiments)
            experiments.append(
                QJsonObject { { QStringLiteral("name"), e.name }, { QStringLiteral("kind"), e.kind },
                    { QStringLiteral("description"), e.description }, { QStringLiteral("model"), e.model } });
        for (int i = 0; i < table.size(); ++i) {
            const auto& p = table.parameter(i);
            parameters.append(QJsonObject { { QStringLiteral("name"), p.name },
                { QStringLiteral("expression"), p.expression }, { QStringLiteral("unit"), p.unit },
                { QStringLiteral("value"), table.value(i) },
                { QStringLiteral("siUnit"), siUnitOf(*model, i) },
                { QStringLiteral("description"), p.description },
                { QStringLiteral("tolerance"), io::formatTolerance(p) },
                { QStringLiteral("distribution"), io::distributionName(p.distribution) } });
        }
        for (const auto& o : project->outputs)
            outputs.append(QJsonObject { { QStringLiteral("name"), o.name },
                { QStringLiteral("quantity"), o.quantity }, { QStringLiteral("unit"), o.unit },
                { QStringLiteral("siUnit"),
                    model->dimensions.quantity(o.quantity).value_or(QuantityUnit {}).unit } });
        out() << QJsonDocument(
            QJsonObject { { QStringLiteral("model"), modelName },
                { QStringLiteral("submodels"), QJsonArray::fromStringList(definitions) },
                { QStringLiteral("experiments"), experiments },
                { QStringLiteral("instances"), instancesJson(flat->instances) },
                { QStringLiteral("parameters"), parameters }, { QStringLiteral("outputs"), outputs } })
                     .toJson(QJsonDocument::Indented);
        return Ok;
    }
    out() << "model: " << (modelName.isEmpty() ? QStringLiteral("the main graph") : modelName) << " ("
          << model->flat.graph.elements.size()
          << " elements flattened); submodel definitions: " << text::listOrNone(definitions) << "\n";
    out() << "experiments:\n";
    for (const auto& e : project->experiments)
        out() << "  " << e.name << " (" << e.kind
              << (e.model.isEmpty() ? QString() : QStringLiteral(", model ") + e.model) << ")"
              << (e.description.isEmpty() ? QString() : QStringLiteral(": ") + e.description) << "\n";
    if (!flat->instances.empty()) {
        out() << "instances:\n";
        for (const auto& i : flat->instances)
            out() << QString(2 * i.depth, QLatin1Char(' ')) << i.path.section(QLatin1Char('.'), -1) << ": "
                  << i.definition << " ("
                  << (i.source == QLatin1String("local") ? QStringLiteral("local")
                                                         : QStringLiteral("library ") + i.source)
                  << ")\n";
    }
    out() << "parameters (SI values):\n";
    for (int i = 0; i < table.size(); ++i) {
        const auto& p = table.parameter(i);
        const QString si = siUnitOf(*model, i);
        const QString tolerance = toleranceText(p);
        out() << "  " << p.name << " = " << p.expression
              << (p.unit.isEmpty() ? QString() : QStringLiteral(" [") + p.unit + QStringLiteral("]"))
              << "  -> " << QString::number(table.value(i), 'g', 10)
              << (si.isEmpty() || si == QLatin1String("1") ? QString() : QLatin1Char(' ') + si)
              << (tolerance.isEmpty() ? QString() : QStringLiteral("  ") + tolerance) << "\n";
    }
    out() << "outputs:\n";
    for (const auto& o : project->outputs) {
        const auto si = model->dimensions.quantity(o.quantity);
        out() << "  " << o.name << " = " << o.quantity << " ["
              << (o.unit.isEmpty() ? (si ? si->unit : QStringLiteral("SI")) : o.unit) << "]\n";
    }
    return Ok;
}

int parameters(const QStringList& arguments)
{
    const QString usage
        = QStringLiteral("Usage: paynter-cli parameters export PROJECT [--submodel NAME] [--out FILE.csv]\n"
                         "       paynter-cli parameters import PROJECT FILE.csv [--submodel NAME] "
                         "[--replace] [--out PROJECT]\n"
                         "CSV columns: name, expression, unit, description, tolerance (\"20%\" relative, "
                         "\"0.5\" absolute), distribution "
                         "(uniform, normal).\n"
                         "import merges by name (rows replace entries of the same name, new names are "
                         "appended); --replace makes the "
                         "CSV the whole table. It writes the project back to PROJECT, or to --out, changing "
                         "only the lines of the parameters it changed.\n");
    QCommandLineParser parser;
    const QCommandLineOption help(
        { QStringLiteral("h"), QStringLiteral("help") }, QStringLiteral("show this help"));
    const QCommandLineOption submodel(QStringLiteral("submodel"),
        QStringLiteral("a local submodel definition's table instead of the globals"), QStringLiteral("NAME"));
    const QCommandLineOption outOption(
        QStringLiteral("out"), QStringLiteral("where to write"), QStringLiteral("FILE"));
    const QCommandLineOption replace(
        QStringLiteral("replace"), QStringLiteral("import: the CSV replaces the whole table"));
    parser.addOptions({ help, submodel, outOption, replace });
    if (!parser.parse(arguments)) {
        err() << "paynter-cli: " << parser.errorText() << "\n\n" << usage;
        return UsageError;
    }
    if (parser.isSet(help)) {
        out() << usage;
        return Ok;
    }
    const QStringList positional = parser.positionalArguments();
    const QString action = positional.value(0);
    const bool exporting = action == QLatin1String("export");
    if (!(exporting && positional.size() == 2)
        && !(action == QLatin1String("import") && positional.size() == 3)) {
        err() << "paynter-cli: expected 'export PROJECT' or 'import PROJECT FILE.csv'\n\n" << usage;
        return UsageError;
    }
    const QString path = positional[1];
    auto project = load(path);
    if (!project)
        return ModelError;
    std::vector<params::Parameter>* table = tableOf(*project, parser.value(submodel));
    if (!table) {
        err() << path << ": no submodel definition '" << parser.value(submodel) << "'\n";
        return UsageError;
    }
    if (exporting) {
        const QByteArray csv = io::parametersToCsv(*table);
        if (!parser.isSet(outOption)) {
            out() << QString::fromUtf8(csv);
            return Ok;
        }
        return writeBytes(parser.value(outOption), csv) ? Ok : ModelError;
    }
    const QString csvPath = positional[2];
    QFile file(csvPath);
    if (!file.open(QIODevice::ReadOnly)) {
        err() << csvPath << ": cannot open: " << file.errorString() << "\n";
        return ModelError;
    }
    auto rows = io::parametersFromCsv(file.read(io::kMaxProjectFileSize), csvPath);
    if (!rows) {
        for (const auto& d : rows.errors())
            err() << d.toString() << "\n";
        return ModelError;
    }
    *table = parser.isSet(replace) ? rows.value() : io::mergeParameters(*table, rows.value());
    if (parser.value(submodel).isEmpty())
        if (auto built = params::ParameterTable::build(*table); !built) {
            printDiagnostics(csvPath, built.errors());
            return ModelError;
        }
    const QString target = parser.isSet(outOption) ? parser.value(outOption) : path;
    // Written as an edit of the file's text, so only the imported parameters' lines change.
    const auto text = io::readProjectText(path);
    if (const Diagnostics saved = io::saveProjectFile(*project, target, text ? &*text : nullptr);
        saved.hasErrors()) {
        printDiagnostics(target, saved);
        return ModelError;
    }
    out() << target << ": " << rows->size() << " parameters imported from " << csvPath << "\n";
    return Ok;
}

} // namespace paynter::cli
