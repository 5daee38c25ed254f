// The window in a dark theme: the diagram stays ink on white paper (as it is exported), so its
// black labels and bonds stay readable; the palette's symbols and the Equations dock follow the
// theme (light text on the dark base). Pixels of the rendered widgets are counted, as a user would look at
// them.
#include "support/editor_support.h"
#include "widgets/editor/equation_view.h"
#include "widgets/editor/graph_view.h"
#include "widgets/editor/palette.h"

#include <QTreeWidgetItem>

#include <QPalette>
#include <QTemporaryDir>

using namespace paynter;
using widgets::EditorWindow;

namespace {

QPalette darkPalette()
{
    QPalette p;
    p.setColor(QPalette::Window, QColor(45, 45, 45));
    p.setColor(QPalette::WindowText, QColor(230, 230, 230));
    p.setColor(QPalette::Base, QColor(30, 30, 30));
    p.setColor(QPalette::AlternateBase, QColor(40, 40, 40));
    p.setColor(QPalette::Text, QColor(235, 235, 235));
    p.setColor(QPalette::PlaceholderText, QColor(160, 160, 160));
    p.setColor(QPalette::Button, QColor(50, 50, 50));
    p.setColor(QPalette::ButtonText, QColor(230, 230, 230));
    p.setColor(QPalette::Highlight, QColor(40, 90, 160));
    return p;
}

// Pixels darker (or lighter) than mid grey, in the image.
int pixelsDarkerThan(const QImage& image, int grey, bool darker)
{
    int n = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            if ((qGray(image.pixel(x, y)) < grey) == darker)
                ++n;
    return n;
}

} // namespace

class TestDarkTheme : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void diagramOnPaperAndDocksInTheTheme()
    {
        QApplication::setPalette(darkPalette());
        QTemporaryDir dir;
        EditorWindow window;
        QVERIFY(window.openProject(test::copyOf(QStringLiteral("projects/examples/rc-circuit.bgproj"), dir)));
        QVERIFY(test::showAndActivate(window));
        const QImage canvas = window.view()->viewport()->grab().toImage();
        QCOMPARE(QColor(canvas.pixel(3, 3)), QColor(255, 255, 255)); // the paper
        QVERIFY(pixelsDarkerThan(canvas, 100, true) > 200); // its ink: labels, bonds, strokes

        // The palette's bare symbols ("Se") in the theme's light text; the boxed blocks keep their box.
        const QImage se = window.palette()->entry(QStringLiteral("Se"))->icon(0).pixmap(40, 22).toImage();
        int lightInk = 0;
        for (int y = 0; y < se.height(); ++y)
            for (int x = 0; x < se.width(); ++x)
                if (qAlpha(se.pixel(x, y)) > 128 && qGray(se.pixel(x, y)) > 180)
                    ++lightInk;
        QVERIFY2(lightInk > 20, qPrintable(QString::number(lightInk)));

        auto* equations = window.findChild<widgets::EquationView*>(QStringLiteral("equationView"));
        widgets::raiseDockOf(equations);
        QTRY_VERIFY_WITH_TIMEOUT(equations->rowCount() > 2, 5000);
        const QImage listing = equations->grab().toImage();
        const int light = pixelsDarkerThan(listing, 160, false);
        QVERIFY2(light > 100, qPrintable(QString::number(light))); // light text on the dark base
        QVERIFY(qGray(listing.pixel(listing.width() - 2, listing.height() - 2)) < 80);
        test::screenshot(window, QStringLiteral("dark-theme"));
    }
};

QTEST_MAIN(TestDarkTheme)
#include "test_dark_theme.moc"
