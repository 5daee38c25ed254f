// paynter: the bond graph editor and simulator. `paynter [PROJECT]` opens the project.
#include "widgets/editor/editor_window.h"

#include <QApplication>
#include <QCommandLineParser>

int main(int argc, char** argv)
{
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("Paynter"));
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Bond graph editor and simulator"));
    parser.addHelpOption();
    parser.addPositionalArgument(QStringLiteral("project"), QStringLiteral("a .bgproj file to open"));
    parser.process(app);
    paynter::widgets::EditorWindow window;
    if (!parser.positionalArguments().isEmpty())
        window.openProject(parser.positionalArguments().constFirst());
    window.show();
    return app.exec();
}
