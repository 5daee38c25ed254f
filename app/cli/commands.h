#pragma once
#include "core/model/project.h"

#include <QMap>
#include <QStringList>

namespace paynter::cli {

enum ExitCode { Ok = 0, ModelError = 1, UsageError = 2 };

// arguments: program name followed by the verb's own arguments.
int dispatch(const QString& verb, const QStringList& arguments);

int check(const QStringList& arguments);
int equations(const QStringList& arguments);
int list(const QStringList& arguments); // model_commands.cpp
int parameters(const QStringList& arguments); // model_commands.cpp
int run(const QStringList& arguments);
int merge(const QStringList& arguments);
int version(const QStringList& arguments); // about_commands.cpp
int examples(const QStringList& arguments); // about_commands.cpp
int importModel(const QStringList& arguments); // import_commands.cpp
int exportModelica(const QStringList& arguments); // export_commands.cpp
int exportFmu(const QStringList& arguments); // export_commands.cpp
int report(const QStringList& arguments); // report_commands.cpp

// `run --experiment E --shard K/N` (shard_commands.cpp).
int runShardPart(const QString& path, const Project& project, const Experiment& experiment,
    const QMap<QString, QString>& overrides, const QString& shard, const QString& outDir);

} // namespace paynter::cli
