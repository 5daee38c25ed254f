// The flagship's transients on the exact solver (core/solve/exact_linear): chosen
// automatically although the PZT components carry the Maxwell-slip hysteresis branch
// (switched off by a zero parameter, its states held at rest), and equal to CVODE BDF at
// rtol 1e-12, the independent second method, on every output of every transient of Fig. 12,
// Fig. 15 and Table 3 (travel-y is travel-x by the stage's symmetry). Over the first 0.1 s,
// which hold the step (at 0.05 s) and its ringing, the whole rise of the cycloid (t_r = 0.1 s) and the start
// of the sine: CVODE needs 0.7 to 2.1 million steps at this tolerance for the whole runs (38 s here, minutes
// under sanitizers); the exact solver is the same on any length.
#include "support/project_support.h"

#include "core/io/project_file.h"
#include "core/kinds/run_experiment.h"

#include <QTest>

#include <algorithm>
#include <cmath>

using namespace paynter;

namespace {

// Largest |a - b| over the run, relative to the largest |b|.
double relativeDifference(const std::vector<double>& a, const std::vector<double>& b)
{
    if (a.size() != b.size())
        return 1.0;
    double worst = 0.0, size = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        worst = std::max(worst, std::abs(a[i] - b[i]));
        size = std::max(size, std::abs(b[i]));
    }
    return size > 0 ? worst / size : worst;
}

} // namespace

class TestFlagshipExact : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void everyTransientAgreesWithCvode_data()
    {
        QTest::addColumn<QString>("experiment");
        for (const char* name : { "travel-x", "travel-z", "travel-rx", "step-x", "cycloidal-x" })
            QTest::newRow(name) << QString::fromLatin1(name);
    }

    void everyTransientAgreesWithCvode()
    {
        QFETCH(QString, experiment);
        auto loaded = io::loadProjectFile(test::sourcePath(QStringLiteral("projects/piezo-platform.bgproj")));
        QVERIFY2(loaded.ok(), qPrintable(loaded.errorText()));
        const Project& project = loaded.value();
        const QString folder = test::sourcePath(QStringLiteral("projects"));
        Experiment e = *project.experiment(experiment);
        e.stop = 0.1;
        auto exact = runExperiment(project, e, {}, nullptr, folder);
        QVERIFY2(exact.ok(), qPrintable(exact.errorText()));
        QCOMPARE(exact->statistics.method, QStringLiteral("exact"));
        QVERIFY2(exact->statistics.reason.contains(QStringLiteral("held at rest")),
            qPrintable(exact->statistics.reason));

        e.solver.method = SolverMethod::Bdf;
        e.solver.relTol = 1e-12;
        e.solver.absTol = 1e-18;
        auto cvode = runExperiment(project, e, {}, nullptr, folder);
        QVERIFY2(cvode.ok(), qPrintable(cvode.errorText()));
        QCOMPARE(cvode->statistics.method, QStringLiteral("cvode-bdf"));
        QCOMPARE(exact->independent, cvode->independent);
        QCOMPARE(exact->columns.size(), cvode->columns.size());
        double worst = 0.0;
        for (std::size_t c = 0; c < exact->columns.size(); ++c) {
            const double difference = relativeDifference(exact->columns[c].values, cvode->columns[c].values);
            qInfo("%s: %.2g (CVODE %lld steps)", qPrintable(exact->columns[c].name), difference,
                static_cast<long long>(cvode->statistics.steps));
            worst = std::max(worst, difference);
        }
        // CVODE's own global error at rtol 1e-12 is the bound of this comparison.
        QVERIFY2(worst < 1e-10, qPrintable(QString::number(worst)));
    }
};

QTEST_GUILESS_MAIN(TestFlagshipExact)
#include "test_flagship_exact.moc"
