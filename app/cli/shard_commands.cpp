// Splitting a study over machines: `run --shard K/N` writes one part, `merge` joins them.
#include "commands.h"
#include "plot_output.h"

#include "core/analysis/shard.h"
#include "core/io/project_file.h"
#include "core/io/result_files.h"

#include <QCommandLineParser>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>
#include <QTextStream>

namespace paynter::cli {

namespace {

    void print(QTextStream& stream, const QString& project, const Diagnostics& diagnostics)
    {
        for (const auto& d : diagnostics)
            stream << project << ": " << d.toString() << "\n";
    }

    bool writeFile(const QString& path, const QByteArray& bytes, QTextStream& err)
    {
        QSaveFile file(path);
        if (file.open(QIODevice::WriteOnly) && file.write(bytes) == bytes.size() && file.commit())
            return true;
        err << path << ": cannot write: " << file.errorString() << "\n";
        return false;
    }

} // namespace

int runShardPart(const QString& path, const Project& project, const Experiment& experiment,
    const QMap<QString, QString>& overrides, const QString& shardText, const QString& outDir)
{
    QTextStream out(stdout), err(stderr);
    auto shard = analysis::parseShard(shardText);
    if (!shard) {
        err << "paynter-cli: " << shard.errorText() << "\n";
        return UsageError;
    }
    if (!analysis::isShardable(experiment.kind)) {
        err << path << ": experiment '" << experiment.name << "' is a " << experiment.kind
            << " experiment; only parameter_sweep and monte_carlo can be split with --shard\n";
        return UsageError;
    }
    auto part
        = analysis::runShard(project, experiment, overrides, *shard, nullptr, QFileInfo(path).absolutePath());
    if (!part) {
        print(err, path, part.errors());
        return ModelError;
    }
    if (!QDir().mkpath(outDir)) {
        err << outDir << ": cannot create the output directory\n";
        return ModelError;
    }
    const QDir dir(outDir);
    const QString csv = dir.filePath(part->baseName + QStringLiteral(".csv"));
    const QString json = dir.filePath(part->baseName + QStringLiteral(".json"));
    if (!writeFile(csv, part->csv, err) || !writeFile(json, part->json, err))
        return ModelError;
    out << experiment.name << ": shard " << shard->index << " of " << shard->count << " -> " << csv << ", "
        << json << "\n";
    return Ok;
}

int merge(const QStringList& arguments)
{
    QTextStream out(stdout), err(stderr);
    QCommandLineParser parser;
    parser.setApplicationDescription(
        QStringLiteral("Joins the shard files of `run --experiment E --shard K/N` (all N of them) into the "
                       "files one whole run writes:\n"
                       "DIR/E.csv and DIR/E.json, identical to a run without --shard. Directories are "
                       "searched for E.shard-*-of-*.json."));
    parser.addPositionalArgument(
        QStringLiteral("PROJECT"), QStringLiteral("the .bgproj file the shards were run from"));
    parser.addPositionalArgument(QStringLiteral("SHARDS"),
        QStringLiteral("shard .json files or directories holding them"), QStringLiteral("DIR|FILE..."));
    const QCommandLineOption help(
        { QStringLiteral("h"), QStringLiteral("help") }, QStringLiteral("show this help"));
    const QCommandLineOption experimentOption(QStringLiteral("experiment"),
        QStringLiteral("the experiment that was split"), QStringLiteral("NAME"));
    const QCommandLineOption outDir(QStringLiteral("out"),
        QStringLiteral("output directory (default: results)"), QStringLiteral("DIR"),
        QStringLiteral("results"));
    const QCommandLineOption plot(QStringLiteral("plot"),
        QStringLiteral("also draw the merged result's standard plot as DIR/NAME.FORMAT (png, svg or pdf)"),
        QStringLiteral("FORMAT"));
    parser.addOptions({ help, experimentOption, outDir, plot });
    if (!parser.parse(arguments)) {
        err << "paynter-cli: " << parser.errorText() << "\n\n" << parser.helpText();
        return UsageError;
    }
    if (parser.isSet(help)) {
        out << parser.helpText();
        return Ok;
    }
    const QStringList positional = parser.positionalArguments();
    if (positional.size() < 2 || !parser.isSet(experimentOption)) {
        err << "paynter-cli: merge needs PROJECT, --experiment NAME and at least one shard file or "
               "directory\n\n"
            << parser.helpText();
        return UsageError;
    }
    if (parser.isSet(plot) && !isPlotFormat(parser.value(plot))) {
        err << "paynter-cli: --plot must be png, svg or pdf, got '" << parser.value(plot) << "'\n";
        return UsageError;
    }
    const QString path = positional.front();
    auto project = io::loadProjectFile(path);
    if (!project) {
        print(err, path, project.errors());
        return ModelError;
    }
    const QString name = parser.value(experimentOption);
    const Experiment* experiment = project->experiment(name);
    if (!experiment) {
        err << path << ": no experiment '" << name << "'\n";
        return UsageError;
    }
    QStringList files;
    for (qsizetype i = 1; i < positional.size(); ++i) {
        const QFileInfo info(positional[i]);
        if (info.isDir()) {
            const QDir dir(positional[i]);
            const QStringList found
                = dir.entryList({ name + QStringLiteral(".shard-*-of-*.json") }, QDir::Files, QDir::Name);
            if (found.isEmpty()) {
                err << positional[i] << ": no shard files " << name << ".shard-*-of-*.json\n";
                return ModelError;
            }
            for (const QString& f : found)
                files << dir.filePath(f);
        } else {
            files << positional[i];
        }
    }
    std::vector<std::pair<QString, QByteArray>> contents;
    for (const QString& file : files) {
        QFile f(file);
        if (!f.open(QIODevice::ReadOnly)) {
            err << file << ": cannot read: " << f.errorString() << "\n";
            return ModelError;
        }
        contents.emplace_back(file, f.readAll());
    }
    auto merged
        = analysis::mergeShards(project.value(), *experiment, contents, QFileInfo(path).absolutePath());
    if (!merged) {
        print(err, path, merged.errors());
        return ModelError;
    }
    print(err, path, merged->notes);
    auto written = io::writeResultFiles(merged.value(), parser.value(outDir));
    if (!written) {
        print(err, path, written.errors());
        return ModelError;
    }
    if (parser.isSet(plot)) {
        auto plotted = writePlot(merged.value(), parser.value(plot), parser.value(outDir));
        if (!plotted) {
            print(err, path, plotted.errors());
            return ModelError;
        }
        written->append(plotted.value());
    }
    out << name << ": merged " << contents.size() << " shard files -> " << written->join(QStringLiteral(", "))
        << "\n";
    return Ok;
}

} // namespace paynter::cli
