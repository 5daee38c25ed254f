// monte_carlo: seeded and reproducible (run to run and 1 vs 2 threads), and the
// statistics of a metric linear in the sampled parameters match their closed forms.
#include "core/analysis/monte_carlo.h"
#include "core/io/result_files.h"
#include "core/kinds/run_experiment.h"
#include "study_projects.h"
#include "support/testsupport.h"

#include <QTest>

#include <cmath>

using namespace paynter;

namespace {

Result<ExperimentResult> run(const Project& project, const QString& name)
{
    const Experiment* e = project.experiment(name);
    if (!e)
        qFatal("no experiment %s", qPrintable(name));
    return runExperiment(project, *e);
}

double metric(const ExperimentResult& r, const QString& name)
{
    if (!r.metrics.contains(name))
        qFatal("no metric %s", qPrintable(name));
    return *r.metrics.value(name);
}

// The deflection F*C with F uniform +-20 % around 10 N and the compliance C = spring.C
// normal with a 10 % standard deviation around 0.01 m/N (the table's 1/k).
QString study(const QString& name, int samples, int threads, int seed = 7)
{
    return QStringLiteral(R"({ "name": "%1", "kind": "monte_carlo",
      "analysis": { "experiment": "static", "samples": %2, "seed": %4, "threads": %3, "output": "displacement",
        "parameters": [ { "name": "F", "tolerance": "20%", "distribution": "uniform" },
                        { "name": "spring.C", "tolerance": "10%", "distribution": "normal" } ] } })")
        .arg(name)
        .arg(samples)
        .arg(threads)
        .arg(seed);
}

} // namespace

class TestMonteCarlo : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void initTestCase() { qunsetenv("PAYNTER_THREADS"); }

    void meanAndStdMatchTheory()
    {
        constexpr int n = 2000;
        const Project p = test::springProject(study(QStringLiteral("mc"), n, 0));
        auto r = run(p, QStringLiteral("mc"));
        QVERIFY2(r.ok(), qPrintable(r.errorText()));
        // x = F C with independent F = F0 (1 + a U), U uniform on [-1, 1], and C = C0 (1 + b Z),
        // Z standard normal: E[x] = F0 C0, E[x^2] = F0^2 (1 + a^2/3) C0^2 (1 + b^2).
        const double F0 = 10.0, C0 = 0.01, a = 0.2, b = 0.1;
        const double mean = F0 * C0;
        const double variance = mean * mean * ((1 + a * a / 3) * (1 + b * b) - 1);
        const double sigma = std::sqrt(variance);
        // Sampling error: the mean within 4 standard errors sigma/sqrt(n); the standard
        // deviation within 4 of its standard errors, sigma sqrt((kurtosis - 1)/(4 n)); the
        // product's kurtosis is 2.66 (from its first four moments), rounded up to 3.5.
        const double meanTolerance = 4 * sigma / std::sqrt(n);
        const double stdTolerance = 4 * sigma * std::sqrt((3.5 - 1) / (4.0 * n));
        QVERIFY2(std::abs(metric(*r, QStringLiteral("deflection.mean")) - mean) < meanTolerance,
            qPrintable(QStringLiteral("mean %1, expected %2 +- %3")
                           .arg(metric(*r, QStringLiteral("deflection.mean")))
                           .arg(mean)
                           .arg(meanTolerance)));
        QVERIFY2(std::abs(metric(*r, QStringLiteral("deflection.std")) - sigma) < stdTolerance,
            qPrintable(QStringLiteral("std %1, expected %2 +- %3")
                           .arg(metric(*r, QStringLiteral("deflection.std")))
                           .arg(sigma)
                           .arg(stdTolerance)));
        // Every sample's deflection is its own F*C: the child really ran with the sampled values.
        QCOMPARE(r->independentName, QStringLiteral("sample"));
        QCOMPARE(r->columns[0].name, QStringLiteral("F"));
        QCOMPARE(r->columns[1].name, QStringLiteral("spring.C"));
        QCOMPARE(r->columns[2].name, QStringLiteral("deflection"));
        double lowF = 1e9, highF = -1e9;
        for (std::size_t i = 0; i < n; ++i) {
            const double F = r->columns[0].values[i], C = r->columns[1].values[i];
            QVERIFY(test::closeRelative(r->columns[2].values[i], F * C, 1e-8));
            lowF = std::min(lowF, F);
            highF = std::max(highF, F);
        }
        QVERIFY(lowF >= 8.0 && highF <= 12.0);
        QVERIFY(lowF < 8.05 && highF > 11.95); // 2000 uniform draws reach within 0.5 % of both ends
        QVERIFY(metric(*r, QStringLiteral("deflection.p5")) < metric(*r, QStringLiteral("deflection.p50")));
        QVERIFY(metric(*r, QStringLiteral("deflection.p50")) < metric(*r, QStringLiteral("deflection.p95")));
        QVERIFY(metric(*r, QStringLiteral("deflection.min")) <= metric(*r, QStringLiteral("deflection.p5")));
        // The band at the last time is the same samples' final displacement, in mm.
        QCOMPARE(r->tables.size(), std::size_t(1));
        const auto& bands = r->tables[0];
        QCOMPARE(bands.name, QStringLiteral("bands"));
        QCOMPARE(bands.columns[2].name, QStringLiteral("displacement p50"));
        QCOMPARE(bands.columns[2].unit, QStringLiteral("mm"));
        QVERIFY(test::closeRelative(
            bands.columns[2].values.back(), 1000 * metric(*r, QStringLiteral("deflection.p50")), 1e-12));
        QVERIFY(test::closeRelative(
            bands.columns[4].values.back(), 1000 * metric(*r, QStringLiteral("deflection.mean")), 1e-12));
        QCOMPARE(bands.columns[1].values.front(), 0.0); // everything starts at rest
    }

    void seededRunsAreIdentical()
    {
        const Project p = test::springProject(study(QStringLiteral("a"), 40, 1) + QStringLiteral(",\n")
            + study(QStringLiteral("b"), 40, 2) + QStringLiteral(",\n")
            + study(QStringLiteral("other"), 40, 2, 8));
        auto a = run(p, QStringLiteral("a"));
        auto again = run(p, QStringLiteral("a"));
        auto b = run(p, QStringLiteral("b"));
        auto other = run(p, QStringLiteral("other"));
        QVERIFY2(a.ok() && again.ok() && b.ok() && other.ok(), qPrintable(a.errorText() + b.errorText()));
        QCOMPARE(io::resultCsv(again.value()), io::resultCsv(a.value()));
        QCOMPARE(io::resultCsv(b.value()), io::resultCsv(a.value()));
        QCOMPARE(io::tableCsv(b->tables[0]), io::tableCsv(a->tables[0]));
        QVERIFY(io::resultCsv(other.value()) != io::resultCsv(a.value()));
    }

    void samplesAreIndependentOfEachOther()
    {
        // Sample i depends only on the seed and i: the first 10 of 40 are the 10 of a run of 10.
        const std::vector<analysis::VariedParameter> varied { { QStringLiteral("x"), 0.2, true,
                                                                  params::Distribution::Uniform },
            { QStringLiteral("y"), 1.0, false, params::Distribution::Normal } };
        const auto first = analysis::drawSample(7, 3, varied, { 10.0, 0.0 });
        const auto repeat = analysis::drawSample(7, 3, varied, { 10.0, 0.0 });
        QCOMPARE(first, repeat);
        QVERIFY(analysis::drawSample(7, 4, varied, { 10.0, 0.0 }) != first);
        QVERIFY(analysis::sampleSeed(7, 3) != analysis::sampleSeed(8, 3));
    }

    void drawsFollowTheirDistributions()
    {
        // Independent check of the samplers without any simulation: moments of 200000 draws.
        const std::vector<analysis::VariedParameter> varied { { QStringLiteral("u"), 1.0, false,
                                                                  params::Distribution::Uniform },
            { QStringLiteral("z"), 2.0, false, params::Distribution::Normal } };
        constexpr int n = 200000;
        double su = 0, suu = 0, sz = 0, szz = 0, szzzz = 0;
        for (int i = 0; i < n; ++i) {
            const auto v = analysis::drawSample(1, static_cast<std::uint64_t>(i), varied, { 5.0, -1.0 });
            QVERIFY(v[0] >= 4.0 && v[0] < 6.0);
            su += v[0] - 5.0;
            suu += (v[0] - 5.0) * (v[0] - 5.0);
            const double z = (v[1] + 1.0) / 2.0;
            sz += z;
            szz += z * z;
            szzzz += z * z * z * z;
        }
        // Standard errors: uniform mean 1/sqrt(3n), variance sqrt(4/45/n); normal mean
        // 1/sqrt(n), variance sqrt(2/n), fourth moment sqrt(96/n). Checked to 5 of them.
        QVERIFY(std::abs(su / n) < 5 / std::sqrt(3.0 * n));
        QVERIFY(std::abs(suu / n - 1.0 / 3.0) < 5 * std::sqrt(4.0 / 45.0 / n));
        QVERIFY(std::abs(sz / n) < 5 / std::sqrt(double(n)));
        QVERIFY(std::abs(szz / n - 1.0) < 5 * std::sqrt(2.0 / n));
        QVERIFY(std::abs(szzzz / n - 3.0) < 5 * std::sqrt(96.0 / n));
    }

    void percentilesInterpolateOrderStatistics()
    {
        const std::vector<double> sorted { 1, 2, 3, 4, 5 };
        QCOMPARE(analysis::percentile(sorted, 0.5), 3.0);
        QCOMPARE(analysis::percentile(sorted, 0.05), 1.2); // h = 0.2
        QCOMPARE(analysis::percentile(sorted, 0.95), 4.8);
        QCOMPARE(analysis::percentile({ 7.0 }, 0.95), 7.0);
    }

    void tableTolerancesAreTheDefault()
    {
        Project p = test::springProject(QStringLiteral(R"({ "name": "mc", "kind": "monte_carlo",
            "analysis": { "experiment": "static", "samples": 50 } })"));
        auto none = run(p, QStringLiteral("mc"));
        QVERIFY(!none.ok());
        QVERIFY2(none.errorText().contains(QStringLiteral("no parameter of the table has a tolerance")),
            qPrintable(none.errorText()));
        for (auto& parameter : p.parameters)
            if (parameter.name == QLatin1String("k")) {
                parameter.tolerance = 0.2;
                parameter.toleranceIsRelative = true;
            }
        auto r = run(p, QStringLiteral("mc"));
        QVERIFY2(r.ok(), qPrintable(r.errorText()));
        QCOMPARE(r->columns[0].name, QStringLiteral("k"));
        QCOMPARE(r->columns[0].unit, QStringLiteral("N/m"));
        for (std::size_t i = 0; i < 50; ++i) {
            const double k = r->columns[0].values[i];
            QVERIFY(k >= 80.0 && k <= 120.0);
            QVERIFY(test::closeRelative(r->columns[1].values[i], 10.0 / k, 1e-7));
        }
    }

    void settingsErrorsAreLocated()
    {
        const Project p = test::springProject(QStringLiteral(R"({ "name": "bad", "kind": "monte_carlo",
            "analysis": { "experiment": "static", "samples": 0,
              "parameters": [ { "name": "F", "tolerance": "abc" }, { "name": "k", "distribution": "cauchy" } ] } })"));
        auto r = run(p, QStringLiteral("bad"));
        QVERIFY(!r.ok());
        const QString text = r.errorText();
        QVERIFY2(text.contains(QStringLiteral("experiment 'bad': analysis.samples")), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("experiment 'bad': analysis.parameters[0].tolerance")),
            qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("experiment 'bad': analysis.parameters[1].distribution")),
            qPrintable(text));
    }
};

QTEST_GUILESS_MAIN(TestMonteCarlo)
#include "test_monte_carlo.moc"
