// `paynter-cli import FILE.bg [--out FILE.bgproj]`: a BondGraphTools model as a project.
#include "cli_support.h"
#include "commands.h"

#include "core/io/bgt_import.h"
#include "core/io/project_file.h"

#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>

namespace paynter::cli {

int importModel(const QStringList& arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Converts a BondGraphTools model file (.bg, format 0.1) "
                                                    "into a Paynter project with the same state equations.\n"
                                                    "Compound models become submodel definitions; positions "
                                                    "are laid out automatically. An existing output file is\n"
                                                    "not overwritten unless --force is given."));
    parser.addPositionalArgument(QStringLiteral("FILE.bg"), QStringLiteral("the BondGraphTools model"));
    const QCommandLineOption help(
        { QStringLiteral("h"), QStringLiteral("help") }, QStringLiteral("show this help"));
    const QCommandLineOption outOption(QStringLiteral("out"),
        QStringLiteral("the project to write (default: FILE.bgproj next to FILE.bg)"),
        QStringLiteral("FILE.bgproj"));
    const QCommandLineOption force(QStringLiteral("force"), QStringLiteral("overwrite an existing project"));
    parser.addOptions({ help, outOption, force });
    if (!parser.parse(arguments)) {
        err() << "paynter-cli: " << parser.errorText() << "\n\n" << parser.helpText();
        return UsageError;
    }
    if (parser.isSet(help)) {
        out() << parser.helpText();
        return Ok;
    }
    if (parser.positionalArguments().size() != 1) {
        err() << "paynter-cli: expected exactly one FILE.bg\n\n" << parser.helpText();
        return UsageError;
    }
    const QString source = parser.positionalArguments().front();
    const QFileInfo info(source);
    const QString target = parser.isSet(outOption)
        ? parser.value(outOption)
        : info.dir().filePath(info.completeBaseName() + QStringLiteral(".bgproj"));
    if (QFileInfo::exists(target) && !parser.isSet(force)) {
        err() << target << ": exists; not overwritten (use --force)\n";
        return UsageError;
    }
    Diagnostics notes;
    auto project = io::importBondGraphToolsFile(source, &notes);
    for (const auto& d : notes)
        err() << d.toString() << "\n";
    if (!project) {
        for (const auto& d : project.errors())
            err() << d.toString() << "\n";
        return ModelError;
    }
    const Diagnostics saved = io::saveProjectFile(project.value(), target);
    if (saved.hasErrors()) {
        printDiagnostics(target, saved);
        return ModelError;
    }
    out() << target << ": imported " << project->graph.elements.size() << " elements, "
          << project->submodels.size() << " submodel definitions\n";
    return Ok;
}

} // namespace paynter::cli
