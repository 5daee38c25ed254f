// `paynter-cli export-modelica PROJECT [--model M] --out FILE.mo` and
// `paynter-cli export-fmu PROJECT [--model M] [--experiment E] --out FILE.fmu`.
#include "cli_support.h"
#include "commands.h"

#include "core/fmi/fmu_export.h"
#include "core/io/modelica_export.h"

#include <QCoreApplication>
#include <QDir>

#include <QCommandLineParser>
#include <QFileInfo>
#include <QSaveFile>

namespace paynter::cli {

int exportModelica(const QStringList& arguments)
{
    QCommandLineParser parser;
    const QCommandLineOption modelOption(QStringLiteral("model"),
        QStringLiteral("a submodel definition to export instead of the main graph"), QStringLiteral("M"));
    const QCommandLineOption outOption(
        QStringLiteral("out"), QStringLiteral("the Modelica file to write"), QStringLiteral("FILE.mo"));
    parser.addOptions({ modelOption, outOption });
    int code = Ok;
    const auto path = parseProjectArgument(parser, arguments,
        QStringLiteral("Writes the model as one flat Modelica model: parameters with SI units, the equations "
                       "in the element names."),
        code);
    if (!path)
        return code;
    if (!parser.isSet(outOption)) {
        err() << "paynter-cli: export-modelica needs --out FILE.mo\n";
        return UsageError;
    }
    const auto project = load(*path);
    if (!project)
        return ModelError;
    auto text = io::exportModelica(*project, parser.value(modelOption), QFileInfo(*path).absolutePath());
    if (!text) {
        printDiagnostics(*path, text.errors());
        return ModelError;
    }
    QSaveFile file(parser.value(outOption));
    if (!file.open(QIODevice::WriteOnly) || file.write(text->toUtf8()) < 0 || !file.commit()) {
        err() << parser.value(outOption) << ": cannot write: " << file.errorString() << "\n";
        return ModelError;
    }
    out() << parser.value(outOption) << ": written\n";
    return Ok;
}

namespace {

    // The FMU runtime: installed next to the program (GNUInstallDirs' bin -> lib/paynter),
    // or the build tree's when run from there (both paths from app/cli/CMakeLists.txt).
    QString fmuRuntimeLibrary()
    {
        const QString installed
            = QDir::cleanPath(QDir(QCoreApplication::applicationDirPath())
                                  .filePath(QStringLiteral(PAYNTER_BIN_TO_FMU_RUNTIME "/paynter-fmu.so")));
        return QFileInfo::exists(installed) ? installed : QStringLiteral(PAYNTER_BUILD_FMU_RUNTIME);
    }

} // namespace

int exportFmu(const QStringList& arguments)
{
    QCommandLineParser parser;
    const QCommandLineOption modelOption(QStringLiteral("model"),
        QStringLiteral("a submodel definition to export instead of the main graph"), QStringLiteral("M"));
    const QCommandLineOption experimentOption(QStringLiteral("experiment"),
        QStringLiteral("a transient experiment whose solver settings, times, outputs and parameter values "
                       "the FMU takes"),
        QStringLiteral("E"));
    const QCommandLineOption outOption(
        QStringLiteral("out"), QStringLiteral("the FMU to write"), QStringLiteral("FILE.fmu"));
    parser.addOptions({ modelOption, experimentOption, outOption });
    int code = Ok;
    const auto path = parseProjectArgument(parser, arguments,
        QStringLiteral("Writes an FMI 2.0 co-simulation FMU: parameters with SI units, the project's "
                       "outputs, Paynter's solver inside."),
        code);
    if (!path)
        return code;
    if (!parser.isSet(outOption)) {
        err() << "paynter-cli: export-fmu needs --out FILE.fmu\n";
        return UsageError;
    }
    const auto project = load(*path);
    if (!project)
        return ModelError;
    fmi::FmuOptions options;
    options.model = parser.value(modelOption);
    options.experiment = parser.value(experimentOption);
    options.runtimeLibrary = fmuRuntimeLibrary();
    options.generationTool = QStringLiteral("Paynter " PAYNTER_VERSION);
    const Diagnostics problems
        = fmi::writeFmu(*project, options, QFileInfo(*path).absolutePath(), parser.value(outOption));
    if (problems.hasErrors()) {
        printDiagnostics(*path, problems);
        return ModelError;
    }
    out() << parser.value(outOption) << ": written\n";
    return Ok;
}

} // namespace paynter::cli
