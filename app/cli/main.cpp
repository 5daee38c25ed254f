// paynter-cli: the headless front end. Every verb goes through the same core path as the
// GUI, so numbers agree. Exit codes: 0 ok, 1 model or solver error, 2 usage error.
#include "commands.h"

#include <QCoreApplication>
#include <QLocale>
#include <QTextStream>

int main(int argc, char* argv[])
{
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("paynter-cli"));
    QCoreApplication::setApplicationVersion(QStringLiteral(PAYNTER_VERSION));
    QLocale::setDefault(QLocale::c()); // number formatting must not depend on the user's locale

    QStringList arguments = QCoreApplication::arguments();
    const QString verb = arguments.size() > 1 ? arguments.at(1) : QString();
    arguments.removeAt(1 < arguments.size() ? 1 : 0);
    return paynter::cli::dispatch(verb, arguments);
}
