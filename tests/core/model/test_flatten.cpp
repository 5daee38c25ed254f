// Flattening submodels: a model built from instances equals the same model drawn flat,
// overrides (in the scope they are written in), nesting three deep, renamed ports, signal
// ports, and every error a hierarchy can have.
#include "core/equations/listing.h"
#include "core/experiment/compiled_model.h"
#include "core/experiment/transient.h"
#include "core/io/project_format.h"
#include "core/kinds/run_experiment.h"
#include "core/model/flatten.h"
#include "support/testsupport.h"

#include <QTest>

#include <cmath>

using namespace paynter;

namespace {

// A mass-spring-damper with its mass as the port: the definition the tests reuse.
const char* const kOscillator = R"j(
    { "name": "osc", "description": "mass m on spring k and damper b",
      "parameters": [ { "name": "m", "expression": "1", "unit": "kg" }, { "name": "k", "expression": "100", "unit": "N/m" },
                      { "name": "b", "expression": "2", "unit": "N*s/m" } ],
      "ports": [ { "name": "p", "kind": "power", "domain": "translation", "element": "v" } ],
      "elements": [
        { "id": 1, "type": "1", "name": "v" },
        { "id": 2, "type": "I", "name": "mass", "parameters": { "I": "m" } },
        { "id": 3, "type": "C", "name": "spring", "parameters": { "C": "1/k" } },
        { "id": 4, "type": "R", "name": "damper", "parameters": { "R": "b" } } ],
      "bonds": [ { "id": 1, "from": { "element": 1 }, "to": { "element": 2 } },
                 { "id": 2, "from": { "element": 1 }, "to": { "element": 3 } },
                 { "id": 3, "from": { "element": 1 }, "to": { "element": 4 } } ] })j";

Project read(const QByteArray& json)
{
    auto project = io::readProject(json, QStringLiteral("test.bgproj"));
    if (!project)
        qFatal("%s", qPrintable(project.errorText()));
    return project.value();
}

// A project with the oscillator definition and more definitions, the given main graph and
// parameters.
Project withDefinitions(const QByteArray& parameters, const QByteArray& elements, const QByteArray& bonds,
    const QByteArray& moreDefinitions = {}, const QByteArray& outputs = "[]")
{
    return read(QByteArray(R"j({"formatVersion": 1, "name": "t", "parameters": )j") + parameters
        + R"j(, "elements": )j" + elements + R"j(, "bonds": )j" + bonds + R"j(, "outputs": )j" + outputs
        + R"j(, "submodels": [)j" + kOscillator
        + (moreDefinitions.isEmpty() ? QByteArray() : ", " + moreDefinitions) + "]}");
}

QString flattenError(const Project& project, int maxDepth = 32)
{
    FlattenOptions options;
    options.maxDepth = maxDepth;
    const auto flat = flatten(project, options);
    return flat ? QString() : flat.errorText();
}

FlatModel flat(const Project& project)
{
    auto result = flatten(project, {});
    if (!result)
        qFatal("%s", qPrintable(result.errorText()));
    return result.value();
}

CompiledModel compiled(const Project& project, const QString& model = {})
{
    auto result = CompiledModel::build(project, {}, model);
    if (!result)
        qFatal("%s", qPrintable(result.errorText()));
    return std::move(result.value());
}

ExperimentResult simulate(const Project& project, const QString& model = {}, double stop = 2.0)
{
    Experiment e;
    e.name = QStringLiteral("run");
    e.model = model;
    e.stop = stop;
    e.outputInterval = 0.01;
    e.solver.relTol = 1e-10;
    e.solver.absTol = 1e-12;
    auto result = runTransient(project, e);
    if (!result)
        qFatal("%s", qPrintable(result.errorText()));
    return result.value();
}

double parameterValue(const CompiledModel& model, const QString& name)
{
    const int index = model.system.parameters.indexOf(name);
    if (index < 0)
        qFatal("no parameter %s", qPrintable(name));
    return model.system.parameters.value(index);
}

// Underdamped second-order step response to a unit final value.
double secondOrderStep(double t, double omega0, double zeta)
{
    const double wd = omega0 * std::sqrt(1 - zeta * zeta);
    return 1 - std::exp(-zeta * omega0 * t) * (std::cos(wd * t) + zeta * omega0 / wd * std::sin(wd * t));
}

// Two oscillators under one force, b stiffer: as instances, and drawn flat with the ids
// and names flattening gives (documented in core/model/flatten.h).
const QByteArray kTwoInstances = R"j([
    { "id": 1, "type": "step", "name": "force", "parameters": { "amplitude": "F0" } },
    { "id": 2, "type": "MSe", "name": "F", "inputs": [1] },
    { "id": 3, "type": "0", "name": "j" },
    { "id": 4, "type": "submodel", "name": "a", "settings": { "definition": "osc" } },
    { "id": 5, "type": "submodel", "name": "b", "settings": { "definition": "osc" }, "parameters": { "k": "k_b" } } ])j";
const QByteArray kTwoInstanceBonds = R"j([
    { "id": 1, "from": { "element": 2 }, "to": { "element": 3 } },
    { "id": 2, "from": { "element": 3 }, "to": { "element": 4, "port": "p" } },
    { "id": 3, "from": { "element": 3 }, "to": { "element": 5, "port": "p" } } ])j";

const QByteArray kDrawnFlat = R"j({"formatVersion": 1, "name": "t",
    "parameters": [ { "name": "F0", "expression": "10", "unit": "N" }, { "name": "k_b", "expression": "400", "unit": "N/m" },
      { "name": "a_m", "expression": "1", "unit": "kg" }, { "name": "a_k", "expression": "100", "unit": "N/m" },
      { "name": "a_b", "expression": "2", "unit": "N*s/m" },
      { "name": "b_m", "expression": "1", "unit": "kg" }, { "name": "b_k", "expression": "k_b", "unit": "N/m" },
      { "name": "b_b", "expression": "2", "unit": "N*s/m" } ],
    "elements": [
      { "id": 1, "type": "step", "name": "force", "parameters": { "amplitude": "F0" } },
      { "id": 2, "type": "MSe", "name": "F", "inputs": [1] },
      { "id": 3, "type": "0", "name": "j" },
      { "id": 6, "type": "1", "name": "a_v", "settings": { "domain": "translation" } },
      { "id": 7, "type": "I", "name": "a_mass", "parameters": { "I": "a_m" } },
      { "id": 8, "type": "C", "name": "a_spring", "parameters": { "C": "1/a_k" } },
      { "id": 9, "type": "R", "name": "a_damper", "parameters": { "R": "a_b" } },
      { "id": 10, "type": "1", "name": "b_v", "settings": { "domain": "translation" } },
      { "id": 11, "type": "I", "name": "b_mass", "parameters": { "I": "b_m" } },
      { "id": 12, "type": "C", "name": "b_spring", "parameters": { "C": "1/b_k" } },
      { "id": 13, "type": "R", "name": "b_damper", "parameters": { "R": "b_b" } } ],
    "bonds": [
      { "id": 1, "from": { "element": 2 }, "to": { "element": 3 } },
      { "id": 2, "from": { "element": 3 }, "to": { "element": 6 } },
      { "id": 3, "from": { "element": 3 }, "to": { "element": 10 } },
      { "id": 4, "from": { "element": 6 }, "to": { "element": 7 } },
      { "id": 5, "from": { "element": 6 }, "to": { "element": 8 } },
      { "id": 6, "from": { "element": 6 }, "to": { "element": 9 } },
      { "id": 7, "from": { "element": 10 }, "to": { "element": 11 } },
      { "id": 8, "from": { "element": 10 }, "to": { "element": 12 } },
      { "id": 9, "from": { "element": 10 }, "to": { "element": 13 } } ],
    "outputs": [ { "name": "xa", "quantity": "a_spring.state" }, { "name": "xb", "quantity": "b_spring.state" },
                 { "name": "vb", "quantity": "b_mass.f" } ] })j";

const QByteArray kGlobals
    = R"j([ { "name": "F0", "expression": "10", "unit": "N" }, { "name": "k_b", "expression": "400", "unit": "N/m" } ])j";

} // namespace

class TestFlatten : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void twoInstancesEqualTheModelDrawnFlat()
    {
        const Project hierarchical = withDefinitions(kGlobals, kTwoInstances, kTwoInstanceBonds, {},
            R"j([ { "name": "xa", "quantity": "a.spring.state" }, { "name": "xb", "quantity": "b.spring.state" },
                 { "name": "vb", "quantity": "b.mass.f" } ])j");
        const Project drawn = read(kDrawnFlat);
        const CompiledModel fromInstances = compiled(hierarchical);
        const CompiledModel fromDrawing = compiled(drawn);

        QString listing = equations::listing(fromInstances.system, equations::ListingFormat::Text);
        listing.replace(QStringLiteral("a."), QStringLiteral("a_"))
            .replace(QStringLiteral("b."), QStringLiteral("b_"));
        QCOMPARE(listing, equations::listing(fromDrawing.system, equations::ListingFormat::Text));
        QVERIFY(listing.contains(QStringLiteral("a_spring.e = a_spring.q/a_spring.C")));

        const ExperimentResult a = simulate(hierarchical);
        const ExperimentResult b = simulate(drawn);
        QCOMPARE(a.independent, b.independent);
        QCOMPARE(a.columns.size(), std::size_t(3));
        for (std::size_t c = 0; c < a.columns.size(); ++c)
            QCOMPARE(a.columns[c].values,
                b.columns[c].values); // the same equations in the same order: bit for bit
        // And both are right: each oscillator alone under F0 (the 0-junction gives each the force).
        const double w0a = 10.0, w0b = 20.0;
        for (std::size_t i = 0; i < a.independent.size(); ++i) {
            const double t = a.independent[i];
            QVERIFY(
                std::abs(a.columns[0].values[i] - 0.1 * secondOrderStep(t, w0a, 2.0 / (2 * std::sqrt(100.0))))
                < 1e-7);
            QVERIFY(std::abs(a.columns[1].values[i]
                        - 0.025 * secondOrderStep(t, w0b, 2.0 / (2 * std::sqrt(400.0))))
                < 1e-7);
        }
        // The CSV header can name the SI unit of a column with no display unit.
        QCOMPARE(a.columns[2].siUnit, QStringLiteral("m/s"));
        QCOMPARE(a.columns[0].siUnit, QStringLiteral("m"));
    }

    void namesParametersAndIdsAreHierarchical()
    {
        const FlatModel f = flat(withDefinitions(kGlobals, kTwoInstances, kTwoInstanceBonds));
        const Graph& g = f.project.graph;
        QVERIFY(f.project.submodels.empty());
        QVERIFY(isFlat(g));
        QCOMPARE(g.element(ElementId { 7 })->name, QStringLiteral("a.mass"));
        QCOMPARE(g.element(ElementId { 12 })->name, QStringLiteral("b.spring"));
        QCOMPARE(g.element(ElementId { 6 })->settings.value(QStringLiteral("domain")),
            QStringLiteral("translation"));
        QCOMPARE(g.bond(BondId { 2 })->to.element, ElementId { 6 }); // the port bond now ends at a.v
        QStringList names;
        for (const auto& p : f.project.parameters)
            names << p.name;
        QCOMPARE(names.join(QLatin1Char(',')), QStringLiteral("F0,k_b,a.m,a.k,a.b,b.m,b.k,b.b"));
        QCOMPARE(f.instances.size(), std::size_t(2));
        QCOMPARE(f.instances[1].path, QStringLiteral("b"));
        QCOMPARE(f.instances[1].source, QStringLiteral("local"));
        // A flat project flattens to itself.
        const Project drawn = read(kDrawnFlat);
        QVERIFY(flat(drawn).project.graph == drawn.graph);
    }

    void overridesReplaceDefaultsAndInnerElementParameters()
    {
        const Project p = withDefinitions(kGlobals, R"j([
            { "id": 1, "type": "Se", "name": "F", "parameters": { "effort": "F0" } },
            { "id": 2, "type": "submodel", "name": "a", "settings": { "definition": "osc" },
              "parameters": { "m": "2*k_b/400", "spring.C": "1/(k + 100)", "damper.R": "4" } } ])j",
            R"j([ { "id": 1, "from": { "element": 1 }, "to": { "element": 2, "port": "p" } } ])j");
        const CompiledModel model = compiled(p);
        QCOMPARE(parameterValue(model, QStringLiteral("a.m")), 2.0);
        QCOMPARE(parameterValue(model, QStringLiteral("a.k")), 100.0);
        QCOMPARE(parameterValue(model, QStringLiteral("a.spring.C")), 1.0 / 200.0); // k read inside: a.k
        QCOMPARE(parameterValue(model, QStringLiteral("a.damper.R")), 4.0);
        // --set reaches them by their hierarchical names.
        auto set = CompiledModel::build(p, { { QStringLiteral("a.k"), QStringLiteral("300") } });
        QVERIFY2(set, qPrintable(set.errorText()));
        QCOMPARE(parameterValue(set.value(), QStringLiteral("a.spring.C")), 1.0 / 400.0);
    }

    void overridesAreReadWhereTheyAreWritten()
    {
        // "pair" has its own m; the override k = m*100 on its inner oscillator means pair's m,
        // not the oscillator's own m that hides it inside.
        const QByteArray pair = R"j(
            { "name": "pair", "parameters": [ { "name": "m", "expression": "3", "unit": "kg" } ],
              "ports": [ { "name": "p", "domain": "translation", "element": "o", "port": "p" } ],
              "elements": [ { "id": 1, "type": "submodel", "name": "o", "settings": { "definition": "osc" },
                              "parameters": { "k": "m*100/kg_per_unit" } } ],
              "bonds": [] })j";
        const Project p
            = withDefinitions(R"j([ { "name": "kg_per_unit", "expression": "1", "unit": "kg*m/N" } ])j", R"j([
            { "id": 1, "type": "Se", "name": "F", "parameters": { "effort": "1" } },
            { "id": 2, "type": "submodel", "name": "top", "settings": { "definition": "pair" } } ])j",
                R"j([ { "id": 1, "from": { "element": 1 }, "to": { "element": 2, "port": "p" } } ])j", pair);
        const FlatModel f = flat(p);
        const auto k = std::find_if(f.project.parameters.begin(), f.project.parameters.end(),
            [](const auto& e) { return e.name == QLatin1String("top.o.k"); });
        QCOMPARE(k->expression, QStringLiteral("top.m*100/kg_per_unit"));
        const CompiledModel model = compiled(p);
        QCOMPARE(parameterValue(model, QStringLiteral("top.o.k")), 300.0);
        QCOMPARE(parameterValue(model, QStringLiteral("top.o.m")), 1.0);

        // At the top, a global hidden by the instance's own name cannot be meant.
        const Project hidden
            = withDefinitions(R"j([ { "name": "m", "expression": "5", "unit": "kg" } ])j", R"j([
            { "id": 1, "type": "Se", "name": "F", "parameters": { "effort": "1" } },
            { "id": 2, "type": "submodel", "name": "a", "settings": { "definition": "osc" }, "parameters": { "k": "m*100" } } ])j",
                R"j([ { "id": 1, "from": { "element": 1 }, "to": { "element": 2, "port": "p" } } ])j");
        QCOMPARE(flattenError(hidden),
            QStringLiteral("parameter 'a.k': the override 'm*100' uses 'm', meaning 'm' where it is written, "
                           "but inside the "
                           "instance that name is hidden by another entry; rename one of them"));
    }

    void nestsThreeDeepWithRenamedPorts()
    {
        // level3 = osc; level2 re-exports its port p as "drive"; level1 re-exports "drive" as
        // "input". Overrides at each level; the outermost wins.
        const QByteArray levels = R"j(
            { "name": "level2", "parameters": [ { "name": "k2", "expression": "200", "unit": "N/m" } ],
              "ports": [ { "name": "drive", "domain": "translation", "element": "inner", "port": "p" } ],
              "elements": [ { "id": 1, "type": "submodel", "name": "inner", "settings": { "definition": "osc" },
                              "parameters": { "k": "k2", "m": "4" } } ], "bonds": [] },
            { "name": "level1",
              "ports": [ { "name": "input", "element": "mid", "port": "drive" } ],
              "elements": [ { "id": 1, "type": "submodel", "name": "mid", "settings": { "definition": "level2" },
                              "parameters": { "inner.m": "1" } } ], "bonds": [] })j";
        const Project p = withDefinitions(kGlobals, R"j([
            { "id": 1, "type": "step", "name": "force", "parameters": { "amplitude": "F0" } },
            { "id": 2, "type": "MSe", "name": "F", "inputs": [1] },
            { "id": 3, "type": "submodel", "name": "outer", "settings": { "definition": "level1" }, "parameters": { "mid.k2": "400" } } ])j",
            R"j([ { "id": 1, "from": { "element": 2 }, "to": { "element": 3, "port": "input" } } ])j", levels,
            R"j([ { "name": "x", "quantity": "outer.mid.inner.spring.state", "unit": "mm" } ])j");
        const FlatModel f = flat(p);
        QStringList paths;
        for (const auto& i : f.instances)
            paths << QStringLiteral("%1:%2").arg(i.path).arg(i.depth);
        QCOMPARE(paths.join(QLatin1Char(' ')), QStringLiteral("outer:1 outer.mid:2 outer.mid.inner:3"));
        QVERIFY(f.project.graph.elementByName(QStringLiteral("outer.mid.inner.mass")));
        const CompiledModel model = compiled(p);
        QCOMPARE(parameterValue(model, QStringLiteral("outer.mid.inner.k")), 400.0);
        QCOMPARE(parameterValue(model, QStringLiteral("outer.mid.inner.m")), 1.0);
        // The step response of m = 1 kg, k = 400 N/m, b = 2 N*s/m under 10 N.
        const ExperimentResult r = simulate(p);
        const double zeta = 2.0 / (2 * std::sqrt(400.0));
        for (std::size_t i = 0; i < r.independent.size(); ++i)
            QVERIFY(std::abs(r.columns[0].values[i] - 25.0 * secondOrderStep(r.independent[i], 20.0, zeta))
                < 1e-5);

        // The old name of a renamed port is not a port of the outer definition.
        Project wrong = p;
        wrong.graph.bonds.begin()->second.to.port = QStringLiteral("drive");
        QCOMPARE(flattenError(wrong),
            QStringLiteral("element 'outer': submodel 'level1' has no power port 'drive' (a bond of 'outer' "
                           "attaches there; its power ports: input)"));
    }

    void signalPortsFeedAndReadInstances()
    {
        // "driven" turns its input u (newtons) into a force on its oscillator and offers the
        // displacement as output x; a gain reads it.
        const QByteArray driven = R"j(
            { "name": "driven", "parameters": [],
              "ports": [ { "name": "u", "kind": "input", "element": "u" }, { "name": "x", "kind": "output", "element": "x" }, { "name": "v", "kind": "output", "element": "o", "port": "p_out" } ],
              "elements": [
                { "id": 1, "type": "constant", "name": "u", "parameters": { "value": "3" } },
                { "id": 2, "type": "MSe", "name": "F", "inputs": [1] },
                { "id": 3, "type": "submodel", "name": "o", "settings": { "definition": "osc" } },
                { "id": 4, "type": "sensor", "name": "x", "settings": { "of": "o.spring", "quantity": "state" } } ],
              "bonds": [ { "id": 1, "from": { "element": 2 }, "to": { "element": 3, "port": "p" } } ] })j";
        const QByteArray drivenWithoutV = QByteArray(driven).replace(
            R"j(, { "name": "v", "kind": "output", "element": "o", "port": "p_out" })j", "");
        const Project p = withDefinitions(kGlobals, R"j([
            { "id": 1, "type": "constant", "name": "force", "parameters": { "value": "F0" } },
            { "id": 2, "type": "submodel", "name": "d", "settings": { "definition": "driven" }, "inputs": [1] },
            { "id": 3, "type": "gain", "name": "twice", "parameters": { "k": "2" }, "inputs": [2] },
            { "id": 4, "type": "submodel", "name": "idle", "settings": { "definition": "driven" } },
            { "id": 5, "type": "gain", "name": "idle_x", "parameters": { "k": "1" }, "inputs": [4] } ])j",
            "[]", drivenWithoutV,
            R"j([ { "name": "twice", "quantity": "twice" }, { "name": "idle", "quantity": "idle_x" } ])j");
        const FlatModel f = flat(p);
        QVERIFY(!f.project.graph.elementByName(QStringLiteral("d.u"))); // replaced by the outer signal
        QVERIFY(f.project.graph.elementByName(QStringLiteral("idle.u"))); // unconnected: its default stays
        const ExperimentResult r = simulate(p, {}, 20.0);
        // Static deflection at the end: d under F0 = 10 N, idle under its default 3 N.
        QVERIFY(std::abs(r.columns[0].values.back() - 2 * 10.0 / 100.0) < 1e-6);
        QVERIFY(std::abs(r.columns[1].values.back() - 3.0 / 100.0) < 1e-6);

        // An output port must lead to a signal block or an instance's output.
        const Project badOutput = withDefinitions(kGlobals, R"j([
            { "id": 2, "type": "submodel", "name": "d", "settings": { "definition": "driven" } } ])j",
            "[]", driven);
        QCOMPARE(flattenError(badOutput),
            QStringLiteral("element 'd': port 'v' of submodel 'driven' leads to output 'p_out' of instance "
                           "'d.o', which has none of "
                           "that name (it has: none)"));
    }

    void readersOfSeveralOutputsNameOne()
    {
        const QByteArray twoOutputs = R"j(
            { "name": "two", "ports": [ { "name": "a", "kind": "output", "element": "ca" }, { "name": "b", "kind": "output", "element": "cb" } ],
              "elements": [ { "id": 1, "type": "constant", "name": "ca", "parameters": { "value": "1" } },
                            { "id": 2, "type": "constant", "name": "cb", "parameters": { "value": "2" } } ], "bonds": [] })j";
        const auto project = [&](const char* settings) {
            return withDefinitions("[]",
                QByteArray(R"j([
                { "id": 1, "type": "submodel", "name": "s", "settings": { "definition": "two" } },
                { "id": 2, "type": "gain", "name": "g", "inputs": [1], "settings": )j")
                    + settings + R"j( } ])j",
                "[]", twoOutputs);
        };
        QCOMPARE(flattenError(project("{}")),
            QStringLiteral("element 'g': signal input 1 comes from submodel instance 's', which has the "
                           "outputs a, b; name the "
                           "output with the setting 'input1'"));
        QCOMPARE(flattenError(project(R"j({ "input1": "c" })j")),
            QStringLiteral(
                "element 'g': setting 'input1': submodel instance 's' has no output 'c' (it has: a, b)"));
        const FlatModel f = flat(project(R"j({ "input1": "b" })j"));
        const Element* g = f.project.graph.elementByName(QStringLiteral("g"));
        QCOMPARE(f.project.graph.element(g->inputs.front())->name, QStringLiteral("s.cb"));
        QVERIFY(!g->settings.contains(QStringLiteral("input1")));
    }

    void modelsOfTheProjectAreSimulatedByName()
    {
        // The main graph is empty; the experiment names a definition that holds the assembly.
        const QByteArray assembly = R"j(
            { "name": "assembly", "parameters": [ { "name": "F0", "expression": "20", "unit": "N" } ],
              "elements": [
                { "id": 1, "type": "Se", "name": "F", "parameters": { "effort": "F0" } },
                { "id": 2, "type": "submodel", "name": "a", "settings": { "definition": "osc" } } ],
              "bonds": [ { "id": 1, "from": { "element": 1 }, "to": { "element": 2, "port": "p" } } ] })j";
        Project p = withDefinitions(
            kGlobals, "[]", "[]", assembly, R"j([ { "name": "x", "quantity": "a.spring.state" } ])j");
        const CompiledModel model = compiled(p, QStringLiteral("assembly"));
        QCOMPARE(parameterValue(model, QStringLiteral("F0")), 20.0); // the model's own F0 replaces the global
        QCOMPARE(parameterValue(model, QStringLiteral("k_b")), 400.0);
        Experiment e;
        e.name = QStringLiteral("static");
        e.model = QStringLiteral("assembly");
        e.stop = 30;
        e.outputInterval = 0.1;
        p.experiments.push_back(e);
        auto r = runExperiment(p, e);
        QVERIFY2(r, qPrintable(r.errorText()));
        QVERIFY(std::abs(r->columns[0].values.back() - 0.2) < 1e-6);
        QCOMPARE(flattenError([&] {
            Project q = p;
            q.experiments.clear();
            return q;
        }()),
            QString());
        FlattenOptions missing;
        missing.model = QStringLiteral("nothing");
        QCOMPARE(flatten(p, missing).errorText(),
            QStringLiteral("model 'nothing': the project has no submodel definition of that name (it has: "
                           "osc, assembly)"));
    }

    void aComponentRunOnItsOwnKeepsItsPortDomains()
    {
        // Untyped parameters imply nothing; the port says the mass moves in rotation.
        const Project component = read(R"j({"formatVersion": 1,
            "ports": [ { "name": "p", "domain": "rotation", "element": "v" } ],
            "elements": [ { "id": 1, "type": "1", "name": "v" }, { "id": 2, "type": "I", "name": "mass" } ],
            "bonds": [ { "id": 1, "from": { "element": 1 }, "to": { "element": 2 } } ] })j");
        const CompiledModel model = compiled(component);
        QCOMPARE(model.dimensions.quantity(QStringLiteral("mass.f"))->unit, QStringLiteral("rad/s"));
        QCOMPARE(
            model.flat.graph.elementByName(QStringLiteral("v"))->settings.value(QStringLiteral("domain")),
            QStringLiteral("rotation"));
    }

    void recursiveAndTooDeepDefinitionsAreRefused()
    {
        const QByteArray selfish = R"j(
            { "name": "self", "elements": [ { "id": 1, "type": "submodel", "name": "again", "settings": { "definition": "self" } } ], "bonds": [] })j";
        QCOMPARE(
            flattenError(withDefinitions("[]",
                R"j([ { "id": 1, "type": "submodel", "name": "s", "settings": { "definition": "self" } } ])j",
                "[]", selfish)),
            QStringLiteral("element 's.again': recursive submodel definition: self -> self"));
        const QByteArray pingPong = R"j(
            { "name": "ping", "elements": [ { "id": 1, "type": "submodel", "name": "x", "settings": { "definition": "pong" } } ], "bonds": [] },
            { "name": "pong", "elements": [ { "id": 1, "type": "submodel", "name": "y", "settings": { "definition": "ping" } } ], "bonds": [] })j";
        QCOMPARE(
            flattenError(withDefinitions("[]",
                R"j([ { "id": 1, "type": "submodel", "name": "s", "settings": { "definition": "ping" } } ])j",
                "[]", pingPong)),
            QStringLiteral("element 's.x.y': recursive submodel definition: ping -> pong -> ping"));
        // A model that is simulated by name may not contain itself either.
        FlattenOptions asModel;
        asModel.model = QStringLiteral("self");
        QCOMPARE(flatten(withDefinitions("[]", "[]", "[]", selfish), asModel).errorText(),
            QStringLiteral("element 'again': recursive submodel definition: self -> self"));

        const QByteArray chain = R"j(
            { "name": "c1", "elements": [ { "id": 1, "type": "submodel", "name": "n", "settings": { "definition": "c2" } } ], "bonds": [] },
            { "name": "c2", "elements": [ { "id": 1, "type": "submodel", "name": "n", "settings": { "definition": "osc" } } ], "bonds": [] })j";
        const Project deep = withDefinitions("[]",
            R"j([ { "id": 1, "type": "submodel", "name": "top", "settings": { "definition": "c1" } } ])j",
            "[]", chain);
        QCOMPARE(flattenError(deep, 3), QString());
        QCOMPARE(
            flattenError(deep, 2), QStringLiteral("element 'top.n.n': submodels nest deeper than 2 levels"));
    }

    void exponentialHierarchiesAreRefusedNotBuilt()
    {
        // Seven levels of ten instances each would be ten million oscillators; the limit (a
        // million elements by default, a thousand here) stops it early.
        QByteArray definitions;
        for (int level = 1; level <= 7; ++level) {
            QByteArray elements;
            for (int i = 1; i <= 10; ++i)
                elements += (i > 1 ? ", " : "")
                    + QStringLiteral(
                        R"j({ "id": %1, "type": "submodel", "name": "n%1", "settings": { "definition": "%2" } })j")
                          .arg(i)
                          .arg(level == 7 ? QStringLiteral("osc") : QStringLiteral("f%1").arg(level + 1))
                          .toUtf8();
            definitions += (level > 1 ? ", " : "")
                + QStringLiteral(R"j({ "name": "f%1", "elements": [ )j").arg(level).toUtf8() + elements
                + R"j( ], "bonds": [] })j";
        }
        const Project p = withDefinitions("[]",
            R"j([ { "id": 1, "type": "submodel", "name": "top", "settings": { "definition": "f1" } } ])j",
            "[]", definitions);
        FlattenOptions options;
        options.maxElements = 1000;
        const auto flat = flatten(p, options);
        QVERIFY(!flat);
        QVERIFY2(flat.errorText().endsWith(QStringLiteral("flattening would make more than 1000 elements")),
            qPrintable(flat.errorText()));
    }

    void instanceErrorsNameTheInstance()
    {
        const auto instance
            = [&](const char* settings, const char* parameters = "{}", const QByteArray& more = {}) {
                  return withDefinitions("[]",
                      QByteArray(R"j([ { "id": 1, "type": "submodel", "name": "s", "settings": )j") + settings
                          + R"j(, "parameters": )j" + parameters + " } ]",
                      "[]", more);
              };
        QCOMPARE(flattenError(instance("{}")),
            QStringLiteral("element 's': a submodel instance needs the setting 'definition' (a submodel of "
                           "this file) or "
                           "'library' (a library component)"));
        QCOMPARE(flattenError(instance(R"j({ "definition": "osc", "library": "x" })j")),
            QStringLiteral("element 's': give either the setting 'definition' or 'library', not both"));
        QCOMPARE(flattenError(instance(R"j({ "definition": "nope" })j")),
            QStringLiteral("element 's': no submodel definition 'nope' in the project (it has: osc)"));
        QCOMPARE(flattenError(instance(R"j({ "library": "nope" })j")),
            QStringLiteral("element 's': library component 'nope': no library is available here"));
        QCOMPARE(flattenError(instance(R"j({ "definition": "osc" })j", R"j({ "q": "1" })j")),
            QStringLiteral("element 's': cannot override 'q': submodel 'osc' has no such parameter (its "
                           "parameters: m, k, b; an "
                           "inner element's parameter is set as 'element.parameter')"));
        QCOMPARE(flattenError(instance(R"j({ "definition": "osc" })j", R"j({ "mass.R": "1" })j")),
            QStringLiteral("element 's': cannot override 'mass.R': submodel 'osc' has no such parameter (its "
                           "parameters: m, k, b; "
                           "an inner element's parameter is set as 'element.parameter')"));

        const QByteArray bondedPort = R"j(
            { "name": "bonded", "ports": [ { "name": "p", "element": "mass" } ],
              "elements": [ { "id": 1, "type": "1", "name": "v" }, { "id": 2, "type": "I", "name": "mass" } ],
              "bonds": [ { "id": 1, "from": { "element": 1 }, "to": { "element": 2 } } ] })j";
        QCOMPARE(flattenError(instance(R"j({ "definition": "bonded" })j", "{}", bondedPort)),
            QStringLiteral("element 's': port 'p' of submodel 'bonded' leads to 'mass' port p, which already "
                           "has a bond inside the "
                           "submodel; lead the port to a junction instead"));
        const QByteArray badInput = R"j(
            { "name": "badin", "ports": [ { "name": "u", "kind": "input", "element": "g" } ],
              "elements": [ { "id": 1, "type": "sine", "name": "g" } ], "bonds": [] })j";
        QCOMPARE(flattenError(instance(R"j({ "definition": "badin" })j", "{}", badInput)),
            QStringLiteral("element 's': port 'u' of submodel 'badin' is an input, so it must lead to a "
                           "constant block (its value "
                           "is the default), not 'g'"));
        const QByteArray conflicting = R"j(
            { "name": "rot", "ports": [ { "name": "p", "domain": "translation", "element": "v" } ],
              "elements": [ { "id": 1, "type": "1", "name": "v", "settings": { "domain": "rotation" } } ], "bonds": [] })j";
        QCOMPARE(flattenError(instance(R"j({ "definition": "rot" })j", "{}", conflicting)),
            QStringLiteral("element 's': port 'p' of submodel 'rot' has domain 'translation', but element "
                           "'s.v' it leads to states 'rotation'"));

        const Project tooManyInputs = withDefinitions("[]", R"j([
            { "id": 1, "type": "constant", "name": "c" },
            { "id": 2, "type": "submodel", "name": "s", "settings": { "definition": "osc" }, "inputs": [1] } ])j",
            "[]");
        QCOMPARE(flattenError(tooManyInputs),
            QStringLiteral("element 's': has 1 signal inputs but submodel 'osc' has 0 input ports"));
    }

    void unnamedBondsBetweenJunctionsGetHierarchicalNames()
    {
        const QByteArray chain = R"j(
            { "name": "chain", "ports": [ { "name": "p", "element": "j1" } ],
              "elements": [ { "id": 1, "type": "0", "name": "j1" }, { "id": 2, "type": "1", "name": "j2" },
                            { "id": 3, "type": "C", "name": "c" }, { "id": 4, "type": "sensor", "name": "s",
                              "settings": { "of": "b2", "quantity": "flow" } } ],
              "bonds": [ { "id": 1, "from": { "element": 1 }, "to": { "element": 2 } },
                         { "id": 2, "from": { "element": 2 }, "to": { "element": 3 } } ] })j";
        const Project p = withDefinitions("[]",
            R"j([ { "id": 1, "type": "Sf", "name": "S", "parameters": { "flow": "1" } },
            { "id": 2, "type": "submodel", "name": "x", "settings": { "definition": "chain" } } ])j",
            R"j([ { "id": 1, "from": { "element": 1 }, "to": { "element": 2, "port": "p" } } ])j", chain);
        const FlatModel f = flat(p);
        QVERIFY(f.project.graph.bondByName(QStringLiteral("x.b1"))); // junction to junction
        QVERIFY(f.project.graph.bondByName(QStringLiteral("x.b2"))); // a sensor names it
        QCOMPARE(f.project.graph.elementByName(QStringLiteral("x.s"))->settings.value(QStringLiteral("of")),
            QStringLiteral("x.b2"));
        const CompiledModel model = compiled(p);
        QVERIFY(model.system.findVariable(QStringLiteral("x.b1.e")) >= 0);
        QVERIFY(model.system.findVariable(QStringLiteral("x.c.e")) >= 0);
    }
};

QTEST_GUILESS_MAIN(TestFlatten)
#include "test_flatten.moc"
