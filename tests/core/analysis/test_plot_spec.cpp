// Standard plot definitions: which panels, axes and series each kind gets, and that the
// series hold the result's data (checked against the spring's closed form x = F/k where
// the data are the model's).
#include "core/analysis/plot_spec.h"
#include "core/experiment/live_result.h"
#include "core/kinds/run_experiment.h"
#include "support/plot_studies.h"
#include "support/project_support.h"

#include <QJsonArray>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

using namespace paynter;
using namespace paynter::analysis;

namespace {

double metric(const ExperimentResult& r, const QString& name)
{
    return r.metrics.value(name).value_or(0.0);
}

const PlotSeries* seriesNamed(const PlotPanel& panel, const QString& name)
{
    for (const auto& s : panel.series)
        if (s.name == name)
            return &s;
    return nullptr;
}

} // namespace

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
        QCOMPARE(
            spec.panels[1].series[1].y, test::column(r.value(), QStringLiteral("velocity phase")).values);
    }

    void sweepOfOneParameterOnALogAxis()
    {
        const Project p = test::plotStudiesProject();
        const ExperimentResult r = test::runPlotStudy(p, QStringLiteral("sweep_k"), {});
        const PlotSpec spec = standardPlot(r);
        QCOMPARE(spec.title, QStringLiteral("sweep_k (parameter_sweep)"));
        QCOMPARE(spec.panels.size(), std::size_t(1)); // the child's one metric
        const PlotPanel& panel = spec.panels[0];
        QCOMPARE(panel.x.label(), QStringLiteral("k [N/m]"));
        QVERIFY(panel.x.log);
        QCOMPARE(
            panel.y.label(), QStringLiteral("deflection [mm]")); // SI metrics get a prefix: 200 mm, not 0.2 m
        QCOMPARE(panel.series.size(), std::size_t(1));
        QCOMPARE(panel.series[0].style, SeriesStyle::LineMarkers);
        QCOMPARE(panel.series[0].x, (std::vector<double> { 50, 100, 200 }));
        for (std::size_t i = 0; i < 3; ++i)
            QVERIFY(test::closeRelative(panel.series[0].y[i], 1000 * 10.0 / panel.series[0].x[i], 1e-8));
    }

    void sweepOfTwoParametersGivesACurvePerValueOfTheSecond()
    {
        const Project p = test::plotStudiesProject();
        const ExperimentResult r = test::runPlotStudy(p, QStringLiteral("sweep_kF"), {});
        const PlotSpec spec = standardPlot(r);
        QCOMPARE(spec.panels.size(), std::size_t(1)); // F is a parameter, not a metric
        const PlotPanel& panel = spec.panels[0];
        QVERIFY(!panel.x.log); // a list of values
        QCOMPARE(panel.x.label(), QStringLiteral("k [N/m]"));
        QCOMPARE(panel.series.size(), std::size_t(2));
        QCOMPARE(panel.series[0].name, QStringLiteral("F = 5 N"));
        QCOMPARE(panel.series[1].name, QStringLiteral("F = 10 N"));
        for (std::size_t c = 0; c < 2; ++c) {
            const double force = c == 0 ? 5.0 : 10.0;
            QCOMPARE(panel.series[c].x, (std::vector<double> { 50, 100, 200 }));
            for (std::size_t i = 0; i < 3; ++i)
                QVERIFY(test::closeRelative(panel.series[c].y[i], 1000 * force / panel.series[c].x[i], 1e-8));
        }
    }

    void monteCarloBandsAndHistograms()
    {
        const Project p = test::plotStudiesProject();
        const ExperimentResult r = test::runPlotStudy(p, QStringLiteral("tolerance"), {});
        const PlotSpec spec = standardPlot(r);
        QCOMPARE(spec.panels.size(), std::size_t(2)); // the bands, the histogram of the one metric
        const PlotPanel& bands = spec.panels[0];
        QCOMPARE(bands.x.label(), QStringLiteral("time [s]"));
        QCOMPARE(bands.y.label(), QStringLiteral("displacement [mm]"));
        const PlotSeries* outer = seriesNamed(bands, QStringLiteral("p5 - p95"));
        const PlotSeries* inner = seriesNamed(bands, QStringLiteral("p25 - p75"));
        const PlotSeries* median = seriesNamed(bands, QStringLiteral("median"));
        QVERIFY(outer && inner && median && seriesNamed(bands, QStringLiteral("mean")));
        QCOMPARE(outer->style, SeriesStyle::Band);
        QCOMPARE(median->style, SeriesStyle::Line);
        const std::size_t n = median->x.size();
        QCOMPARE(n, std::size_t(51));
        QCOMPARE(outer->x, median->x);
        QCOMPARE(outer->upper.size(), n);
        QCOMPARE(inner->upper.size(), n);
        for (std::size_t i = 0; i < n; ++i) {
            QVERIFY(outer->y[i] <= inner->y[i] && inner->y[i] <= median->y[i]);
            QVERIFY(median->y[i] <= inner->upper[i] && inner->upper[i] <= outer->upper[i]);
        }
        // At the end the output is the metric: the bands end at its percentiles (mm vs m).
        QVERIFY(
            test::closeRelative(median->y.back(), 1000 * metric(r, QStringLiteral("deflection.p50")), 1e-9));
        QVERIFY(test::closeRelative(
            outer->upper.back(), 1000 * metric(r, QStringLiteral("deflection.p95")), 1e-9));
        // k within 20 % of 100 N/m: x = F/k between 10/120 and 10/80 m.
        QVERIFY(outer->y.back() > 1000 * 10.0 / 120 && outer->upper.back() < 1000 * 10.0 / 80);

        const PlotPanel& histogram = spec.panels[1];
        QCOMPARE(histogram.x.label(), QStringLiteral("deflection [mm]"));
        QCOMPARE(histogram.y.label(), QStringLiteral("samples [1]"));
        const PlotSeries& bars = histogram.series[0];
        QCOMPARE(bars.style, SeriesStyle::Bars);
        QCOMPARE(std::accumulate(bars.y.begin(), bars.y.end(), 0.0), 40.0);
        QCOMPARE(bars.x.size(), std::size_t(7)); // ceil(sqrt(40)) bins
        // The bins tile [min, max] of the samples (metrics in m, the axis in mm).
        const double low = 1000 * metric(r, QStringLiteral("deflection.min")),
                     high = 1000 * metric(r, QStringLiteral("deflection.max"));
        QVERIFY(test::closeRelative(bars.x.front() - bars.width / 2, low, 1e-12));
        QVERIFY(test::closeRelative(bars.x.back() + bars.width / 2, high, 1e-12));
        // Counted independently from the sample table.
        std::vector<double> samples = test::column(r, QStringLiteral("deflection")).values;
        for (double& v : samples)
            v *= 1000;
        for (std::size_t b = 0; b < bars.x.size(); ++b) {
            const double from = bars.x[b] - bars.width / 2, to = bars.x[b] + bars.width / 2;
            const auto inBin = std::count_if(samples.begin(), samples.end(), [&](double v) {
                return v >= from * (1 - 1e-12) && (v < to * (1 - 1e-12) || b + 1 == bars.x.size());
            });
            QCOMPARE(bars.y[b], static_cast<double>(inBin));
        }
        const PlotSeries* p50 = seriesNamed(histogram, QStringLiteral("median"));
        QVERIFY(p50);
        QVERIFY(test::closeRelative(p50->x[0], 1000 * metric(r, QStringLiteral("deflection.p50")), 1e-15));
        QCOMPARE(p50->x[1], p50->x[0]);
    }

    void workspaceProjectionsSpanTheRanges()
    {
        const Project p = test::plotStudiesProject();
        const ExperimentResult r = test::runPlotStudy(p, QStringLiteral("reach"), {});
        const PlotSpec spec = standardPlot(r);
        QCOMPARE(spec.panels.size(), std::size_t(3));
        QCOMPARE(spec.columns, 3);
        QCOMPARE(spec.panels[0].title, QStringLiteral("XY projection"));
        QCOMPARE(spec.panels[1].title, QStringLiteral("XZ projection"));
        QCOMPARE(spec.panels[2].title, QStringLiteral("YZ projection"));
        QCOMPARE(spec.panels[0].x.label(), QStringLiteral("x [mm]"));
        QCOMPARE(spec.panels[0].y.label(), QStringLiteral("y [um]"));
        QCOMPARE(spec.panels[1].y.label(), QStringLiteral("z [m]"));
        QVERIFY(!spec.panels[0].equalScale); // mm against um
        // Ranges in SI, the axes in mm, um and m; x and z symmetric, y from 0.
        const double scale[] = { 1e-3, 1e-6, 1.0 };
        const double range[] = { metric(r, QStringLiteral("range_x")), metric(r, QStringLiteral("range_y")),
            metric(r, QStringLiteral("range_z")) };
        const double low[] = { -range[0] / 2 / scale[0], 0.0, -range[2] / 2 };
        QVERIFY(test::closeRelative(range[0], 0.2, 1e-8)); // 2 F/k
        QVERIFY(test::closeRelative(range[1], 0.08, 1e-8));
        const std::pair<int, int> pairs[] = { { 0, 1 }, { 0, 2 }, { 1, 2 } };
        for (int k = 0; k < 3; ++k) {
            const auto [a, b] = pairs[k];
            const PlotSeries& box = spec.panels[static_cast<std::size_t>(k)].series[0];
            QCOMPARE(box.style, SeriesStyle::Path);
            QCOMPARE(box.x.size(), std::size_t(5));
            QCOMPARE(box.x.front(), box.x.back()); // closed
            QCOMPARE(box.y.front(), box.y.back());
            const auto [xMin, xMax] = std::minmax_element(box.x.begin(), box.x.end());
            const auto [yMin, yMax] = std::minmax_element(box.y.begin(), box.y.end());
            QVERIFY(test::closeRelative(*xMax - *xMin, range[a] / scale[a], 1e-12));
            QVERIFY(test::closeRelative(*yMax - *yMin, range[b] / scale[b], 1e-12));
            QVERIFY(test::closeRelative(*xMin, low[a], 1e-12, 1e-15));
            QVERIFY(test::closeRelative(*yMin, low[b], 1e-12, 1e-15));
            const PlotSeries& corners = spec.panels[static_cast<std::size_t>(k)].series[1];
            QCOMPARE(corners.style, SeriesStyle::Markers);
            QCOMPARE(corners.x.size(), std::size_t(4)); // 8 corners of the box, 4 seen along an axis
            for (std::size_t c = 0; c < 4; ++c) {
                QVERIFY(corners.x[c] == *xMin || corners.x[c] == *xMax);
                QVERIFY(corners.y[c] == *yMin || corners.y[c] == *yMax);
            }
        }
        const PlotSpec xy = standardPlot(test::runPlotStudy(p, QStringLiteral("reach_xy"), {}));
        QCOMPARE(xy.panels.size(), std::size_t(1));
        QVERIFY(xy.panels[0].equalScale); // both in mm
    }

    void sensitivityTornado()
    {
        const Project p = test::plotStudiesProject();
        const ExperimentResult r = test::runPlotStudy(p, QStringLiteral("tornado"), {});
        const PlotSpec spec = standardPlot(r);
        QCOMPARE(spec.panels.size(), std::size_t(1)); // one metric
        const PlotPanel& panel = spec.panels[0];
        QCOMPARE(panel.title, QStringLiteral("deflection"));
        QCOMPARE(panel.x.label(), QStringLiteral("S = d ln(deflection) / d ln(p) [1]"));
        QCOMPARE(panel.y.label(), QStringLiteral("parameter"));
        QVERIFY(panel.y.reversed);
        // The ranking of details.rankings, from the top; x = F/k: S_F = 1, S_k = -1, S_b = 0.
        const QJsonArray ranking = r.details.value(QStringLiteral("rankings"))
                                       .toObject()
                                       .value(QStringLiteral("deflection"))
                                       .toArray();
        QCOMPARE(panel.y.ticks.size(), std::size_t(ranking.size()));
        QCOMPARE(panel.y.ticks.size(), std::size_t(3));
        for (std::size_t i = 0; i < 3; ++i) {
            QCOMPARE(panel.y.ticks[i].first, static_cast<double>(i + 1));
            QCOMPARE(panel.y.ticks[i].second,
                ranking[static_cast<qsizetype>(i)].toObject().value(QStringLiteral("parameter")).toString());
        }
        QCOMPARE(panel.y.ticks[2].second, QStringLiteral("b"));
        std::map<QString, double> bars;
        for (const PlotSeries& s : panel.series) {
            QCOMPARE(s.style, SeriesStyle::Bars);
            QVERIFY(s.horizontal);
            for (std::size_t i = 0; i < s.x.size(); ++i) {
                bars[panel.y.ticks[static_cast<std::size_t>(s.x[i]) - 1].second] = s.y[i];
                QCOMPARE(s.colour, s.y[i] < 0 ? 1 : 0); // by sign
            }
        }
        QCOMPARE(bars.size(), std::size_t(3));
        QVERIFY(std::abs(bars[QStringLiteral("F")] - 1) < 1e-5);
        QVERIFY(std::abs(bars[QStringLiteral("k")] + 1) < 1e-5);
        QVERIFY(std::abs(bars[QStringLiteral("b")]) < 1e-5);
        QCOMPARE(bars[QStringLiteral("k")], metric(r, QStringLiteral("S.deflection.k")));
    }

    void tornadoShowsTheFifteenLargest()
    {
        // 40 parameters ranked by |S| = 40, 39, ..., 1 with alternating signs.
        ExperimentResult r;
        r.experiment = QStringLiteral("many");
        r.kind = QStringLiteral("sensitivity");
        QJsonArray ranking;
        for (int i = 0; i < 40; ++i)
            ranking.append(QJsonObject { { QStringLiteral("parameter"), QStringLiteral("p%1").arg(i) },
                { QStringLiteral("sensitivity"), (i % 2 ? -1.0 : 1.0) * (40 - i) } });
        r.details.insert(QStringLiteral("rankings"), QJsonObject { { QStringLiteral("stroke"), ranking } });
        const PlotSpec spec = standardPlot(r);
        QCOMPARE(spec.panels.size(), std::size_t(1));
        const PlotPanel& panel = spec.panels[0];
        QCOMPARE(panel.title, QStringLiteral("stroke: the 15 largest of 40 parameters"));
        QCOMPARE(panel.y.ticks.size(), std::size_t(15));
        QCOMPARE(panel.y.ticks.back().second, QStringLiteral("p14"));
        std::size_t bars = 0;
        for (const PlotSeries& s : panel.series) {
            bars += s.x.size();
            for (double y : s.y)
                QVERIFY(std::abs(y) >= 26);
        }
        QCOMPARE(bars, std::size_t(15));
    }

    void fitMeasuredAgainstFitted()
    {
        QTemporaryDir dir;
        const Project p = test::plotStudiesProject();
        test::writeMeasuredData(p, dir.path());
        const ExperimentResult r = test::runPlotStudy(p, QStringLiteral("identify"), dir.path());
        QVERIFY(test::closeRelative(metric(r, QStringLiteral("k")), 125, 1e-6));
        const PlotSpec spec = standardPlot(r);
        QCOMPARE(spec.panels.size(), std::size_t(2));
        const PlotPanel& data = spec.panels[0];
        QCOMPARE(data.x.label(), QStringLiteral("time [s]"));
        QCOMPARE(data.y.label(), QStringLiteral("displacement [mm]"));
        const PlotSeries* measured = seriesNamed(data, QStringLiteral("measured"));
        const PlotSeries* fitted = seriesNamed(data, QStringLiteral("fitted"));
        QVERIFY(measured && fitted && seriesNamed(data, QStringLiteral("initial model")));
        QCOMPARE(measured->style, SeriesStyle::Markers);
        QCOMPARE(fitted->style, SeriesStyle::Line);
        QCOMPARE(measured->x, r.independent);
        QCOMPARE(measured->y, test::column(r, QStringLiteral("measured")).values);
        QCOMPARE(fitted->y, test::column(r, QStringLiteral("displacement fitted")).values);
        // The data are x = F/k (1 - exp(-k t / b)) at k = 125: 80 mm at the end.
        QVERIFY(test::closeRelative(measured->y.back(), 80, 1e-8));
        const PlotPanel& residuals = spec.panels[1];
        QCOMPARE(residuals.y.label(), QStringLiteral("residual [mm]"));
        const PlotSeries* residual = seriesNamed(residuals, QStringLiteral("residual"));
        QVERIFY(residual);
        for (std::size_t i = 0; i < residual->y.size(); ++i)
            QVERIFY(std::abs(residual->y[i] - (fitted->y[i] - measured->y[i])) < 1e-9);
    }

    void aRunningFitPlotsItsResidualPerIteration()
    {
        // The partial results of a fit carry the table "iterations": a third panel shows the
        // residual RMS of each iteration, on a log axis while it stays above zero. The
        // result itself has no such table and keeps its two panels (above).
        QTemporaryDir dir;
        const Project p = test::plotStudiesProject();
        test::writeMeasuredData(p, dir.path());
        std::vector<ExperimentResult> partials;
        LiveResult live;
        live.setPublishInterval(std::chrono::milliseconds(0));
        live.setObserver([&partials](const ExperimentResult& partial, const RunProgress&) {
            partials.push_back(partial);
        });
        auto r = runExperiment(p, *p.experiment(QStringLiteral("identify")), {}, nullptr, dir.path(), &live);
        QVERIFY2(r.ok(), qPrintable(r.errorText()));
        QVERIFY(partials.size() >= 3);
        const ExperimentResult& running = partials[partials.size() - 2];
        const PlotSpec spec = standardPlot(running);
        QCOMPARE(spec.panels.size(), std::size_t(3));
        const PlotPanel& history = spec.panels[2];
        QCOMPARE(history.x.label(), QStringLiteral("iteration [1]"));
        QVERIFY(history.x.whole);
        QCOMPARE(history.y.label(), QStringLiteral("residual RMS [mm]"));
        const PlotSeries* rms = seriesNamed(history, QStringLiteral("residual RMS"));
        QVERIFY(rms);
        QCOMPARE(rms->style, SeriesStyle::LineMarkers);
        QCOMPARE(rms->x.size(),
            static_cast<std::size_t>(running.metrics.value(QStringLiteral("iterations")).value_or(0.0) + 1));
        QCOMPARE(rms->x.front(), 0.0);
        QCOMPARE(history.y.log, std::all_of(rms->y.begin(), rms->y.end(), [](double v) { return v > 0.0; }));
        // The data are exact: the residual falls from the initial k = 80 to next to nothing.
        QVERIFY2(rms->y.back() < 1e-3 * rms->y.front(),
            qPrintable(QStringLiteral("%1 -> %2").arg(rms->y.front()).arg(rms->y.back())));
        QCOMPARE(standardPlot(partials.back()).panels.size(), std::size_t(2));
    }

    void siMetricsGetAPrefix()
    {
        ExperimentResult r;
        r.experiment = QStringLiteral("load");
        r.kind = QStringLiteral("parameter_sweep");
        r.independentName = QStringLiteral("m_load");
        r.independentUnit = QStringLiteral("kg");
        r.independent = { 0, 0.1, 0.2 };
        r.columns.push_back({ QStringLiteral("stroke"), QStringLiteral("m"), 1.0, { 2.9e-4, 2.5e-4, 2e-4 } });
        r.columns.push_back({ QStringLiteral("force"), QStringLiteral("N"), 1.0, { 1500, 2500, 900 } });
        r.columns.push_back({ QStringLiteral("mass"), QStringLiteral("kg"), 1.0, { 1e-3, 2e-3, 3e-3 } });
        r.columns.push_back(
            { QStringLiteral("damping_b"), QStringLiteral("N*s/m"), 1.0, { 1e-3, 2e-3, 3e-3 } });
        r.columns.push_back({ QStringLiteral("time"), QStringLiteral("s"), 1.0, { 0.5, 2, 3 } });
        const PlotSpec spec = standardPlot(r);
        QCOMPARE(spec.panels.size(), std::size_t(5));
        QCOMPARE(spec.panels[0].y.label(), QStringLiteral("stroke [um]"));
        QVERIFY(test::closeRelative(spec.panels[0].series[0].y[0], 290, 1e-12));
        QCOMPARE(spec.panels[1].y.label(), QStringLiteral("force [kN]"));
        QVERIFY(test::closeRelative(spec.panels[1].series[0].y[1], 2.5, 1e-12));
        QCOMPARE(spec.panels[2].y.label(), QStringLiteral("mass [kg]")); // "mkg" is no unit
        QCOMPARE(spec.panels[3].y.label(), QStringLiteral("damping_b [N*s/m]")); // a compound unit stays
        QCOMPARE(spec.panels[4].y.label(), QStringLiteral("time [s]")); // 3 s needs no prefix
        QCOMPARE(spec.panels[4].series[0].y, (std::vector<double> { 0.5, 2, 3 }));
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
