// A file without positions (written by hand or by another tool) opens laid out, as one
// undoable edit: the elements no longer sit on each other, the document is modified (the
// file is unchanged until saved), and Ctrl+Z gives back the file's positions.
#include "core/analysis/study_projects.h"
#include "support/editor_support.h"
#include "widgets/editor/editor_window.h"

#include <QTemporaryDir>
#include <QTest>

using namespace paynter;

class TestOpenLayout : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void aGraphWithoutPositionsIsLaidOutUndoably()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("spring.bgproj"));
        QVERIFY(test::writeFile(path, test::springProjectJson())); // no "position" anywhere
        widgets::EditorWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openProject(path));
        const Graph& graph = window.document()->project().graph;
        QCOMPARE(graph.elements.size(), std::size_t(4));
        for (auto a = graph.elements.begin(); a != graph.elements.end(); ++a)
            for (auto b = std::next(a); b != graph.elements.end(); ++b)
                QVERIFY2(QLineF(a->second.position, b->second.position).length() > 50.0,
                    qPrintable(a->second.name + QStringLiteral(" on ") + b->second.name));
        QVERIFY(window.document()->isModified());
        test::screenshot(window, QStringLiteral("open-layout"));
        QTest::keyClick(&window, Qt::Key_Z, Qt::ControlModifier);
        for (const auto& [id, e] : window.document()->project().graph.elements)
            QCOMPARE(e.position, QPointF());
        QVERIFY(!window.document()->isModified());
    }

    // A laid-out file opens as it is.
    void aPlacedGraphIsLeftAlone()
    {
        QTemporaryDir dir;
        const QString path = test::copyOf(QStringLiteral("projects/piezo-platform.bgproj"), dir);
        widgets::EditorWindow window;
        QVERIFY(window.openProject(path));
        QVERIFY(!window.document()->isModified());
    }
};

QTEST_MAIN(TestOpenLayout)
#include "test_open_layout.moc"
