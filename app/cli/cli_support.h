#pragma once
// What every verb of paynter-cli needs: the output streams, the project argument, loading.
#include "core/model/project.h"

#include <QCommandLineParser>
#include <QTextStream>

#include <optional>

namespace paynter::cli {

QTextStream& out();
QTextStream& err();
// One line per diagnostic, prefixed with the project path.
void printDiagnostics(const QString& project, const Diagnostics& diagnostics);
// Parses the verb's arguments (one PROJECT); on --help prints and returns Ok through `exitCode`.
std::optional<QString> parseProjectArgument(
    QCommandLineParser& parser, const QStringList& arguments, const QString& description, int& exitCode);
// Loads the project, printing the errors if it cannot.
std::optional<Project> load(const QString& path);

} // namespace paynter::cli
