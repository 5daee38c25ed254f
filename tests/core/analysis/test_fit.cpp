// fit: recovers k and b of the mass-spring-damper from its own step response with
// seeded Gaussian noise, within 3 standard errors; for a parameter the model is linear in
// the estimate and its standard error equal the closed-form linear least-squares ones.
#include "core/analysis/fit.h"
#include "core/io/result_files.h"
#include "core/kinds/run_experiment.h"
#include "study_projects.h"
#include "support/testsupport.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <numbers>
#include <random>

using namespace paynter;

namespace {

// Standard normal draws by Box-Muller on a fixed engine: the same numbers everywhere.
class Noise {
public:
    explicit Noise(std::uint64_t seed)
        : m_engine(seed)
    {
    }
    double next()
    {
        const double u1 = static_cast<double>(m_engine() >> 11) * 0x1.0p-53;
        const double u2 = static_cast<double>(m_engine() >> 11) * 0x1.0p-53;
        return std::sqrt(-2.0 * std::log(1.0 - u1)) * std::cos(2.0 * std::numbers::pi * u2);
    }

private:
    std::mt19937_64 m_engine;
};

// Writes time,value of the child's output plus sigma * noise; returns the clean values.
std::vector<double> writeData(const Project& p, const QString& child, const QString& output, double sigma,
    const QString& path, std::vector<double>* noisy = nullptr)
{
    auto clean = runExperiment(p, *p.experiment(child));
    if (!clean)
        qFatal("%s", qPrintable(clean.errorText()));
    const OutputColumn* column = nullptr;
    for (const auto& c : clean->columns)
        if (c.name == output)
            column = &c;
    Noise noise(20240611);
    QByteArray csv = "time [s],measured\n";
    for (std::size_t i = 0; i < clean->independent.size(); ++i) {
        const double y = column->values[i] + sigma * noise.next();
        if (noisy)
            noisy->push_back(y);
        csv += QByteArray::number(clean->independent[i], 'g', 17) + ',' + QByteArray::number(y, 'g', 17)
            + '\n';
    }
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(csv) != csv.size())
        qFatal("cannot write %s", qPrintable(path));
    return column->values;
}

double metric(const ExperimentResult& r, const QString& name)
{
    return r.metrics.value(name).value_or(0.0);
}

} // namespace

class TestFit : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void initTestCase() { qunsetenv("PAYNTER_THREADS"); }

    void recoversStiffnessAndDamping()
    {
        QTemporaryDir dir;
        const Project p = test::massSpringDamperProject(QStringLiteral(R"({ "name": "identify", "kind": "fit",
            "analysis": { "experiment": "step", "output": "displacement", "data": "measured.csv",
              "parameters": [ { "name": "k", "initial": 80, "min": 1, "max": 1000 },
                              { "name": "b", "initial": 3, "min": 0.01, "max": 100 } ] } })"));
        const double sigma = 0.5; // mm, against a 100 mm final displacement
        writeData(p, QStringLiteral("step"), QStringLiteral("displacement"), sigma,
            QDir(dir.path()).filePath(QStringLiteral("measured.csv")));
        auto r = runExperiment(p, *p.experiment(QStringLiteral("identify")), {}, nullptr, dir.path());
        QVERIFY2(r.ok(), qPrintable(r.errorText()));
        const double k = metric(*r, QStringLiteral("k")), seK = metric(*r, QStringLiteral("k.stderr"));
        const double b = metric(*r, QStringLiteral("b")), seB = metric(*r, QStringLiteral("b.stderr"));
        const QString report = QStringLiteral("k = %1 +- %2, b = %3 +- %4").arg(k).arg(seK).arg(b).arg(seB);
        qInfo("%s, residual rms %g m", qPrintable(report), metric(*r, QStringLiteral("residual_rms")));
        QVERIFY2(seK > 0 && seB > 0, qPrintable(report));
        QVERIFY2(std::abs(k - 100.0) < 3 * seK, qPrintable(report));
        QVERIFY2(std::abs(b - 2.0) < 3 * seB, qPrintable(report));
        // The errors are small enough for the test to mean something.
        QVERIFY2(seK < 0.5 && seB < 0.05, qPrintable(report));
        QCOMPARE(r->metrics.find(QStringLiteral("k"))->unit, QStringLiteral("N/m"));
        // RMS of 301 residuals estimates sigma to about 1/sqrt(2*301) = 4 %.
        const double rms = metric(*r, QStringLiteral("residual_rms"));
        QVERIFY2(std::abs(rms - sigma * 1e-3) < 0.12 * sigma * 1e-3, qPrintable(QString::number(rms)));
        QVERIFY(r->details.value(QStringLiteral("converged")).toBool());
        // CSV: time, measured, fitted, residual, initial model.
        const QByteArray csv = io::resultCsv(r.value());
        QVERIFY2(
            csv.startsWith(
                "time [s],measured [mm],displacement fitted [mm],residual [mm],displacement initial [mm]\n"),
            csv.left(200).constData());
        QCOMPARE(r->independent.size(), std::size_t(301));
        for (std::size_t i = 0; i < 301; ++i)
            QVERIFY(
                std::abs(r->columns[1].values[i] - r->columns[0].values[i] - r->columns[2].values[i]) < 1e-9);
    }

    void linearParameterMatchesClosedFormLeastSquares()
    {
        // x(t) is proportional to F0, so with g = x / F0 at the nominal point the least-squares
        // estimate is F = sum(g y) / sum(g^2) and its standard error s / sqrt(sum(g^2)).
        QTemporaryDir dir;
        const Project p = test::massSpringDamperProject(QStringLiteral(R"({ "name": "force", "kind": "fit",
            "analysis": { "experiment": "step", "output": "displacement", "data": "force.csv", "unit": "m",
              "parameters": [ { "name": "F0", "initial": 4 } ] } })"));
        std::vector<double> y;
        const double sigma = 2.0; // mm
        const auto clean = writeData(p, QStringLiteral("step"), QStringLiteral("displacement"), sigma,
            QDir(dir.path()).filePath(QStringLiteral("force.csv")), &y);
        // The file is in mm but declared in m here: the data are 1000 times the model in m.
        double gy = 0, gg = 0;
        for (std::size_t i = 0; i < y.size(); ++i) {
            const double g = clean[i] * 1e-3 / 10.0; // m per N
            gy += g * y[i];
            gg += g * g;
        }
        const double F = gy / gg;
        double ssr = 0;
        for (std::size_t i = 0; i < y.size(); ++i)
            ssr += std::pow(y[i] - F * clean[i] * 1e-3 / 10.0, 2);
        const double se = std::sqrt(ssr / static_cast<double>(y.size() - 1)) / std::sqrt(gg);
        auto r = runExperiment(p, *p.experiment(QStringLiteral("force")), {}, nullptr, dir.path());
        QVERIFY2(r.ok(), qPrintable(r.errorText()));
        qInfo("F0 = %.10g +- %.6g (closed form %.10g +- %.6g)", metric(*r, QStringLiteral("F0")),
            metric(*r, QStringLiteral("F0.stderr")), F, se);
        QVERIFY2(test::closeRelative(metric(*r, QStringLiteral("F0")), F, 1e-6),
            qPrintable(QStringLiteral("%1 vs %2")
                           .arg(metric(*r, QStringLiteral("F0")), 0, 'g', 12)
                           .arg(F, 0, 'g', 12)));
        QVERIFY2(test::closeRelative(metric(*r, QStringLiteral("F0.stderr")), se, 1e-4),
            qPrintable(QStringLiteral("%1 vs %2")
                           .arg(metric(*r, QStringLiteral("F0.stderr")), 0, 'g', 12)
                           .arg(se, 0, 'g', 12)));
        QCOMPARE(r->columns[0].unit, QStringLiteral("m"));
    }

    void boundsHoldAndErrorsAreClear()
    {
        QTemporaryDir dir;
        const Project p = test::massSpringDamperProject(QStringLiteral(R"({ "name": "bounded", "kind": "fit",
            "analysis": { "experiment": "step", "output": "displacement", "data": "measured.csv",
              "parameters": [ { "name": "k", "initial": 60, "min": 50, "max": 90 } ] } },
            { "name": "nodata", "kind": "fit",
              "analysis": { "experiment": "step", "output": "displacement", "data": "missing.csv", "parameters": [ { "name": "k" } ] } },
            { "name": "badfile", "kind": "fit",
              "analysis": { "experiment": "step", "output": "displacement", "data": "bad.csv", "parameters": [ { "name": "k" } ] } },
            { "name": "outside", "kind": "fit",
              "analysis": { "experiment": "step", "output": "displacement", "data": "measured.csv",
                "parameters": [ { "name": "k", "initial": 200, "min": 1, "max": 150 } ] } })"));
        writeData(p, QStringLiteral("step"), QStringLiteral("displacement"), 0.5,
            QDir(dir.path()).filePath(QStringLiteral("measured.csv")));
        auto r = runExperiment(p, *p.experiment(QStringLiteral("bounded")), {}, nullptr, dir.path());
        QVERIFY2(r.ok(), qPrintable(r.errorText()));
        QCOMPARE(metric(*r, QStringLiteral("k")), 90.0); // the true 100 is beyond the bound
        QVERIFY(r->notes.toString().contains(QStringLiteral("at its bound")));

        auto nodata = runExperiment(p, *p.experiment(QStringLiteral("nodata")), {}, nullptr, dir.path());
        QVERIFY(!nodata.ok());
        QVERIFY2(nodata.errors().items().front().location.startsWith(
                     QStringLiteral("experiment 'nodata': analysis.data: ")),
            qPrintable(nodata.errorText()));
        QFile bad(QDir(dir.path()).filePath(QStringLiteral("bad.csv")));
        QVERIFY(bad.open(QIODevice::WriteOnly));
        bad.write("time,value\n0,1\n0.1,x\n");
        bad.close();
        auto badfile = runExperiment(p, *p.experiment(QStringLiteral("badfile")), {}, nullptr, dir.path());
        QVERIFY(!badfile.ok());
        QVERIFY2(
            badfile.errorText().contains(QStringLiteral("bad.csv:3: column 2 (value): 'x' is not a number")),
            qPrintable(badfile.errorText()));
        auto outside = runExperiment(p, *p.experiment(QStringLiteral("outside")), {}, nullptr, dir.path());
        QVERIFY(!outside.ok());
        QCOMPARE(outside.errors().items().front().location,
            QStringLiteral("experiment 'outside': analysis.parameters[0].initial"));
    }
};

QTEST_GUILESS_MAIN(TestFit)
#include "test_fit.moc"
