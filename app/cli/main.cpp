// paynter-cli: the headless front end. Every verb goes through the same core path as the
// GUI, so numbers agree. Exit codes: 0 ok, 1 model or solver error, 2 usage error.
#include "commands.h"
#include "plot_output.h"

#include <QApplication>
#include <QCoreApplication>
#include <QLocale>
#include <QTextStream>

#include <memory>

int main(int argc, char* argv[])
{
    // Plots need a QApplication (offscreen unless the user chose a platform); everything
    // else runs on QCoreApplication and touches no GUI library.
    const bool plotting = paynter::cli::wantsPlot(argc, argv);
    if (plotting && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    std::unique_ptr<QCoreApplication> app = plotting ? std::make_unique<QApplication>(argc, argv)
                                                     : std::make_unique<QCoreApplication>(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("paynter-cli"));
    QCoreApplication::setApplicationVersion(QStringLiteral(PAYNTER_VERSION));
    QLocale::setDefault(QLocale::c()); // number formatting must not depend on the user's locale

    QStringList arguments = QCoreApplication::arguments();
    const QString verb = arguments.size() > 1 ? arguments.at(1) : QString();
    arguments.removeAt(1 < arguments.size() ? 1 : 0);
    return paynter::cli::dispatch(verb, arguments);
}
