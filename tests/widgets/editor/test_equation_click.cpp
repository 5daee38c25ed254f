// The Equations dock, typeset and a way into the diagram: a division is a stacked fraction
// (taller than a line), a power raised, an element's quantity its name with the element below;
// clicking an equation selects the element it belongs to (for the flagship's flattened names,
// the instance the canvas shows), and a refresh of the listing selects nothing by itself.
#include "support/editor_support.h"

#include "widgets/editor/equation_view.h"
#include "widgets/editor/graph_scene.h"

#include <QFontMetricsF>
#include <QScrollArea>
#include <QScrollBar>
#include <QTemporaryDir>

using namespace paynter;
using widgets::EditorWindow;
using widgets::EquationView;
using widgets::MathBox;

namespace {

EquationView* view(EditorWindow& window)
{
    return window.findChild<EquationView*>(QStringLiteral("equationView"));
}

// Scrolls the first row whose equation comes from `origin` into sight and clicks it.
bool clickRowOf(EditorWindow& window, const QString& origin)
{
    EquationView* equations = view(window);
    auto* scroll = window.findChild<QScrollArea*>(QStringLiteral("equationsScroll"));
    for (int row = 0; row < equations->rowCount(); ++row)
        if (equations->rowOrigin(row) == origin) {
            scroll->ensureVisible(
                20, equations->rowRect(row).center().y(), 0, equations->rowRect(row).height());
            QTest::mouseClick(equations, Qt::LeftButton, {}, equations->rowRect(row).center());
            return true;
        }
    return false;
}

bool contains(const MathBox& box, MathBox::Kind kind)
{
    return box.kind == kind || std::any_of(box.children.begin(), box.children.end(), [&](const MathBox& c) {
        return contains(c, kind);
    });
}

void showDock(EditorWindow& window)
{
    EquationView* equations = view(window);
    QVERIFY(equations);
    widgets::raiseDockOf(equations);
}

} // namespace

class TestEquationClick : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void clickingAnEquationSelectsItsElement()
    {
        QTemporaryDir dir;
        EditorWindow window;
        QVERIFY(window.openProject(test::copyOf(QStringLiteral("projects/examples/rc-circuit.bgproj"), dir)));
        QVERIFY(test::showAndActivate(window));
        showDock(window);
        EquationView* equations = view(window);
        QTRY_VERIFY_WITH_TIMEOUT(equations->text().contains(QStringLiteral("C1.e = ")), 5000);
        QVERIFY(window.scene()->selectedElements().empty()); // the listing's own refresh selects nothing
        QVERIFY(clickRowOf(window, QStringLiteral("C1")));
        QCOMPARE(test::selectedElementName(window), QStringLiteral("C1"));
        QVERIFY(clickRowOf(window, QStringLiteral("R1")));
        QCOMPARE(test::selectedElementName(window), QStringLiteral("R1"));
        QCOMPARE(window.undoStack().count(), 0); // selecting edits nothing
    }

    void equationsAreTypeset()
    {
        QTemporaryDir dir;
        EditorWindow window;
        QVERIFY(window.openProject(test::copyOf(QStringLiteral("projects/examples/rc-circuit.bgproj"), dir)));
        QVERIFY(test::showAndActivate(window));
        showDock(window);
        EquationView* equations = view(window);
        QTRY_VERIFY_WITH_TIMEOUT(equations->rowCount() > 2, 5000);
        // C1.e = C1.q/C1.C: a fraction, two lines of text high at least, with C1's e as e
        // with "C1" below.
        int capacitor = -1;
        for (int row = 0; row < equations->rowCount(); ++row)
            if (equations->rowOrigin(row) == QStringLiteral("C1")
                && contains(equations->rowBox(row), MathBox::Kind::Fraction)
                && !contains(equations->rowBox(row).children[0], MathBox::Kind::Fraction))
                capacitor = row;
        QVERIFY2(capacitor >= 0, qPrintable(equations->text()));
        const MathBox& box = equations->rowBox(capacitor);
        const QFontMetricsF line(equations->font());
        QVERIFY(box.ascent + box.descent > 1.8 * line.height());
        const MathBox& left = box.children[0];
        QCOMPARE(left.kind, MathBox::Kind::Subscript);
        QCOMPARE(left.children[0].text, QStringLiteral("e"));
        QCOMPARE(left.children[1].text, QStringLiteral("C1"));
        QVERIFY(left.children[1].scale < 1.0);
        const MathBox derivative = widgets::layoutName(QStringLiteral("der(C1.q)"));
        QCOMPARE(derivative.children[0].text, QStringLiteral("q") + QChar(0x0307)); // q with a dot
        QCOMPARE(derivative.children[1].text, QStringLiteral("C1"));

        // A power is raised, a product has its dot, a large or small number is a power of ten.
        const MathBox power = widgets::layoutExpression(
            expr::mul(expr::number(2.5e-9), expr::pow(expr::symbol(QStringLiteral("x")), expr::number(3))),
            {});
        QVERIFY(contains(power, MathBox::Kind::Superscript));
        QCOMPARE(power.children[1].text, QStringLiteral("·"));
        QCOMPARE(power.children[0].children[0].text, QStringLiteral("2.5·"));
        test::screenshot(window, QStringLiteral("equations-typeset"));
    }

    void aFlattenedNameSelectsTheInstance()
    {
        QTemporaryDir dir;
        EditorWindow window;
        QVERIFY(window.openProject(test::copyOf(QStringLiteral("projects/piezo-platform.bgproj"), dir)));
        QVERIFY(test::showAndActivate(window));
        showDock(window);
        EquationView* equations = view(window);
        QTRY_VERIFY_WITH_TIMEOUT(equations->text().contains(QStringLiteral("pzt_I.")), 10000);
        QString inside;
        for (int row = 0; row < equations->rowCount() && inside.isEmpty(); ++row)
            if (equations->rowOrigin(row).startsWith(QStringLiteral("pzt_I.")))
                inside = equations->rowOrigin(row);
        QVERIFY(!inside.isEmpty());
        QVERIFY(clickRowOf(window, inside));
        QCOMPARE(test::selectedElementName(window), QStringLiteral("pzt_I"));
        test::screenshot(window, QStringLiteral("equation-click-flagship"));
    }
};

QTEST_MAIN(TestEquationClick)
#include "test_equation_click.moc"
