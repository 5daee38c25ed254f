#pragma once
#include <QStringList>

namespace paynter::cli {

enum ExitCode { Ok = 0, ModelError = 1, UsageError = 2 };

// arguments: program name followed by the verb's own arguments.
int dispatch(const QString& verb, const QStringList& arguments);

int check(const QStringList& arguments);
int equations(const QStringList& arguments);
int list(const QStringList& arguments);
int run(const QStringList& arguments);

} // namespace paynter::cli
