// The File menu's work: New gives a blank project with one transient experiment, and what
// is drawn in it has causality; Save As writes a file that opens to the same graph and goes to the
// top of Open Recent; Export writes the diagram as SVG (with the elements' labels in it) and
// PNG (an image with drawn pixels), and refuses other suffixes with a message.
#include "canvas_support.h"
#include "core/io/project_file.h"
#include "support/project_support.h"

#include <QAction>
#include <QImage>
#include <QMenu>
#include <QMenuBar>
#include <QSettings>
#include <QTemporaryDir>

using namespace paynter;
using widgets::EditorWindow;

class TestFileMenu : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void initTestCase()
    {
        // Recent files go to this test's own settings, not the user's.
        QCoreApplication::setOrganizationName(QStringLiteral("PaynterTests"));
        QCoreApplication::setApplicationName(QStringLiteral("test_file_menu"));
        QSettings().clear();
    }

    void newDrawSaveAsAndRecent()
    {
        QTemporaryDir dir;
        EditorWindow window;
        QVERIFY(window.openProject(
            test::sourcePath(QStringLiteral("projects/examples/mass-spring-damper.bgproj"))));
        window.show();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        QTest::keyClick(&window, Qt::Key_N, Qt::ControlModifier); // File > New
        const Project& blank = window.document()->project();
        QVERIFY(blank.graph.elements.empty());
        QCOMPARE(blank.experiments.size(), std::size_t(1));
        QCOMPARE(blank.experiments.front().kind, QStringLiteral("transient"));
        QVERIFY(window.document()->filePath().isEmpty());

        // Draw a source charging a capacitor through a resistor.
        test::Canvas canvas(window);
        const ElementId source = canvas.drop(QStringLiteral("Se"), { -120, 0 });
        const ElementId node = canvas.drop(QStringLiteral("1"), { 0, 0 });
        const ElementId r = canvas.drop(QStringLiteral("R"), { 0, -80 });
        const ElementId c = canvas.drop(QStringLiteral("C"), { 120, 0 });
        canvas.connect(source, node);
        canvas.connect(node, r);
        canvas.connect(node, c);
        QVERIFY(window.document()->setElementParameter(r, QStringLiteral("R"), QStringLiteral("100")));
        QVERIFY(window.document()->setElementParameter(c, QStringLiteral("C"), QStringLiteral("1e-3")));
        QVERIFY(window.scene()->causality().has_value());

        const QString path = dir.filePath(QStringLiteral("rc.bgproj"));
        QVERIFY(window.saveProject(path)); // what Save As does with the dialog's answer
        QCOMPARE(window.recentFiles().value(0), QFileInfo(path).absoluteFilePath());
        auto reopened = io::loadProjectFile(path);
        QVERIFY2(reopened.ok(), qPrintable(reopened.errorText()));
        QCOMPARE(reopened->graph, window.document()->project().graph);
        QCOMPARE(reopened->experiments, window.document()->project().experiments);

        // Open Recent lists it; choosing it opens it.
        QMenu* recent = nullptr;
        for (QAction* action : window.menuBar()->actions())
            if (action->menu())
                for (QAction* entry : action->menu()->actions())
                    if (entry->menu() && entry->text().contains(QStringLiteral("Recent")))
                        recent = entry->menu();
        QVERIFY(recent);
        Q_EMIT recent->aboutToShow();
        QCOMPARE(recent->actions().value(0)->text(), QFileInfo(path).absoluteFilePath());
        QTest::keyClick(&window, Qt::Key_N, Qt::ControlModifier);
        QVERIFY(window.document()->project().graph.elements.empty());
        recent->actions().value(0)->trigger();
        QCOMPARE(window.document()->filePath(), path);
        QCOMPARE(window.document()->project().graph.elements.size(), std::size_t(4));
    }

    void exportsTheDiagram()
    {
        QTemporaryDir dir;
        EditorWindow window;
        QVERIFY(window.openProject(
            test::sourcePath(QStringLiteral("projects/examples/mass-spring-damper.bgproj"))));
        window.show();
        const QString svg = dir.filePath(QStringLiteral("d.svg"));
        QVERIFY(window.exportDiagram(svg));
        QFile file(svg);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QString text = QString::fromUtf8(file.readAll());
        QVERIFY(text.contains(QStringLiteral("<svg")));
        QVERIFY2(text.contains(QStringLiteral("spring")), "the labels are in the SVG as text");
        const QString png = dir.filePath(QStringLiteral("d.png"));
        QVERIFY(window.exportDiagram(png));
        const QImage image(png);
        QVERIFY(!image.isNull());
        int dark = 0;
        for (int y = 0; y < image.height(); ++y)
            for (int x = 0; x < image.width(); ++x)
                dark += qGray(image.pixel(x, y)) < 100 ? 1 : 0;
        QVERIFY2(dark > 200, qPrintable(QString::number(dark)));
        QVERIFY(!window.exportDiagram(dir.filePath(QStringLiteral("d.bmp"))));
        QVERIFY(window.messages().contains(QStringLiteral("must end in .svg, .png or .pdf")));
    }
};

QTEST_MAIN(TestFileMenu)
#include "test_file_menu.moc"
