// Making a submodel from a selection: on shipped examples and small graphs, the extracted
// project checks clean, saves and reads back unchanged, and simulates to the same outputs
// as the original; what cannot be extracted is refused with a message naming the element.
#include "core/experiment/transient.h"
#include "core/io/project_file.h"
#include "core/io/project_format.h"
#include "core/kinds/run_experiment.h"
#include "core/model/extract_submodel.h"
#include "core/model/flatten.h"
#include "core/model/validation.h"
#include "support/testsupport.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QTest>

using namespace paynter;

namespace {

Project example(const QString& file)
{
    auto project = io::loadProjectFile(test::sourcePath(QStringLiteral("projects/examples/") + file));
    if (!project)
        qFatal("%s", qPrintable(project.errorText()));
    return project.value();
}

Project read(const QByteArray& json)
{
    auto project = io::readProject(json, QStringLiteral("test.bgproj"));
    if (!project)
        qFatal("%s", qPrintable(project.errorText()));
    return project.value();
}

std::vector<ElementId> idsOf(const Project& project, const QStringList& names)
{
    std::vector<ElementId> ids;
    for (const QString& name : names) {
        const Element* e = project.graph.elementByName(name);
        if (!e)
            qFatal("no element %s", qPrintable(name));
        ids.push_back(e->id);
    }
    return ids;
}

Project extracted(
    const Project& project, const QStringList& names, const QString& definition = QStringLiteral("Sub"))
{
    auto result = extractSubmodel(project, idsOf(project, names), definition);
    if (!result)
        qFatal("%s", qPrintable(result.errorText()));
    return result->project;
}

QString refusal(const Project& project, const std::vector<ElementId>& selection,
    const QString& definition = QStringLiteral("Sub"))
{
    const auto result = extractSubmodel(project, selection, definition);
    return result ? QString() : result.errorText();
}

// The project with the instance's overrides taken away: the definition's defaults alone.
Project withDefaults(Project project, const QString& instance)
{
    for (auto& [id, e] : project.graph.elements)
        if (e.name == instance)
            e.parameters.clear();
    return project;
}

// The first experiment, run with a solver whose steps do not depend on the order of the
// states (flattening numbers the moved elements anew): exact for linear models, RK4 else.
ExperimentResult run(const Project& project, SolverMethod method)
{
    Experiment experiment = project.experiments.front();
    experiment.solver.method = method;
    auto result = runExperiment(project, experiment);
    if (!result)
        qFatal("%s", qPrintable(result.errorText()));
    return result.value();
}

} // namespace

class TestExtractSubmodel : public QObject {
    Q_OBJECT

    // (a) the model checks clean and (b) it saves and reads back as it is; (c) every output
    // of the first experiment equals the original's at every time.
    void expectSameModel(const Project& original, const Project& result, SolverMethod method)
    {
        auto flat = flatten(result, {});
        QVERIFY2(flat, qPrintable(flat.errorText()));
        const Diagnostics structure = validateStructure(flat->project.graph);
        QVERIFY2(!structure.hasErrors(), qPrintable(structure.toString()));
        auto reread = io::readProject(io::writeProject(result), QStringLiteral("extracted.bgproj"));
        QVERIFY2(reread, qPrintable(reread.errorText()));
        QVERIFY(reread.value() == result);

        const ExperimentResult before = run(original, method);
        const ExperimentResult after = run(result, method);
        QCOMPARE(after.independent.size(), before.independent.size());
        QCOMPARE(after.columns.size(), before.columns.size());
        QVERIFY(!before.columns.empty());
        for (std::size_t c = 0; c < before.columns.size(); ++c) {
            QCOMPARE(after.columns[c].name, before.columns[c].name);
            const auto& a = after.columns[c].values;
            const auto& b = before.columns[c].values;
            QCOMPARE(a.size(), b.size());
            double largest = 0.0;
            for (double v : b)
                largest = std::max(largest, std::abs(v));
            for (std::size_t i = 0; i < b.size(); ++i)
                QVERIFY2(test::closeRelative(a[i], b[i], 1e-9, 1e-12 * largest),
                    qPrintable(QStringLiteral("%1 at row %2: %3 vs %4")
                                   .arg(before.columns[c].name)
                                   .arg(i)
                                   .arg(a[i], 0, 'g', 17)
                                   .arg(b[i], 0, 'g', 17)));
        }
    }

private Q_SLOTS:
    // The loop of the series RLC, its source outside: one power port at the junction, the
    // parameters in mH and uF still from the global table, the outputs through the instance.
    void seriesRlcLoop()
    {
        const Project original = example(QStringLiteral("series-rlc.bgproj"));
        const auto result
            = extractSubmodel(original, idsOf(original, { "loop", "R1", "L1", "C1" }), QStringLiteral("RLC"));
        QVERIFY2(result, qPrintable(result.errorText()));
        const Project& p = result->project;
        QCOMPARE(p.submodels.size(), std::size_t(1));
        const SubmodelDefinition& d = p.submodels.front();
        QCOMPARE(d.name, QStringLiteral("RLC"));
        QCOMPARE(d.graph.elements.size(), std::size_t(4));
        QCOMPARE(d.graph.bonds.size(), std::size_t(3));
        QCOMPARE(d.ports.size(), std::size_t(1));
        QCOMPARE(d.ports.front().name, QStringLiteral("loop"));
        QCOMPARE(d.ports.front().element, QStringLiteral("loop"));
        QCOMPARE(d.parameters.size(), std::size_t(3));
        QCOMPARE(p.graph.elements.size(), std::size_t(3)); // u, Vs, the instance
        const Element* instance = p.graph.element(result->instance);
        QVERIFY(instance);
        QCOMPARE(instance->name, QStringLiteral("RLC"));
        QCOMPARE(instance->kind, ElementKind::Submodel);
        QCOMPARE(instance->settings.value(kDefinitionSetting), QStringLiteral("RLC"));
        QCOMPARE(instance->position, QPointF(150, -40)); // the centre of the selection
        QCOMPARE(instance->parameters.value(QStringLiteral("L")), QStringLiteral("L"));
        QCOMPARE(instance->parameters.value(QStringLiteral("R")), QStringLiteral("R"));
        // The copies' defaults are the globals' values, in SI units where the global's is
        // scaled (an override's names give SI values, whatever the entry's unit).
        const auto copy = [&](const char* name) {
            return *std::find_if(d.parameters.begin(), d.parameters.end(),
                [&](const auto& p) { return p.name == QLatin1String(name); });
        };
        QCOMPARE(copy("L").expression, QStringLiteral("0.1"));
        QCOMPARE(copy("L").unit, QStringLiteral("H"));
        QCOMPARE(copy("R").unit, QStringLiteral("Ohm"));
        QCOMPARE(copy("R").expression, QStringLiteral("10"));
        expectSameModel(original, withDefaults(p, QStringLiteral("RLC")), SolverMethod::Exact);
        const Bond& outer = p.graph.bonds.at(BondId { 1 });
        QCOMPARE(outer.to, (PortRef { result->instance, QStringLiteral("loop") }));
        QCOMPARE(p.output(QStringLiteral("v_C"))->quantity, QStringLiteral("RLC.C1.e"));
        expectSameModel(original, p, SolverMethod::Exact);
    }

    // Two one-ports off the junction: a port each, led to the element's own port.
    void seriesRlcOnePorts()
    {
        const Project original = example(QStringLiteral("series-rlc.bgproj"));
        const Project p = extracted(original, { "R1", "L1" });
        const SubmodelDefinition& d = p.submodels.front();
        QCOMPARE(d.ports.size(), std::size_t(2));
        QCOMPARE(d.ports[0].name, QStringLiteral("R1"));
        QCOMPARE(d.ports[1].name, QStringLiteral("L1"));
        QVERIFY(d.graph.bonds.empty());
        expectSameModel(original, p, SolverMethod::Exact);
    }

    // The gyrator alone: its two ports by name; and the motor's electrical side with it.
    void dcMotorTwoPort()
    {
        const Project original = example(QStringLiteral("dc-motor.bgproj"));
        const Project gyrator = extracted(original, { "motor" });
        QCOMPARE(gyrator.submodels.front().ports.size(), std::size_t(2));
        QCOMPARE(gyrator.submodels.front().ports[0].name, QStringLiteral("motor_p1"));
        QCOMPARE(gyrator.submodels.front().ports[1].name, QStringLiteral("motor_p2"));
        QCOMPARE(gyrator.output(QStringLiteral("torque"))->quantity, QStringLiteral("Sub.motor.p2.e"));
        expectSameModel(original, gyrator, SolverMethod::Exact);
        expectSameModel(original, extracted(original, { "supply", "armature", "Ra", "La", "motor" }),
            SolverMethod::Exact);
    }

    // The step source's signal crosses into the submodel: an input port and a constant.
    void signalIntoSubmodel()
    {
        const Project original = example(QStringLiteral("series-rlc.bgproj"));
        const Project p = extracted(original, { "Vs", "loop", "R1" });
        const SubmodelDefinition& d = p.submodels.front();
        const SubmodelPort* in = d.port(QStringLiteral("u"));
        QVERIFY(in);
        QCOMPARE(in->kind, PortKind::Input);
        QCOMPARE(d.graph.elementByName(QStringLiteral("u"))->kind, ElementKind::Constant);
        QCOMPARE(d.graph.elementByName(QStringLiteral("Vs"))->inputs,
            std::vector<ElementId> { d.graph.elementByName(QStringLiteral("u"))->id });
        const Element* instance = p.graph.elementByName(QStringLiteral("Sub"));
        QCOMPARE(instance->inputs, std::vector<ElementId> { p.graph.elementByName(QStringLiteral("u"))->id });
        expectSameModel(original, p, SolverMethod::Exact);
    }

    // The step source alone: an output port the outer source reads.
    void signalOutOfSubmodel()
    {
        const Project original = example(QStringLiteral("series-rlc.bgproj"));
        const Project p = extracted(original, { "u" });
        const SubmodelDefinition& d = p.submodels.front();
        QCOMPARE(d.ports.size(), std::size_t(1));
        QCOMPARE(d.ports.front().kind, PortKind::Output);
        const Element* instance = p.graph.elementByName(QStringLiteral("Sub"));
        QCOMPARE(
            p.graph.elementByName(QStringLiteral("Vs"))->inputs, std::vector<ElementId> { instance->id });
        expectSameModel(original, p, SolverMethod::Exact);
    }

    // Two signals read out of the submodel: each reader names the output it reads.
    void twoOutputsAreNamed()
    {
        const Project original = read(R"j({"formatVersion": 1, "name": "t",
            "elements": [
              { "id": 1, "type": "sine", "name": "a", "parameters": { "amplitude": "2", "frequency": "3" } },
              { "id": 2, "type": "step", "name": "s", "parameters": { "amplitude": "1", "time": "0.2" } },
              { "id": 3, "type": "MSe", "name": "E", "inputs": [1] },
              { "id": 4, "type": "MSf", "name": "F", "inputs": [2] },
              { "id": 5, "type": "1", "name": "J" }, { "id": 6, "type": "0", "name": "K" },
              { "id": 7, "type": "R", "name": "R1", "parameters": { "R": "2" } },
              { "id": 8, "type": "C", "name": "C1", "parameters": { "C": "0.1" } },
              { "id": 9, "type": "I", "name": "I1", "parameters": { "I": "0.5" } } ],
            "bonds": [ { "id": 1, "from": { "element": 3 }, "to": { "element": 5 } },
                       { "id": 2, "from": { "element": 5 }, "to": { "element": 7 } },
                       { "id": 3, "from": { "element": 5 }, "to": { "element": 6 } },
                       { "id": 4, "from": { "element": 4 }, "to": { "element": 6 } },
                       { "id": 5, "from": { "element": 6 }, "to": { "element": 8 } },
                       { "id": 6, "from": { "element": 5 }, "to": { "element": 9 } } ],
            "outputs": [ { "name": "q", "quantity": "C1.state" }, { "name": "p", "quantity": "I1.state" }, { "name": "j", "quantity": "b3.f" } ],
            "experiments": [ { "name": "run", "stop": 1, "outputInterval": 0.01 } ] })j");
        const Project p = extracted(original, { "a", "s" });
        QCOMPARE(p.submodels.front().ports.size(), std::size_t(2));
        QCOMPARE(p.graph.elementByName(QStringLiteral("E"))->settings.value(QStringLiteral("input1")),
            QStringLiteral("a"));
        QCOMPARE(p.graph.elementByName(QStringLiteral("F"))->settings.value(QStringLiteral("input1")),
            QStringLiteral("s"));
        expectSameModel(original, p, SolverMethod::Exact);
        // The unnamed bond b3 between the junctions, read by an output, keeps being found.
        const Project junctions = extracted(original, { "J", "K", "R1" });
        QCOMPARE(junctions.output(QStringLiteral("j"))->quantity, QStringLiteral("Sub.b3.f"));
        expectSameModel(original, junctions, SolverMethod::Exact);
    }

    // The sensor outside measures the mass inside: its "of" follows it into the instance.
    void sensorOutsideFollows()
    {
        const Project original = example(QStringLiteral("mass-spring-damper.bgproj"));
        const Project p = extracted(original, { "v_mass", "mass", "spring", "damper" });
        QCOMPARE(p.graph.elementByName(QStringLiteral("x"))->settings.value(QStringLiteral("of")),
            QStringLiteral("Sub.mass"));
        expectSameModel(original, p, SolverMethod::Exact);
        // With the sensor inside too, it measures inside.
        expectSameModel(original, extracted(original, { "v_mass", "mass", "spring", "damper", "x" }),
            SolverMethod::Exact);
    }

    // A nonlinear law and a parameter used through another: both globals go in.
    void parametersTransitively()
    {
        const Project original = read(R"j({"formatVersion": 1, "name": "t",
            "parameters": [ { "name": "k", "expression": "0.002*k0", "unit": "kN/m" }, { "name": "k0", "expression": "50", "unit": "N/m" },
                            { "name": "a", "expression": "3" }, { "name": "unused", "expression": "7" } ],
            "elements": [
              { "id": 1, "type": "Sf", "name": "push", "parameters": { "flow": "0.5" } },
              { "id": 2, "type": "0", "name": "node" },
              { "id": 3, "type": "C", "name": "spring", "law": "e = k*q + a*q^3" },
              { "id": 4, "type": "R", "name": "damp", "parameters": { "R": "spring.C*0 + 4" } } ],
            "bonds": [ { "id": 1, "from": { "element": 1 }, "to": { "element": 2 } },
                       { "id": 2, "from": { "element": 2 }, "to": { "element": 3 } },
                       { "id": 3, "from": { "element": 2 }, "to": { "element": 4 } } ],
            "outputs": [ { "name": "x", "quantity": "spring.state" }, { "name": "F", "quantity": "damp.e" } ],
            "experiments": [ { "name": "run", "stop": 2, "outputInterval": 0.01 } ] })j");
        const Project p = extracted(original, { "node", "spring" });
        QStringList names;
        for (const auto& parameter : p.submodels.front().parameters)
            names << parameter.name;
        QCOMPARE(names, (QStringList { "k", "k0", "a" }));
        // The damper outside still reads the spring's parameter, now inside the instance.
        QCOMPARE(p.graph.elementByName(QStringLiteral("damp"))->parameters.value(QStringLiteral("R")),
            QStringLiteral("Sub.spring.C*0 + 4"));
        expectSameModel(original, p, SolverMethod::Rk4);
        expectSameModel(original, withDefaults(p, QStringLiteral("Sub")), SolverMethod::Rk4);
    }

    // A submodel made of a submodel and more: the instance re-exports its port.
    void nested()
    {
        const Project original = example(QStringLiteral("series-rlc.bgproj"));
        const Project inner = extracted(original, { "R1", "L1" }, QStringLiteral("Pair"));
        const Project outer = extracted(inner, { "Pair", "loop", "C1" }, QStringLiteral("Tank"));
        QCOMPARE(outer.submodels.size(), std::size_t(2));
        QCOMPARE(outer.output(QStringLiteral("i"))->quantity, QStringLiteral("Tank.Pair.L1.f"));
        expectSameModel(original, outer, SolverMethod::Exact);
    }

    // An instance moved with its reader: the outer signal it read reaches it through the new
    // input port and the port of its own definition.
    void signalIntoNestedInstance()
    {
        const Project original = read(R"j({"formatVersion": 1, "name": "t",
            "submodels": [ { "name": "Amp", "parameters": [ { "name": "g", "expression": "3" } ],
                "ports": [ { "name": "in", "kind": "input", "element": "in" }, { "name": "out", "kind": "output", "element": "k" } ],
                "elements": [ { "id": 1, "type": "constant", "name": "in" },
                              { "id": 2, "type": "gain", "name": "k", "inputs": [1], "parameters": { "k": "g" } } ], "bonds": [] } ],
            "elements": [
              { "id": 1, "type": "sine", "name": "u", "parameters": { "amplitude": "1", "frequency": "2" } },
              { "id": 2, "type": "submodel", "name": "amp", "inputs": [1], "settings": { "definition": "Amp" } },
              { "id": 3, "type": "MSe", "name": "E", "inputs": [2] },
              { "id": 4, "type": "1", "name": "J" },
              { "id": 5, "type": "R", "name": "R1", "parameters": { "R": "2" } },
              { "id": 6, "type": "I", "name": "I1", "parameters": { "I": "0.1" } } ],
            "bonds": [ { "id": 1, "from": { "element": 3 }, "to": { "element": 4 } },
                       { "id": 2, "from": { "element": 4 }, "to": { "element": 5 } },
                       { "id": 3, "from": { "element": 4 }, "to": { "element": 6 } } ],
            "outputs": [ { "name": "i", "quantity": "I1.f" }, { "name": "drive", "quantity": "amp.k" } ],
            "experiments": [ { "name": "run", "stop": 2, "outputInterval": 0.01 } ] })j");
        const Project p = extracted(original, { "amp", "E", "J" }, QStringLiteral("Drive"));
        const SubmodelDefinition& d = *p.submodel(QStringLiteral("Drive"));
        QVERIFY(d.port(QStringLiteral("u")) && d.port(QStringLiteral("u"))->kind == PortKind::Input);
        QCOMPARE(d.graph.elementByName(QStringLiteral("amp"))->inputs,
            std::vector<ElementId> { d.graph.elementByName(QStringLiteral("u"))->id });
        QCOMPARE(p.output(QStringLiteral("drive"))->quantity, QStringLiteral("Drive.amp.k"));
        expectSameModel(original, p, SolverMethod::Exact);
    }

    // The whole graph: an instance with no ports that simulates as before.
    void wholeGraph()
    {
        const Project original = example(QStringLiteral("series-rlc.bgproj"));
        const Project p = extracted(original, { "u", "Vs", "loop", "R1", "L1", "C1" });
        QCOMPARE(p.graph.elements.size(), std::size_t(1));
        QVERIFY(p.submodels.front().ports.empty());
        expectSameModel(original, p, SolverMethod::Exact);
    }

    // Studies go on as before: a linear analysis whose input moved, an experiment's
    // override of a global, a parameter sweep and Monte Carlo scatter of the globals the
    // submodel now takes through its instance.
    void studiesGoOn()
    {
        Project original = example(QStringLiteral("mass-spring-damper.bgproj"));
        for (Experiment& e : original.experiments)
            e.solver.method = SolverMethod::Exact; // linear: the same numbers whatever the state order
        const Project moved = extracted(original, { "force", "v_mass", "mass", "spring", "damper" });
        QCOMPARE(moved.experiment(QStringLiteral("bode"))
                     ->analysis.value(QStringLiteral("inputs"))
                     .toArray()
                     .first()
                     .toObject()
                     .value(QStringLiteral("name"))
                     .toString(),
            QStringLiteral("Sub.force"));
        for (const char* name : { "bode", "step_stiff", "load_curve", "tolerance" }) {
            Experiment experiment = *original.experiment(QString::fromLatin1(name));
            if (experiment.kind == QLatin1String("monte_carlo")) {
                QJsonObject analysis = experiment.analysis;
                analysis.insert(QStringLiteral("samples"), 20);
                experiment.analysis = analysis;
            }
            auto before = runExperiment(original, experiment);
            auto after = runExperiment(moved,
                experiment.kind == QLatin1String("linear") ? *moved.experiment(experiment.name) : experiment);
            QVERIFY2(before, qPrintable(before.errorText()));
            QVERIFY2(after, qPrintable(QStringLiteral("%1: %2").arg(name, after.errorText())));
            QCOMPARE(after->columns.size(), before->columns.size());
            QVERIFY(!before->columns.empty() && !before->independent.empty());
            for (std::size_t c = 0; c < before->columns.size(); ++c)
                for (std::size_t i = 0; i < before->columns[c].values.size(); ++i)
                    QVERIFY2(test::closeRelative(
                                 after->columns[c].values[i], before->columns[c].values[i], 1e-9, 1e-12),
                        qPrintable(QStringLiteral("%1 %2 row %3").arg(name, before->columns[c].name).arg(i)));
            const QStringList keys = before->metrics.names();
            QCOMPARE(after->metrics.names(), keys);
            for (const QString& key : keys) {
                const double a = *after->metrics.value(key);
                const double b = *before->metrics.value(key);
                QVERIFY2(test::closeRelative(a, b, 1e-9, 1e-12),
                    qPrintable(QStringLiteral("%1 metric %2: %3 vs %4").arg(name, key).arg(a).arg(b)));
            }
        }
    }

    void refusals()
    {
        const Project rlc = example(QStringLiteral("series-rlc.bgproj"));
        QVERIFY(refusal(rlc, {}).contains(QStringLiteral("nothing is selected")));
        QVERIFY(refusal(rlc, idsOf(rlc, { "R1" }), QStringLiteral("2x"))
                    .contains(QStringLiteral("invalid name")));
        const Project once = extracted(rlc, { "R1" }, QStringLiteral("Part"));
        QVERIFY(refusal(once, idsOf(once, { "L1" }), QStringLiteral("Part"))
                    .contains(QStringLiteral(
                        "submodel 'Part': the project has a submodel definition of that name already")));
        QVERIFY(refusal(rlc, { ElementId { 99 } })
                    .contains(QStringLiteral("element 99: is not in the main graph")));

        const Project msd = example(QStringLiteral("mass-spring-damper.bgproj"));
        const QString sensor = refusal(msd, idsOf(msd, { "x" }));
        QVERIFY2(sensor.contains(QStringLiteral(
                     "element 'x': the sensor measures 'mass', which stays outside the selection")),
            qPrintable(sensor));

        // An instance's output read across the border cannot say which output it is.
        const Project source = extracted(rlc, { "u" }, QStringLiteral("Source"));
        const QString reads = refusal(source, idsOf(source, { "Vs", "loop" }));
        QVERIFY2(reads.contains(QStringLiteral(
                     "element 'Vs': it reads the output of instance 'Source' outside the selection")),
            qPrintable(reads));
        const QString read = refusal(source, idsOf(source, { "Source" }), QStringLiteral("Wrap"));
        QVERIFY2(read.contains(QStringLiteral(
                     "element 'Vs': it reads the output of instance 'Source' inside the selection")),
            qPrintable(read));

        Project withPort = rlc;
        withPort.ports.push_back({ QStringLiteral("out"), PortKind::Power, QString(), QStringLiteral("C1"),
            QString(), QString() });
        QVERIFY(refusal(withPort, idsOf(withPort, { "C1" }))
                    .contains(QStringLiteral("element 'C1': the project's port 'out' leads to it")));
    }
};

QTEST_GUILESS_MAIN(TestExtractSubmodel)
#include "test_extract_submodel.moc"
