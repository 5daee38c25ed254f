// paynter: the bond graph editor and simulator. `paynter [PROJECT]` opens the project (the
// flagship without one: a new user's first look is a working model, not an empty window).
// `paynter PROJECT --screenshot FILE.png` saves a picture of the window as it opens and
// exits; with --run EXPERIMENT it runs the experiment first as F5 does and takes the picture
// when the run is done (exit 1 if the run failed); with --power-flow [TIME] the picture shows
// the transient's power flow on the diagram.
#include "core/io/project_format.h"
#include "widgets/editor/editor_window.h"
#include "widgets/editor/power_flow_panel.h"

#include "core/kinds/run_experiment.h"
#include "core/model/document.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QDockWidget>
#include <QFileInfo>
#include <QTimer>

#include <cstdio>

namespace {

// The flagship: next to an installed program, in the source tree of a build, or in the
// source tree this program was built from.
QString flagshipProject()
{
    const QString file = QStringLiteral("piezo-platform.bgproj");
    const QDir programDir(QCoreApplication::applicationDirPath());
    for (const QString& folder : { programDir.filePath(QStringLiteral("../share/paynter/projects")),
             programDir.filePath(QStringLiteral("../../../projects")), QStringLiteral(PAYNTER_PROJECTS_DIR) })
        if (QFileInfo::exists(QDir(folder).filePath(file)))
            return QDir::cleanPath(QDir(folder).filePath(file));
    return {};
}

} // namespace

int main(int argc, char** argv)
{
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("Paynter"));
    QApplication::setOrganizationName(QStringLiteral("Paynter"));
    QApplication::setApplicationVersion(QStringLiteral(PAYNTER_VERSION)); // Help > About shows it
    QApplication::setDesktopFileName(QStringLiteral("org.paynter.Paynter"));
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Bond graph editor and simulator"));
    parser.addHelpOption();
    // --version prints "Paynter 0.1.0 (project file format 1)".
    const QCommandLineOption versionOption({ QStringLiteral("v"), QStringLiteral("version") },
        QStringLiteral("Displays the program and project file format versions."));
    parser.addPositionalArgument(
        QStringLiteral("project"), QStringLiteral("a .bgproj file to open (default: the flagship)"));
    const QCommandLineOption run(QStringLiteral("run"),
        QStringLiteral("run this experiment once the project is open"), QStringLiteral("EXPERIMENT"));
    const QCommandLineOption screenshot(QStringLiteral("screenshot"),
        QStringLiteral("save the window as this PNG (with --run: when the run is done), then exit"),
        QStringLiteral("FILE"));
    const QCommandLineOption powerFlow(QStringLiteral("power-flow"),
        QStringLiteral("with --run and --screenshot: also replay the transient's power flow on the diagram "
                       "(at TIME s; 0 = its end) in the picture"),
        QStringLiteral("TIME"));
    parser.addOptions({ versionOption, run, screenshot, powerFlow });
    parser.process(app);
    if (parser.isSet(versionOption)) {
        std::printf("Paynter %s (project file format %d)\n", PAYNTER_VERSION, paynter::io::kFormatVersion);
        return 0;
    }
    paynter::widgets::EditorWindow window;
    const QString project = parser.positionalArguments().isEmpty()
        ? flagshipProject()
        : parser.positionalArguments().constFirst();
    const bool opened = !project.isEmpty() && window.openProject(project);
    if (!opened && parser.isSet(screenshot)) {
        std::fprintf(
            stderr, "paynter: cannot open '%s':\n%s\n", qPrintable(project), qPrintable(window.messages()));
        return 1;
    }
    window.show();
    const QString picture = parser.value(screenshot);
    const auto save = [&window, picture](bool ok) {
        const bool saved = window.grab().save(picture);
        std::fprintf(
            saved ? stdout : stderr, "%s: %s\n", qPrintable(picture), saved ? "written" : "cannot write");
        QApplication::exit(ok && saved ? 0 : 1);
    };
    if (!parser.isSet(run)) {
        if (!picture.isEmpty())
            QTimer::singleShot(100, &window, [save] { save(true); });
        return app.exec();
    }
    if (!picture.isEmpty() && !parser.isSet(powerFlow))
        QObject::connect(&window, &paynter::widgets::EditorWindow::runFinished, &app, save);
    if (!picture.isEmpty() && parser.isSet(powerFlow)) {
        const double at = parser.value(powerFlow).toDouble();
        auto* flow = window.powerFlowPanel();
        QObject::connect(&window, &paynter::widgets::EditorWindow::runFinished, &app,
            [&window, flow, experiment = parser.value(run), save](bool ok) {
                if (!ok || !window.document()
                    || !flow->compute(window.document()->project(), experiment,
                        QFileInfo(window.document()->filePath()).absolutePath()))
                    save(false);
            });
        QObject::connect(
            flow, &paynter::widgets::PowerFlowPanel::computed, &app, [&window, flow, at, save](bool ok) {
                if (ok && at > 0.0)
                    flow->showTime(at);
                if (auto* dock = window.findChild<QDockWidget*>(QStringLiteral("powerFlow")))
                    dock->raise();
                save(ok);
            });
    }
    if (!window.runExperiment(parser.value(run))) {
        std::fprintf(stderr, "paynter: cannot run '%s'\n%s\n", qPrintable(parser.value(run)),
            qPrintable(window.messages()));
        return 1;
    }
    return app.exec();
}
