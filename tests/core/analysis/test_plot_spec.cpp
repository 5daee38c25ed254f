// Standard plot definitions: which panels, axes and series each kind gets.
#include "core/analysis/plot_spec.h"
#include "support/project_support.h"

#include <QTest>

using namespace paynter;
using namespace paynter::analysis;

class TestPlotSpec : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void transientGetsOnePanelPerUnit()
    {
        const Project p = test::loadExample(QStringLiteral("projects/examples/mass-spring-damper.bgproj"));
        auto r = runExperiment(p, *p.experiment(QStringLiteral("step")));
        QVERIFY2(r.ok(), qPrintable(r.errorText()));
        const PlotSpec spec = standardPlot(r.value());
        QCOMPARE(spec.title, QStringLiteral("step (transient)"));
        // displacement and x_sensor in mm share a panel; velocity in m/s has its own.
        QCOMPARE(spec.panels.size(), std::size_t(2));
        QCOMPARE(spec.panels[0].x.label(), QStringLiteral("time [s]"));
        QCOMPARE(spec.panels[0].y.label(), QStringLiteral("value [mm]"));
        QCOMPARE(spec.panels[0].series.size(), std::size_t(2));
        QCOMPARE(spec.panels[0].series[1].name, QStringLiteral("x_sensor"));
        QCOMPARE(spec.panels[1].y.label(), QStringLiteral("velocity [m/s]"));
        QCOMPARE(spec.panels[1].series[0].y, test::column(r.value(), QStringLiteral("velocity")).values);
        QCOMPARE(spec.panels[1].series[0].x, r->independent);
        QVERIFY(!spec.panels[0].x.log);
    }

    void linearGetsBodePanels()
    {
        const Project p = test::loadExample(QStringLiteral("projects/examples/mass-spring-damper.bgproj"));
        auto r = runExperiment(p, *p.experiment(QStringLiteral("bode")));
        QVERIFY2(r.ok(), qPrintable(r.errorText()));
        const PlotSpec spec = standardPlot(r.value());
        QCOMPARE(spec.panels.size(), std::size_t(2));
        QVERIFY(spec.panels[0].x.log && spec.panels[1].x.log);
        QCOMPARE(spec.panels[0].x.label(), QStringLiteral("frequency [Hz]"));
        QCOMPARE(spec.panels[0].y.label(), QStringLiteral("magnitude [dB]"));
        QCOMPARE(spec.panels[1].y.label(), QStringLiteral("phase [deg]"));
        QCOMPARE(spec.panels[0].series.size(), std::size_t(2)); // displacement, velocity
        QCOMPARE(spec.panels[0].series[0].name, QStringLiteral("displacement"));
        QCOMPARE(spec.panels[1].series[1].y, test::column(r.value(), QStringLiteral("velocity phase")).values);
    }

    void otherKindsGetTheirColumns()
    {
        ExperimentResult r;
        r.experiment = QStringLiteral("load");
        r.kind = QStringLiteral("parameter_sweep");
        r.independentName = QStringLiteral("m_load");
        r.independentUnit = QStringLiteral("g");
        r.independent = { 0, 100, 200 };
        r.columns.push_back({ QStringLiteral("stroke"), QStringLiteral("um"), 1e-6, { 3, 2, 1 } });
        const PlotSpec spec = standardPlot(r);
        QCOMPARE(spec.panels.size(), std::size_t(1));
        QCOMPARE(spec.panels[0].x.label(), QStringLiteral("m_load [g]"));
        QCOMPARE(spec.panels[0].y.label(), QStringLiteral("stroke [um]"));
        QCOMPARE(spec.panels[0].series[0].y, (std::vector<double> { 3, 2, 1 }));
    }
};

QTEST_GUILESS_MAIN(TestPlotSpec)
#include "test_plot_spec.moc"
