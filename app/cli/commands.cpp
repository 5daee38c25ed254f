#include "commands.h"

#include "cli_support.h"
#include "plot_output.h"

#include "core/analysis/run_pool.h"
#include "core/equations/listing.h"
#include "core/experiment/compiled_model.h"
#include "core/experiment/transient.h"
#include "core/io/project_file.h"
#include "core/io/result_files.h"
#include "core/kinds/run_experiment.h"

#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSet>
#include <QTextStream>

#include <optional>

namespace paynter::cli {

// Shared by the verbs (cli_support.h).
QTextStream& out()
{
    static QTextStream stream(stdout);
    return stream;
}
QTextStream& err()
{
    static QTextStream stream(stderr);
    return stream;
}

void printDiagnostics(const QString& project, const Diagnostics& diagnostics)
{
    for (const auto& d : diagnostics)
        err() << project << ": " << d.toString() << "\n";
    err().flush();
}

// Parses the verb's arguments; on --help prints and returns Ok through `exitCode`.
std::optional<QString> parseProjectArgument(
    QCommandLineParser& parser, const QStringList& arguments, const QString& description, int& exitCode)
{
    parser.setApplicationDescription(description);
    parser.addPositionalArgument(QStringLiteral("PROJECT"), QStringLiteral("the .bgproj file"));
    const QCommandLineOption help(
        { QStringLiteral("h"), QStringLiteral("help") }, QStringLiteral("show this help"));
    parser.addOption(help);
    if (!parser.parse(arguments)) {
        err() << "paynter-cli: " << parser.errorText() << "\n\n" << parser.helpText();
        exitCode = UsageError;
        return std::nullopt;
    }
    if (parser.isSet(help)) {
        out() << parser.helpText();
        exitCode = Ok;
        return std::nullopt;
    }
    if (parser.positionalArguments().size() != 1) {
        err() << "paynter-cli: expected exactly one PROJECT\n\n" << parser.helpText();
        exitCode = UsageError;
        return std::nullopt;
    }
    return parser.positionalArguments().front();
}

std::optional<Project> load(const QString& path)
{
    auto project = io::loadProjectFile(path);
    if (!project) {
        printDiagnostics(path, project.errors());
        return std::nullopt;
    }
    return std::move(project.value());
}

namespace {

    // The main graph unless only models are used, and every experiment's model.
    QStringList modelsToCheck(const Project& project, const std::optional<QString>& only)
    {
        if (only)
            return { *only };
        QStringList models;
        for (const auto& e : project.experiments)
            if (!e.model.isEmpty() && !models.contains(e.model))
                models << e.model;
        if (!project.graph.elements.empty() || models.isEmpty())
            models.prepend(QString());
        return models;
    }

    bool parseSets(const QStringList& sets, QMap<QString, QString>& overrides)
    {
        for (const QString& set : sets) {
            const int eq = static_cast<int>(set.indexOf(QLatin1Char('=')));
            if (eq <= 0) {
                err() << "paynter-cli: --set expects NAME=VALUE, got '" << set << "'\n";
                return false;
            }
            overrides.insert(set.left(eq).trimmed(), set.mid(eq + 1).trimmed());
        }
        return true;
    }

    // --threads N: a positive integer, or nullopt when not given; false after a usage error.
    bool parseThreads(
        const QCommandLineParser& parser, const QCommandLineOption& option, std::optional<int>& threads)
    {
        if (!parser.isSet(option))
            return true;
        bool ok = false;
        const int n = parser.value(option).toInt(&ok);
        if (!ok || n < 1) {
            err() << "paynter-cli: --threads expects a positive integer, got '" << parser.value(option)
                  << "'\n";
            return false;
        }
        threads = n;
        return true;
    }

} // namespace

int check(const QStringList& arguments)
{
    QCommandLineParser parser;
    int code = Ok;
    const QCommandLineOption modelOption(QStringLiteral("model"),
        QStringLiteral(
            "check only this model, a submodel definition of the project (default: the main graph and every "
            "experiment's model)"),
        QStringLiteral("NAME"));
    parser.addOption(modelOption);
    const auto path = parseProjectArgument(parser, arguments,
        QStringLiteral("Checks a project: structure, submodels, parameters, dimensions and units, causality "
                       "and equations.\n"
                       "Exit code 0 when it can be simulated and its dimensions agree, 1 otherwise."),
        code);
    if (!path)
        return code;
    const auto project = load(*path);
    if (!project)
        return ModelError;
    const QString directory = QFileInfo(*path).absolutePath();
    int status = Ok;
    QSet<QString> printed;
    for (const QString& name : modelsToCheck(
             *project, parser.isSet(modelOption) ? parser.value(modelOption) : std::optional<QString>())) {
        const QString label = name.isEmpty() ? *path : QStringLiteral("%1: model '%2'").arg(*path, name);
        auto model = CompiledModel::build(*project, {}, name, directory);
        if (!model) {
            printDiagnostics(label, model.errors());
            status = ModelError;
            continue;
        }
        printDiagnostics(label, model->notes);
        printDiagnostics(label, model->dimensions.notes);
        printDiagnostics(label, model->dimensions.problems);
        for (const Diagnostics* shown :
            { &model->notes, &model->dimensions.notes, &model->dimensions.problems })
            for (const Diagnostic& d : *shown)
                printed.insert(d.toString());
        if (model->dimensions.problems.hasErrors()) {
            status = ModelError;
            continue;
        }
        const Graph& graph = model->flat.graph;
        out() << label << ": ok: " << graph.elements.size() << " elements, " << graph.bonds.size()
              << " bonds, " << model->system.states.size() << " states, " << model->system.equations.size()
              << " equations, " << model->causality.derivativeStorage.size() << " in derivative causality, "
              << model->system.loops().size() << " algebraic loops\n";
    }
    // Every experiment's settings, children and outputs, as a run would find them; what the
    // model checks above printed already (its notes) is not repeated.
    const std::optional<QString> onlyModel
        = parser.isSet(modelOption) ? parser.value(modelOption) : std::optional<QString>();
    for (const Experiment& experiment : project->experiments) {
        if (onlyModel && experiment.model != *onlyModel)
            continue;
        const Diagnostics found
            = checkExperiment(kinds::RunContext { *project, {}, nullptr, directory, nullptr }, experiment);
        Diagnostics fresh;
        for (const Diagnostic& d : found)
            if (!printed.contains(d.toString()))
                fresh.add(d);
        printDiagnostics(*path, fresh);
        if (found.hasErrors())
            status = ModelError;
    }
    return status;
}

int equations(const QStringList& arguments)
{
    QCommandLineParser parser;
    const QCommandLineOption format(QStringLiteral("format"), QStringLiteral("text (default) or latex"),
        QStringLiteral("FORMAT"), QStringLiteral("text"));
    const QCommandLineOption modelOption(QStringLiteral("model"),
        QStringLiteral("the model to list, a submodel definition of the project (default: the main graph)"),
        QStringLiteral("NAME"));
    parser.addOptions({ format, modelOption });
    int code = Ok;
    const auto path
        = parseProjectArgument(parser, arguments, QStringLiteral("Prints the equations of a project."), code);
    if (!path)
        return code;
    const QString formatName = parser.value(format);
    if (formatName != QLatin1String("text") && formatName != QLatin1String("latex")) {
        err() << "paynter-cli: --format must be text or latex, got '" << formatName << "'\n";
        return UsageError;
    }
    const auto project = load(*path);
    if (!project)
        return ModelError;
    auto model
        = CompiledModel::build(*project, {}, parser.value(modelOption), QFileInfo(*path).absolutePath());
    if (!model) {
        printDiagnostics(*path, model.errors());
        return ModelError;
    }
    out() << equations::listing(model->system,
        formatName == QLatin1String("latex") ? equations::ListingFormat::Latex
                                             : equations::ListingFormat::Text);
    return Ok;
}

int run(const QStringList& arguments)
{
    QCommandLineParser parser;
    const QCommandLineOption experiment(
        QStringLiteral("experiment"), QStringLiteral("run only this experiment"), QStringLiteral("NAME"));
    const QCommandLineOption all(QStringLiteral("all"), QStringLiteral("run every experiment (the default)"));
    const QCommandLineOption set(QStringLiteral("set"),
        QStringLiteral("override a parameter for this run (repeatable)"), QStringLiteral("NAME=VALUE"));
    const QCommandLineOption outDir(QStringLiteral("out"),
        QStringLiteral("output directory (default: results)"), QStringLiteral("DIR"),
        QStringLiteral("results"));
    const QCommandLineOption shard(QStringLiteral("shard"),
        QStringLiteral("run only part K of N of a parameter_sweep or monte_carlo (with --experiment); join "
                       "the parts with 'merge'"),
        QStringLiteral("K/N"));
    const QCommandLineOption plot(QStringLiteral("plot"),
        QStringLiteral("also draw each experiment's standard plot as DIR/NAME.FORMAT (png, svg or pdf)"),
        QStringLiteral("FORMAT"));
    const QCommandLineOption threadsOption(QStringLiteral("threads"),
        QStringLiteral("worker threads of every run, its nested studies included (default: PAYNTER_THREADS, "
                       "else each experiment's threads setting, else the cores)"),
        QStringLiteral("N"));
    parser.addOptions({ experiment, all, set, outDir, shard, plot, threadsOption });
    int code = Ok;
    const auto path = parseProjectArgument(parser, arguments,
        QStringLiteral("Runs experiments and writes DIR/NAME.csv and DIR/NAME.json for each."), code);
    if (!path)
        return code;
    if (parser.isSet(experiment) && parser.isSet(all)) {
        err() << "paynter-cli: use either --experiment or --all\n";
        return UsageError;
    }
    if (parser.isSet(plot) && !isPlotFormat(parser.value(plot))) {
        err() << "paynter-cli: --plot must be png, svg or pdf, got '" << parser.value(plot) << "'\n";
        return UsageError;
    }
    QMap<QString, QString> overrides;
    if (!parseSets(parser.values(set), overrides))
        return UsageError;
    std::optional<int> threads;
    if (!parseThreads(parser, threadsOption, threads))
        return UsageError;
    if (threads && parser.isSet(shard)) { // a shard's points run on a pool of their own (core/analysis/shard)
        err() << "paynter-cli: --threads does not apply to --shard; set PAYNTER_THREADS instead\n";
        return UsageError;
    }
    const auto project = load(*path);
    if (!project)
        return ModelError;
    std::vector<const Experiment*> selected;
    if (parser.isSet(experiment)) {
        const Experiment* e = project->experiment(parser.value(experiment));
        if (!e) {
            QStringList names;
            for (const auto& x : project->experiments)
                names << x.name;
            err() << *path << ": no experiment '" << parser.value(experiment)
                  << "' (have: " << names.join(QStringLiteral(", ")) << ")\n";
            return UsageError;
        }
        if (parser.isSet(shard))
            return runShardPart(*path, *project, *e, overrides, parser.value(shard), parser.value(outDir));
        selected.push_back(e);
    } else {
        if (parser.isSet(shard)) {
            err() << "paynter-cli: --shard needs --experiment NAME\n";
            return UsageError;
        }
        for (const auto& e : project->experiments)
            selected.push_back(&e);
    }
    if (selected.empty()) {
        err() << *path << ": the project has no experiments\n";
        return ModelError;
    }
    int status = Ok;
    analysis::RunPool pools(threads); // the experiments one after another reuse its threads
    for (const Experiment* e : selected) {
        auto result = runExperiment(kinds::RunContext { .project = *project,
                                        .overrides = overrides,
                                        .sourceDirectory = QFileInfo(*path).absolutePath(),
                                        .pool = &pools.forRun(*e) },
            *e);
        if (!result) {
            printDiagnostics(*path, result.errors());
            status = ModelError;
            continue;
        }
        printDiagnostics(*path, result->notes);
        auto written = io::writeResultFiles(result.value(), parser.value(outDir));
        if (!written) {
            printDiagnostics(*path, written.errors());
            status = ModelError;
            continue;
        }
        if (parser.isSet(plot)) {
            if (auto plotted = writePlot(result.value(), parser.value(plot), parser.value(outDir))) {
                written->append(plotted.value());
            } else {
                printDiagnostics(*path, plotted.errors());
                status = ModelError;
            }
        }
        out() << e->name << ": " << result->independent.size() << " points, " << result->statistics.steps
              << " steps (" << result->statistics.method << ") -> " << written->join(QStringLiteral(", "))
              << "\n";
    }
    return status;
}

} // namespace paynter::cli
