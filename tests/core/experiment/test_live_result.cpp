// A live view of a transient run sees a prefix of the final result while it runs and the
// whole of it, value for value, at the end; a second run starts from nothing.
#include "core/experiment/live_result.h"
#include "core/io/project_file.h"
#include "core/kinds/run_experiment.h"
#include "support/testsupport.h"

#include <QTest>

using namespace paynter;

class TestLiveResult : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void followsTheRunRowForRow()
    {
        auto project = io::loadProjectFile(
            test::sourcePath(QStringLiteral("projects/examples/mass-spring-damper.bgproj")));
        QVERIFY2(project.ok(), qPrintable(project.errorText()));
        const Experiment* step = project->experiment(QStringLiteral("step"));
        QVERIFY(step);
        LiveResult live;
        auto result = runExperiment(*project, *step, {}, nullptr, {}, &live);
        QVERIFY2(result.ok(), qPrintable(result.errorText()));
        const ExperimentResult seen = live.snapshot();
        QCOMPARE(seen.independent, result->independent);
        QCOMPARE(seen.columns.size(), result->columns.size());
        for (std::size_t c = 0; c < seen.columns.size(); ++c) {
            QCOMPARE(seen.columns[c].name, result->columns[c].name);
            QCOMPARE(seen.columns[c].unit, result->columns[c].unit);
            QCOMPARE(seen.columns[c].values, result->columns[c].values); // the same display-unit division
        }

        auto again = runExperiment(
            *project, *step, { { QStringLiteral("k"), QStringLiteral("400") } }, nullptr, {}, &live);
        QVERIFY(again.ok());
        QCOMPARE(live.rows(), again->independent.size());
    }

    void otherKindsLeaveItEmpty()
    {
        auto project = io::loadProjectFile(
            test::sourcePath(QStringLiteral("projects/examples/mass-spring-damper.bgproj")));
        QVERIFY(project.ok());
        LiveResult live;
        auto bode
            = runExperiment(*project, *project->experiment(QStringLiteral("bode")), {}, nullptr, {}, &live);
        QVERIFY2(bode.ok(), qPrintable(bode.errorText()));
        QCOMPARE(live.rows(), std::size_t(0));
    }
};

QTEST_GUILESS_MAIN(TestLiveResult)
#include "test_live_result.moc"
