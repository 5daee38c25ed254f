// A transient compiled once and run at many parameter points (core/experiment/
// repeated_transient, CompiledModel::withParameters): every point's result is byte for byte
// the result of compiling from scratch (runExperiment), on the flagship (hinge thickness,
// load mass, a parameter that moves the step's time) and on an example; overrides that do
// not fit the compiled model are refused so that the caller compiles and reports them.
#include "support/project_support.h"

#include "core/experiment/repeated_transient.h"
#include "core/io/project_file.h"
#include "core/io/result_files.h"
#include "core/kinds/run_experiment.h"

#include <QTest>

using namespace paynter;

namespace {

Project load(const QString& relative)
{
    auto p = io::loadProjectFile(test::sourcePath(relative));
    if (!p)
        qFatal("%s", qPrintable(p.errorText()));
    return p.value();
}

// The reused run and the compiled-from-scratch run, as the files a user gets.
void compareWithScratch(const Project& project, const RepeatedTransient& repeated,
    const Experiment& experiment, const QMap<QString, QString>& overrides, const QString& folder)
{
    const auto reused = repeated.run(overrides, nullptr);
    QVERIFY(reused.has_value());
    QVERIFY2(reused->ok(), qPrintable(reused->errorText()));
    const auto scratch = runExperiment(project, experiment, overrides, nullptr, folder);
    QVERIFY2(scratch.ok(), qPrintable(scratch.errorText()));
    QCOMPARE(io::resultCsv(reused->value()), io::resultCsv(scratch.value()));
    QCOMPARE(io::resultJson(reused->value()), io::resultJson(scratch.value()));
}

} // namespace

class TestRepeatedTransient : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void flagshipPointsEqualCompilingFromScratch()
    {
        const Project project = load(QStringLiteral("projects/piezo-platform.bgproj"));
        const QString folder = test::sourcePath(QStringLiteral("projects"));
        const Experiment& travel = *project.experiment(QStringLiteral("travel-x"));
        const auto point = [](const char* thickness, const char* load) {
            return QMap<QString, QString> { { QStringLiteral("t_h"), QString::fromLatin1(thickness) },
                { QStringLiteral("m_load"), QString::fromLatin1(load) } };
        };
        const auto repeated = RepeatedTransient::prepare(project, travel, point("0.8", "0"), folder);
        QVERIFY(repeated.has_value());
        compareWithScratch(project, *repeated, travel, point("0.8", "0"), folder);
        compareWithScratch(project, *repeated, travel, point("0.7", "0"), folder);
        compareWithScratch(project, *repeated, travel, point("0.55", "0.2"), folder);
        // The run follows the value (0.8 mm: 289.8 um; 0.6 mm: 229.2 um, from scratch).
        const auto stroke = [&](const char* thickness) {
            const auto r = repeated->run(point(thickness, "0"), nullptr);
            return r && r->ok() ? r->value().metrics.value(QStringLiteral("stroke")).value_or(0.0) : 0.0;
        };
        QVERIFY(test::closeRelative(stroke("0.8"), 289.82985e-6, 1e-6));
        QVERIFY(test::closeRelative(stroke("0.6"), 229.24586e-6, 1e-6));
    }

    void aParameterThatMovesTheStepMovesItsBreakpoint()
    {
        const Project project = load(QStringLiteral("projects/piezo-platform.bgproj"));
        const QString folder = test::sourcePath(QStringLiteral("projects"));
        const Experiment& step = *project.experiment(QStringLiteral("step-x"));
        const auto at = [](const char* time) {
            return QMap<QString, QString> { { QStringLiteral("t_step"), QString::fromLatin1(time) } };
        };
        const auto repeated = RepeatedTransient::prepare(project, step, at("0.05"), folder);
        QVERIFY(repeated.has_value());
        // 0.05011 is off the output grid: the exact solver splits its interval there, which
        // it does only when the breakpoint follows the parameter.
        compareWithScratch(project, *repeated, step, at("0.05011"), folder);
        compareWithScratch(project, *repeated, step, at("0.2"), folder);
    }

    void exampleWithDerivedParameters()
    {
        const Project project = load(QStringLiteral("projects/examples/rc-circuit.bgproj"));
        const Experiment& charge = project.experiments.front();
        const auto resistance = [](const char* r) {
            return QMap<QString, QString> { { QStringLiteral("R"), QString::fromLatin1(r) } };
        };
        const auto repeated = RepeatedTransient::prepare(project, charge, resistance("1"), {});
        QVERIFY(repeated.has_value());
        compareWithScratch(project, *repeated, charge, resistance("2.5"), {});
        compareWithScratch(
            project, *repeated, charge, resistance("V0/10"), {}); // an expression over the table
    }

    void overridesThatDoNotFitAreLeftToTheCaller()
    {
        const Project project = load(QStringLiteral("projects/examples/rc-circuit.bgproj"));
        const Experiment& charge = project.experiments.front();
        const auto point = [](const char* r, const char* c) {
            return QMap<QString, QString> { { QStringLiteral("R"), QString::fromLatin1(r) },
                { QStringLiteral("C"), QString::fromLatin1(c) } };
        };
        const auto repeated = RepeatedTransient::prepare(project, charge, point("1", "1"), {});
        QVERIFY(repeated.has_value());
        QVERIFY(repeated->run(point("2", "3"), nullptr).has_value());
        // Other names than the compiled ones.
        QVERIFY(!repeated->run({ { QStringLiteral("R"), QStringLiteral("1") } }, nullptr).has_value());
        QVERIFY(!repeated->run({ { QStringLiteral("V0"), QStringLiteral("3") } }, nullptr).has_value());
        // A syntax error, a name that refers to itself, a capacitance the value check refuses:
        // runExperiment compiles them and says why.
        for (const auto& o : { point("1 +", "1"), point("R", "1"), point("1", "0") }) {
            QVERIFY2(!repeated->run(o, nullptr).has_value(), qPrintable(o.value(QStringLiteral("R"))));
            QVERIFY2(!runExperiment(project, charge, o).ok(), qPrintable(o.value(QStringLiteral("R"))));
        }
        // Not a transient: nothing to prepare.
        Experiment linear = charge;
        linear.kind = QStringLiteral("linear");
        QVERIFY(!RepeatedTransient::prepare(project, linear, {}, {}).has_value());
    }
};

QTEST_GUILESS_MAIN(TestRepeatedTransient)
#include "test_repeated_transient.moc"
