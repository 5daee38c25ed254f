// `paynter-cli report PROJECT --experiment E --out FILE.html`: runs the experiment and writes
// one self-contained HTML report (widgets/report/html_report).
#include "cli_support.h"
#include "commands.h"

#include "core/experiment/transient.h"
#include "core/kinds/run_experiment.h"
#include "widgets/report/html_report.h"

#include <QCommandLineParser>
#include <QFileInfo>
#include <QSaveFile>

namespace paynter::cli {

int report(const QStringList& arguments)
{
    QCommandLineParser parser;
    const QCommandLineOption experimentOption(QStringLiteral("experiment"),
        QStringLiteral("the experiment to run and report"), QStringLiteral("E"));
    const QCommandLineOption outOption(
        QStringLiteral("out"), QStringLiteral("the HTML file to write"), QStringLiteral("FILE.html"));
    parser.addOptions({ experimentOption, outOption });
    int code = Ok;
    const auto path = parseProjectArgument(parser, arguments,
        QStringLiteral("Runs an experiment and writes one self-contained HTML file: the bond graph and plots "
                       "as SVG, parameters, metrics, solver settings, messages."),
        code);
    if (!path)
        return code;
    if (!parser.isSet(experimentOption) || !parser.isSet(outOption)) {
        err() << "paynter-cli: report needs --experiment E and --out FILE.html\n";
        return UsageError;
    }
    const auto project = load(*path);
    if (!project)
        return ModelError;
    const Experiment* experiment = project->experiment(parser.value(experimentOption));
    if (!experiment) {
        err() << *path << ": no experiment '" << parser.value(experimentOption) << "'\n";
        return UsageError;
    }
    const QString directory = QFileInfo(*path).absolutePath();
    auto result = runExperiment(*project, *experiment, {}, nullptr, directory);
    if (!result) {
        printDiagnostics(*path, result.errors());
        return ModelError;
    }
    auto html = widgets::htmlReport(
        { *project, *path, *experiment, *result, QStringLiteral("Paynter " PAYNTER_VERSION) });
    if (!html) {
        printDiagnostics(*path, html.errors());
        return ModelError;
    }
    QSaveFile file(parser.value(outOption));
    if (!file.open(QIODevice::WriteOnly) || file.write(*html) < 0 || !file.commit()) {
        err() << parser.value(outOption) << ": cannot write: " << file.errorString() << "\n";
        return ModelError;
    }
    out() << parser.value(outOption) << ": written\n";
    return Ok;
}

} // namespace paynter::cli
