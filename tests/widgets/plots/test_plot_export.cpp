// Offscreen rendering of standard plots to PNG, SVG and PDF: the files exist, have the
// requested size and actually contain a drawing (many colours, the curve's colour); every
// kind's plot shows what is particular to it (filled bands, bars, outlines, markers).
#include "core/analysis/plot_spec.h"
#include "core/kinds/run_experiment.h"
#include "support/plot_studies.h"
#include "support/project_support.h"
#include "widgets/plots/plot_builder.h"
#include "widgets/plots/plot_export.h"
#include "widgets/plots/qcustomplot_include.h"

#include <QFile>
#include <QImage>
#include <QSet>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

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

// `colour` drawn with opacity `alpha` over white, as the plot fills bands and bars.
QColor overWhite(QColor colour, double alpha)
{
    auto mix = [alpha](int c) { return static_cast<int>(std::lround(255 + (c - 255) * alpha)); };
    return QColor(mix(colour.red()), mix(colour.green()), mix(colour.blue()));
}

int pixelsNear(const QImage& image, const QColor& colour, int tolerance)
{
    int n = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const QRgb c = image.pixel(x, y);
            if (std::abs(qRed(c) - colour.red()) <= tolerance
                && std::abs(qGreen(c) - colour.green()) <= tolerance
                && std::abs(qBlue(c) - colour.blue()) <= tolerance)
                ++n;
        }
    return n;
}

const QColor kBlue(0x1f, 0x77, 0xb4), kRed(0xd6, 0x27, 0x28);

} // namespace

class TestPlotExport : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void pngHasTheSizeAndADrawing()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("bode.png"));
        const Diagnostics d
            = widgets::exportPlot(bodeSpec(), path, widgets::PlotFormat::Png, QSize(800, 600));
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

    void everyKindDrawsItsPlot_data()
    {
        QTest::addColumn<QString>("study");
        QTest::addColumn<QString>("label"); // an axis label the SVG must show
        QTest::addColumn<QColor>("colour"); // a colour the PNG must show ...
        QTest::addColumn<int>(
            "tolerance"); // ... give or take this much per channel (antialiased lines need more) ...
        QTest::addColumn<int>("pixels"); // ... on at least this many pixels
        QTest::newRow("sweep") << QStringLiteral("sweep_kF") << QStringLiteral("k [N/m]") << kRed << 40
                               << 300;
        QTest::newRow("monte carlo bands")
            << QStringLiteral("tolerance") << QStringLiteral("displacement [mm]")
            << overWhite(kBlue, 60 / 255.0) << 6 << 3000;
        QTest::newRow("monte carlo bars") << QStringLiteral("tolerance") << QStringLiteral("samples [1]")
                                          << overWhite(kBlue, 170 / 255.0) << 6 << 3000;
        QTest::newRow("workspace") << QStringLiteral("reach") << QStringLiteral("z [m]") << kBlue << 40
                                   << 600;
        QTest::newRow("tornado raises") << QStringLiteral("tornado") << QStringLiteral("parameter")
                                        << overWhite(kBlue, 170 / 255.0) << 6 << 3000;
        QTest::newRow("tornado lowers")
            << QStringLiteral("tornado") << QStringLiteral("S = d ln(deflection) / d ln(p) [1]")
            << overWhite(kRed, 170 / 255.0) << 6 << 3000;
        QTest::newRow("fit") << QStringLiteral("identify") << QStringLiteral("residual [mm]") << kRed << 40
                             << 300;
    }

    void everyKindDrawsItsPlot()
    {
        QFETCH(QString, study);
        QFETCH(QString, label);
        QFETCH(QColor, colour);
        QFETCH(int, tolerance);
        QFETCH(int, pixels);
        QTemporaryDir dir;
        const Project p = test::plotStudiesProject();
        test::writeMeasuredData(p, dir.path());
        const analysis::PlotSpec spec = analysis::standardPlot(test::runPlotStudy(p, study, dir.path()));
        const QSize size = widgets::defaultPlotSize(spec);
        const QString png = dir.filePath(study + QStringLiteral(".png"));
        const Diagnostics d = widgets::exportPlot(spec, png, widgets::PlotFormat::Png);
        QVERIFY2(!d.hasErrors(), qPrintable(d.toString()));
        const QImage image(png);
        QCOMPARE(image.size(), size);
        const int found = pixelsNear(image, colour, tolerance);
        QVERIFY2(found >= pixels, qPrintable(QString::number(found)));
        QVERIFY2(found < size.width() * size.height() / 3, qPrintable(QString::number(found)));
        const QString svg = dir.filePath(study + QStringLiteral(".svg"));
        QVERIFY(!widgets::exportPlot(spec, svg, widgets::PlotFormat::Svg).hasErrors());
        const QByteArray svgText = contents(svg);
        QVERIFY(svgText.contains(
            QStringLiteral("viewBox=\"0 0 %1 %2\"").arg(size.width()).arg(size.height()).toUtf8()));
        QVERIFY2(svgText.contains(label.toUtf8()), qPrintable(label));
        QVERIFY(svgText.contains(spec.title.toUtf8()));
    }

    void gridSizes()
    {
        analysis::PlotSpec spec;
        spec.panels.resize(3);
        QCOMPARE(widgets::defaultPlotSize(spec), QSize(900, 120 + 3 * 260));
        spec.columns = 3;
        QCOMPARE(widgets::defaultPlotSize(spec), QSize(1260, 120 + 260));
        spec.panels.resize(5);
        spec.columns = 2;
        QCOMPARE(widgets::defaultPlotSize(spec), QSize(900, 120 + 3 * 260));
    }

    // A count on the x axis (a fit's iterations, 0 to 3) has ticks on whole numbers only, where
    // QCustomPlot's default ticker puts them at every 0.5.
    void aCountAxisTicksWholeNumbers()
    {
        analysis::PlotSpec spec;
        analysis::PlotPanel panel;
        panel.x = { QStringLiteral("iteration"), QStringLiteral("1"), false };
        panel.x.whole = true;
        panel.y = { QStringLiteral("residual RMS"), QStringLiteral("m"), false };
        analysis::PlotSeries rms;
        rms.x = { 0, 1, 2, 3 };
        rms.y = { 4, 1, 0.5, 0.4 };
        panel.series.push_back(rms);
        spec.panels.push_back(panel);
        for (const bool whole : { false, true }) {
            spec.panels[0].x.whole = whole;
            QCustomPlot plot;
            plot.resize(600, 400);
            widgets::buildPlot(plot, spec);
            plot.replot();
            const QCPAxis* x = plot.axisRect(0)->axis(QCPAxis::atBottom);
            const QVector<double> ticks = x->tickVector();
            QVERIFY(ticks.size() >= 2);
            const bool allWhole
                = std::all_of(ticks.begin(), ticks.end(), [](double t) { return t == std::round(t); });
            QCOMPARE(allWhole, whole); // the default ticker does put one between
        }
    }

    void errorsAreReported()
    {
        QVERIFY(widgets::exportPlot({}, QStringLiteral("/tmp/x.png"), widgets::PlotFormat::Png).hasErrors());
        QTemporaryDir dir;
        QFile blocker(dir.filePath(QStringLiteral("file")));
        QVERIFY(blocker.open(QIODevice::WriteOnly));
        blocker.close();
        // A directory that cannot exist: its parent is a file.
        const Diagnostics d = widgets::exportPlot(
            bodeSpec(), dir.filePath(QStringLiteral("file/plot.png")), widgets::PlotFormat::Png);
        QVERIFY(d.hasErrors());
        QVERIFY(d.items()[0].location.endsWith(QStringLiteral("file/plot.png")));
        QCOMPARE(widgets::plotFormatFromName(QStringLiteral("SVG")), std::optional(widgets::PlotFormat::Svg));
        QVERIFY(!widgets::plotFormatFromName(QStringLiteral("gif")));
    }
};

QTEST_MAIN(TestPlotExport)
#include "test_plot_export.moc"
