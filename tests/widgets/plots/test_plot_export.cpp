// Offscreen rendering of standard plots to PNG, SVG and PDF: the files exist, have the
// requested size and actually contain a drawing (many colours, the curve's colour).
#include "core/analysis/plot_spec.h"
#include "support/project_support.h"
#include "widgets/plots/plot_export.h"

#include <QFile>
#include <QImage>
#include <QSet>
#include <QTemporaryDir>
#include <QTest>

using namespace paynter;

namespace {

analysis::PlotSpec bodeSpec()
{
    const Project p = test::loadExample(QStringLiteral("projects/examples/mass-spring-damper.bgproj"));
    auto r = runExperiment(p, *p.experiment(QStringLiteral("bode")));
    if (!r)
        qFatal("%s", qPrintable(r.errorText()));
    return analysis::standardPlot(r.value());
}

QByteArray contents(const QString& path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

} // namespace

class TestPlotExport : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void pngHasTheSizeAndADrawing()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("bode.png"));
        const Diagnostics d = widgets::exportPlot(bodeSpec(), path, widgets::PlotFormat::Png, QSize(800, 600));
        QVERIFY2(!d.hasErrors(), qPrintable(d.toString()));
        const QImage image(path);
        QVERIFY(!image.isNull());
        QCOMPARE(image.size(), QSize(800, 600));
        QSet<QRgb> colours;
        int curve = 0, dark = 0;
        for (int y = 0; y < image.height(); ++y)
            for (int x = 0; x < image.width(); ++x) {
                const QRgb c = image.pixel(x, y);
                colours.insert(c);
                if (qRed(c) < 80 && qGreen(c) > 90 && qGreen(c) < 150 && qBlue(c) > 150)
                    ++curve; // the first series' blue, #1f77b4, anti-aliased
                if (qGray(c) < 100)
                    ++dark; // axes, ticks and text
            }
        QVERIFY2(colours.size() > 20, qPrintable(QString::number(colours.size())));
        QVERIFY2(curve > 300, qPrintable(QString::number(curve)));
        QVERIFY2(dark > 1000 && dark < 800 * 600 / 4, qPrintable(QString::number(dark)));
    }

    void svgAndPdf()
    {
        QTemporaryDir dir;
        const analysis::PlotSpec spec = bodeSpec();
        const QString svg = dir.filePath(QStringLiteral("bode.svg"));
        QVERIFY(!widgets::exportPlot(spec, svg, widgets::PlotFormat::Svg).hasErrors());
        const QByteArray svgText = contents(svg);
        QVERIFY2(svgText.size() > 20000, qPrintable(QString::number(svgText.size())));
        QVERIFY(svgText.contains("<svg"));
        QVERIFY(svgText.contains("<polyline") || svgText.contains("<path"));
        QVERIFY(svgText.contains("frequency [Hz]"));
        // The default size: 900 wide, 120 + 260 per panel high.
        QVERIFY(svgText.contains("width=\"") && svgText.contains("viewBox=\"0 0 900 640\""));

        const QString pdf = dir.filePath(QStringLiteral("bode.pdf"));
        QVERIFY(!widgets::exportPlot(spec, pdf, widgets::PlotFormat::Pdf).hasErrors());
        const QByteArray pdfBytes = contents(pdf);
        QVERIFY(pdfBytes.startsWith("%PDF-"));
        QVERIFY2(pdfBytes.size() > 5000, qPrintable(QString::number(pdfBytes.size())));
    }

    void errorsAreReported()
    {
        QVERIFY(widgets::exportPlot({}, QStringLiteral("/tmp/x.png"), widgets::PlotFormat::Png).hasErrors());
        QTemporaryDir dir;
        QFile blocker(dir.filePath(QStringLiteral("file")));
        QVERIFY(blocker.open(QIODevice::WriteOnly));
        blocker.close();
        // A directory that cannot exist: its parent is a file.
        const Diagnostics d = widgets::exportPlot(bodeSpec(), dir.filePath(QStringLiteral("file/plot.png")), widgets::PlotFormat::Png);
        QVERIFY(d.hasErrors());
        QVERIFY(d.items()[0].location.endsWith(QStringLiteral("file/plot.png")));
        QCOMPARE(widgets::plotFormatFromName(QStringLiteral("SVG")), std::optional(widgets::PlotFormat::Svg));
        QVERIFY(!widgets::plotFormatFromName(QStringLiteral("gif")));
    }
};

QTEST_MAIN(TestPlotExport)
#include "test_plot_export.moc"
