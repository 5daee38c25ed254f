// Property test: thousands of random graphs, almost all invalid (dangling bonds, wrong
// arity, conflicting sources, unknown types, garbage parameters and laws, bad inputs and
// settings), go through each stage of the compile pipeline in turn -- validateStructure,
// causality::assign, equations::buildSystem, checkParameterValues, Tape::compile -- and
// those that compile
// through a short simulation. Nothing may crash or hang, and every failure must be an
// error Diagnostic with a location and a message. CompiledModel::build must agree with the
// stages. The energy balance of valid graphs is the business of test_energy_balance and
// test_two_port_energy.
#include "core/causality/causality.h"
#include "core/equations/listing.h"
#include "core/equations/system_builder.h"
#include "core/equations/tape.h"
#include "core/experiment/compiled_model.h"
#include "core/experiment/parameter_sanity.h"
#include "core/io/project_format.h"
#include "core/model/validation.h"
#include "core/reliability/random_graphs.h"
#include "core/solve/simulation.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>

#include <array>

using namespace paynter;

namespace {

enum Stage { Structure, Causality, Equations, Values, Tape, Compiled, StageCount };
const char* const kStageNames[]
    = { "structure", "causality", "equations", "parameter values", "tape", "compiled" };

struct Tally {
    std::array<int, StageCount> stoppedAt {};
    int simulated = 0;
    int simulationErrors = 0;
    int total = 0;
};

// Every error must say where and what; returns an explanation of the first that does not.
QString unexplained(const Diagnostics& diagnostics)
{
    if (!diagnostics.hasErrors())
        return QStringLiteral("a failure without any error");
    for (const Diagnostic& d : diagnostics)
        if (d.severity == Severity::Error && (d.location.isEmpty() || d.message.isEmpty()))
            return QStringLiteral("error without %1: '%2'")
                .arg(d.location.isEmpty() ? QStringLiteral("a location") : QStringLiteral("a message"),
                    d.toString());
    return {};
}

QString describe(const Project& p)
{
    return QString::fromUtf8(io::writeProject(p));
}

// Runs the stages one by one, as CompiledModel::build does, and says where it stopped.
// Any unexplained failure is a test failure (reported through `problem`).
Stage runStages(const Project& project, QString& problem)
{
    const Diagnostics structure = validateStructure(project.graph);
    if (structure.hasErrors()) {
        problem = unexplained(structure);
        return Structure;
    }
    const auto assignment = causality::assign(project.graph);
    if (!assignment) {
        problem = unexplained(assignment.errors());
        return Causality;
    }
    const auto system = equations::buildSystem(project, assignment.value());
    if (!system) {
        problem = unexplained(system.errors());
        return Equations;
    }
    const Diagnostics values = checkParameterValues(project.graph, system.value());
    if (values.hasErrors()) {
        problem = unexplained(values);
        return Values;
    }
    equations::listing(system.value(), equations::ListingFormat::Text);
    equations::listing(system.value(), equations::ListingFormat::Latex);
    const auto tape = equations::Tape::compile(system.value());
    if (!tape) {
        problem = unexplained(tape.errors());
        return Tape;
    }
    return Compiled;
}

// A short, bounded run with each method: it may fail (the models are random), but only
// with an explained error.
void simulateBriefly(CompiledModel& model, Tally& tally, QString& problem)
{
    solve::SimulationRequest request;
    request.stop = 0.05;
    request.outputInterval = 0.01;
    request.settings.maxSteps = 5000;
    for (int v = 0; v < model.tape.variableCount(); ++v)
        request.record.push_back(v);
    for (const SolverMethod method : { SolverMethod::Bdf, SolverMethod::Adams, SolverMethod::Rk4 }) {
        request.settings.method = method;
        const auto result = solve::simulate(model.system, model.tape, request);
        ++tally.simulated;
        if (!result) {
            ++tally.simulationErrors;
            if (problem.isEmpty())
                problem = unexplained(result.errors());
        }
    }
}

void check(const Project& project, Tally& tally)
{
    ++tally.total;
    QString problem;
    const Stage stage = runStages(project, problem);
    ++tally.stoppedAt[stage];
    QVERIFY2(problem.isEmpty(), qPrintable(problem + QStringLiteral("\n") + describe(project)));
    auto model = CompiledModel::build(project);
    QVERIFY2(model.ok() == (stage == Compiled),
        qPrintable(QStringLiteral("CompiledModel::build disagrees with the stages (%1): %2")
                       .arg(QString::fromLatin1(kStageNames[stage]), model.errorText())));
    if (!model) {
        QVERIFY2(unexplained(model.errors()).isEmpty(), qPrintable(unexplained(model.errors())));
        return;
    }
    simulateBriefly(model.value(), tally, problem);
    QVERIFY2(problem.isEmpty(), qPrintable(problem + QStringLiteral("\n") + describe(project)));
}

void report(const char* what, const Tally& t)
{
    qInfo("%s: %d graphs; stopped at structure %d, causality %d, equations %d, parameter values %d, tape %d; "
          "compiled %d; %d simulations, %d ended in an explained solver error",
        what, t.total, t.stoppedAt[Structure], t.stoppedAt[Causality], t.stoppedAt[Equations],
        t.stoppedAt[Values], t.stoppedAt[Tape], t.stoppedAt[Compiled], t.simulated, t.simulationErrors);
}

} // namespace

class TestRandomGraphs : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void wildGraphsAreRefusedWithMessages()
    {
        test::RandomGraphs random(1);
        Tally tally;
        for (int trial = 0; trial < 4000; ++trial) {
            check(random.wild(), tally);
            if (QTest::currentTestFailed())
                return;
        }
        report("wild graphs", tally);
        QVERIFY(tally.stoppedAt[Structure] > 1000);
        QVERIFY(tally.stoppedAt[Compiled] + tally.stoppedAt[Causality] + tally.stoppedAt[Equations] > 0);
    }

    void validTreesCompile()
    {
        test::RandomGraphs random(2);
        Tally tally;
        for (int trial = 0; trial < 500; ++trial) {
            check(random.tree(), tally);
            if (QTest::currentTestFailed())
                return;
        }
        report("valid trees", tally);
        QCOMPARE(tally.stoppedAt[Structure], 0);
        QVERIFY(tally.stoppedAt[Compiled] > 300);
    }

    void mutatedTreesAreRefusedWithMessages()
    {
        test::RandomGraphs random(3);
        Tally tally;
        QMap<QString, int> mutations;
        for (int trial = 0; trial < 3000; ++trial) {
            Project p = random.tree();
            const int count = random.uniform(1, 3);
            for (int m = 0; m < count; ++m)
                mutations[random.mutate(p)] += 1;
            check(p, tally);
            if (QTest::currentTestFailed())
                return;
        }
        report("mutated trees", tally);
        for (auto it = mutations.constBegin(); it != mutations.constEnd(); ++it)
            qInfo("  mutation '%s': %d", qPrintable(it.key()), it.value());
        QVERIFY(tally.stoppedAt[Structure] > 0 && tally.stoppedAt[Causality] > 0
            && tally.stoppedAt[Equations] > 0);
    }

    void unknownTypesInFilesAreRefusedAtTheirPath()
    {
        // Kinds are an enum in memory, so unknown types can only come from a file.
        test::RandomGraphs random(4);
        int refused = 0;
        for (int trial = 0; trial < 500; ++trial) {
            const Project p = random.tree();
            QJsonObject root = QJsonDocument::fromJson(io::writeProject(p)).object();
            QJsonArray elements = root.value(QStringLiteral("elements")).toArray();
            const int victim = random.uniform(0, static_cast<int>(elements.size()) - 1);
            QJsonObject element = elements.at(victim).toObject();
            element.insert(QStringLiteral("type"),
                random.pick(QStringList { QStringLiteral("Q"), QString(), QStringLiteral("se"),
                    QStringLiteral("junction"), QStringLiteral("0 ") }));
            elements.replace(victim, element);
            root.insert(QStringLiteral("elements"), elements);
            const auto result
                = io::readProject(QJsonDocument(root).toJson(), QStringLiteral("mutated.bgproj"));
            QVERIFY(!result.ok());
            QVERIFY(unexplained(result.errors()).isEmpty());
            const QString where = QStringLiteral("elements[%1].type").arg(victim);
            QVERIFY2(std::any_of(result.errors().begin(), result.errors().end(),
                         [&](const Diagnostic& d) { return d.location == where; }),
                qPrintable(result.errorText()));
            ++refused;
        }
        qInfo("unknown types: %d files refused at the element's type", refused);
    }
};

QTEST_GUILESS_MAIN(TestRandomGraphs)
#include "test_random_graphs.moc"
