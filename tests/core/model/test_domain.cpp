// Domains and dimensional analysis of whole models: how domains are stated and inferred,
// and every class of dimension error, each with a deliberately wrong model.
#include "core/experiment/compiled_model.h"
#include "core/experiment/transient.h"
#include "core/io/project_format.h"
#include "core/kinds/run_experiment.h"
#include "core/model/domain.h"
#include "support/testsupport.h"

#include <QTest>

using namespace paynter;

namespace {

Project read(const QByteArray& json)
{
    auto project = io::readProject(json, QStringLiteral("test.bgproj"));
    if (!project)
        qFatal("%s", qPrintable(project.errorText()));
    return project.value();
}

// A mass-spring-damper pushed by a force source: parameters, C's expression, extra settings
// on the junction and outputs can be varied.
Project oscillator(const QByteArray& parameters, const char* compliance = "1/k",
    const char* junctionSettings = "{}", const QByteArray& outputs = "[]", const char* law = "")
{
    return read(QByteArray(R"j({"formatVersion": 1, "parameters": )j") + parameters + R"j(,
        "elements": [
          { "id": 1, "type": "Se", "name": "F", "parameters": { "effort": "F0" } },
          { "id": 2, "type": "1", "name": "v", "settings": )j"
        + junctionSettings + R"j( },
          { "id": 3, "type": "I", "name": "mass", "parameters": { "I": "m" } },
          { "id": 4, "type": "C", "name": "C1", "parameters": { "C": ")j"
        + compliance + R"j(" }, "law": ")j" + law + R"j(" },
          { "id": 5, "type": "R", "name": "damper", "parameters": { "R": "b" } } ],
        "bonds": [ { "id": 1, "from": { "element": 1 }, "to": { "element": 2 } },
                   { "id": 2, "from": { "element": 2 }, "to": { "element": 3 } },
                   { "id": 3, "from": { "element": 2 }, "to": { "element": 4 } },
                   { "id": 4, "from": { "element": 2 }, "to": { "element": 5 } } ],
        "outputs": )j"
        + outputs + "}");
}

const QByteArray kTyped
    = R"j([ { "name": "F0", "expression": "10", "unit": "N" }, { "name": "m", "expression": "1", "unit": "kg" },
    { "name": "k", "expression": "100", "unit": "N/m" }, { "name": "b", "expression": "2", "unit": "N*s/m" },
    { "name": "a", "expression": "1e4", "unit": "N/m^3" } ])j";
const QByteArray kUntyped = R"j([ { "name": "F0", "expression": "10" }, { "name": "m", "expression": "1" },
    { "name": "k", "expression": "100" }, { "name": "b", "expression": "2" } ])j";

CompiledModel compiled(const Project& project)
{
    auto model = CompiledModel::build(project);
    if (!model)
        qFatal("%s", qPrintable(model.errorText()));
    return std::move(model.value());
}

QString problems(const Project& project)
{
    return compiled(project).dimensions.problems.toString();
}

// A project whose parameters are the given list and whose graph uses none of them.
QString parameterProblems(const QByteArray& parameters)
{
    return problems(read(QByteArray(R"j({"formatVersion": 1, "parameters": )j") + parameters + "}"));
}

// Two elements joined by a transformer or gyrator, each side with a stated domain.
QString twoPortProblem(const char* type, const char* modulusName, const char* modulus, const char* domain1,
    const char* domain2, const QByteArray& parameters)
{
    return problems(read(QByteArray(R"j({"formatVersion": 1, "parameters": )j") + parameters + R"j(,
        "elements": [
          { "id": 1, "type": "Se", "name": "S", "settings": { "domain": ")j"
        + domain1 + R"j(" } },
          { "id": 2, "type": ")j"
        + type + R"j(", "name": "T1", "parameters": { ")j" + modulusName + R"j(": ")j" + modulus + R"j(" } },
          { "id": 3, "type": "R", "name": "load", "settings": { "domain": ")j"
        + domain2 + R"j(" } } ],
        "bonds": [ { "id": 1, "from": { "element": 1 }, "to": { "element": 2, "port": "p1" } },
                   { "id": 2, "from": { "element": 2, "port": "p2" }, "to": { "element": 3 } } ] })j"));
}

} // namespace

class TestDomain : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void statedDomainsSpreadThroughJunctions()
    {
        const CompiledModel model = compiled(oscillator(kUntyped, "1/k", R"j({ "domain": "rotation" })j"));
        for (const auto& [id, domain] : model.dimensions.domains.bonds)
            QCOMPARE(domain, std::optional<Domain>(Domain::Rotation));
        QVERIFY(model.dimensions.notes.empty());
        QCOMPARE(model.dimensions.quantity(QStringLiteral("mass.f"))->unit, QStringLiteral("rad/s"));
        QCOMPARE(model.dimensions.quantity(QStringLiteral("C1.state"))->unit, QStringLiteral("rad"));
        QCOMPARE(model.dimensions.quantity(QStringLiteral("b2.e"))->unit, QStringLiteral("N*m"));
        // Untyped constants fit anything: nothing to report.
        QCOMPARE(problems(oscillator(kUntyped, "1/k", R"j({ "domain": "rotation" })j")), QString());
    }

    void unitsImplyTheDomainWhereNoneIsStated()
    {
        const CompiledModel model = compiled(oscillator(kTyped));
        QCOMPARE(model.dimensions.domains.of(BondId { 1 }), std::optional<Domain>(Domain::Translation));
        QCOMPARE(model.dimensions.problems.toString(), QString());
        QCOMPARE(model.dimensions.quantity(QStringLiteral("C1.state"))->unit, QStringLiteral("m"));
        // Element parameters take their dimensions: 1/k is a compliance, the bare 0 of q0 a length.
        const auto& table = model.system.parameters;
        QCOMPARE(model.dimensions.parameters[static_cast<std::size_t>(table.indexOf(QStringLiteral("C1.C")))],
            std::optional<units::Dimension>(units::dim::length / units::dim::force));
        QCOMPARE(
            model.dimensions.parameters[static_cast<std::size_t>(table.indexOf(QStringLiteral("C1.q0")))],
            std::optional<units::Dimension>(units::dim::length));
    }

    void unresolvedDomainsAreNotedAndNotChecked()
    {
        const CompiledModel model = compiled(oscillator(kUntyped, "k"));
        QCOMPARE(model.dimensions.problems.toString(), QString());
        QCOMPARE(model.dimensions.notes.toString(),
            QStringLiteral(
                "element 'F': warning: the domain of the bonds joining F, v, mass, C1, ... is neither stated "
                "nor implied "
                "by units; treated as generic and not checked (state it with the setting 'domain')"));
        QVERIFY(!model.dimensions.quantity(QStringLiteral("mass.f")));
    }

    void elementParameterOfTheWrongDimension()
    {
        QCOMPARE(problems(oscillator(kTyped, "k")),
            QStringLiteral(
                "element 'C1': parameter C: expected m/N (translation), got N/m (expression 'k')"));
        QCOMPARE(problems(oscillator(kUntyped, "k*F0/F0*mass.I/mass.I", R"j({ "domain": "electrical" })j")),
            QString());
        // In an electrical domain a kg is not an inductance.
        QCOMPARE(
            problems(oscillator(
                R"j([ { "name": "F0", "expression": "10", "unit": "V" }, { "name": "m", "expression": "1", "unit": "kg" },
                                      { "name": "k", "expression": "1", "unit": "1/F" }, { "name": "b", "expression": "2", "unit": "Ohm" } ])j",
                "1/k", R"j({ "domain": "electrical" })j")),
            QStringLiteral("element 'mass': parameter I: expected H (electrical), got kg (expression 'm')"));
    }

    void declaredUnitAgainstTheFormula()
    {
        // The example of the issue: the arm stiffness summed as compliances.
        const QByteArray bridge = R"j({"formatVersion": 1, "submodels": [
            { "name": "bridge", "parameters": [ { "name": "k_lh", "expression": "1", "unit": "N/um" },
                { "name": "k_ll", "expression": "2", "unit": "N/um" }, { "name": "k_lb", "expression": "2/k_lh + 1/k_ll", "unit": "N/m" } ],
              "elements": [], "bonds": [] } ],
            "elements": [ { "id": 1, "type": "submodel", "name": "bridge1", "settings": { "definition": "bridge" } } ] })j";
        QCOMPARE(problems(read(bridge)),
            QStringLiteral("parameter 'bridge1.k_lb': expected N/m, got m/N (expression '2/k_lh + 1/k_ll')"));
        QCOMPARE(
            parameterProblems(
                R"j([ { "name": "l_h", "expression": "4", "unit": "mm" }, { "name": "l", "expression": "l_h*2", "unit": "mm" } ])j"),
            QStringLiteral("parameter 'l': the unit 'mm' would scale the formula's SI value by 0.001 "
                           "(expression 'l_h*2'); formulas "
                           "give SI values, so write the unit as 'm' or leave it empty"));
        QCOMPARE(
            parameterProblems(
                R"j([ { "name": "E", "expression": "45", "unit": "GPa" }, { "name": "d", "expression": "8", "unit": "mm" },
                                       { "name": "t", "expression": "0.8", "unit": "mm" }, { "name": "l", "expression": "4", "unit": "mm" },
                                       { "name": "k", "expression": "E*d*t^3/(12*l)", "unit": "N*m/rad" },
                                       { "name": "theta", "expression": "atan(t/l)", "unit": "rad" },
                                       { "name": "ratio", "expression": "t/l", "unit": "1" } ])j"),
            QString());
        QCOMPARE(
            parameterProblems(
                R"j([ { "name": "t", "expression": "1", "unit": "s" }, { "name": "ratio", "expression": "t", "unit": "1" } ])j"),
            QStringLiteral("parameter 'ratio': expected 1, got s (expression 't')"));
    }

    void inconsistentFormulas()
    {
        const QByteArray base
            = R"j({ "name": "l", "expression": "1", "unit": "m" }, { "name": "t", "expression": "1", "unit": "s" })j";
        const auto with
            = [&](const char* entry) { return parameterProblems("[ " + base + ", " + entry + " ]"); };
        QCOMPARE(with(R"j({ "name": "x", "expression": "l + t" })j"),
            QStringLiteral("parameter 'x': '+' mixes m and s in 'l + t'"));
        QCOMPARE(with(R"j({ "name": "x", "expression": "sin(l)" })j"),
            QStringLiteral("parameter 'x': sin() needs a dimensionless argument, got m in 'l'"));
        QCOMPARE(with(R"j({ "name": "x", "expression": "sqrt(l)" })j"),
            QStringLiteral("parameter 'x': sqrt() of m leaves a fractional exponent in 'sqrt(l)'"));
        QCOMPARE(with(R"j({ "name": "x", "expression": "l^t" })j"),
            QStringLiteral(
                "parameter 'x': the exponent of '^' needs a dimensionless argument, got s in 't'"));
        QCOMPARE(with(R"j({ "name": "x", "expression": "if(l > t, 1, 2)" })j"),
            QStringLiteral("parameter 'x': '>' mixes m and s in 'l > t'"));
    }

    void transformerAndGyratorModuli()
    {
        // The paper's as-printed hinge transformer turns a force into a torque with the
        // dimensionless 1/cos(theta): e1 = n*e2 needs N/(N*m).
        const QByteArray angle
            = R"j([ { "name": "theta", "expression": "0.09", "unit": "rad" }, { "name": "L", "expression": "24", "unit": "mm" } ])j";
        QCOMPARE(twoPortProblem("TF", "n", "1/cos(theta)", "translation", "rotation", angle),
            QStringLiteral("element 'T1': parameter n: expected N/(N*m) = 1/m (p1 translation, p2 rotation), "
                           "got 1 (expression '1/cos(theta)')"));
        QCOMPARE(twoPortProblem("TF", "n", "1/(L*cos(theta))", "translation", "rotation", angle), QString());
        // The PZT transducer: T in N/V from the stack voltage to its force is e1 = (1/T)*e2.
        const QByteArray pzt = R"j([ { "name": "T", "expression": "19.167", "unit": "N/V" } ])j";
        QCOMPARE(twoPortProblem("TF", "n", "1/T", "electrical", "translation", pzt), QString());
        QCOMPARE(twoPortProblem("TF", "n", "T", "electrical", "translation", pzt),
            QStringLiteral("element 'T1': parameter n: expected V/N (p1 electrical, p2 translation), got N/V "
                           "(expression 'T')"));
        const QByteArray motor
            = R"j([ { "name": "K", "expression": "0.05", "unit": "N*m/A" }, { "name": "J", "expression": "1", "unit": "kg*m^2" } ])j";
        QCOMPARE(twoPortProblem("GY", "r", "K", "electrical", "rotation", motor), QString());
        QCOMPARE(twoPortProblem("GY", "r", "J", "electrical", "rotation", motor),
            QStringLiteral("element 'T1': parameter r: expected V/(rad/s) = Wb (p1 electrical, p2 rotation), "
                           "got kg*m^2 (expression 'J')"));
        // A dimensionless transformer between equal domains.
        QCOMPARE(twoPortProblem("TF", "n", "L", "translation", "translation", angle),
            QStringLiteral("element 'T1': parameter n: expected 1 (p1 translation, p2 translation), got m "
                           "(expression 'L')"));
    }

    void domainStatementsThatDisagree()
    {
        const Project twoSaid = read(R"j({"formatVersion": 1,
            "elements": [ { "id": 1, "type": "Se", "name": "A", "settings": { "domain": "translation" } },
                          { "id": 2, "type": "0", "name": "j" },
                          { "id": 3, "type": "R", "name": "B", "settings": { "domain": "rotation" } } ],
            "bonds": [ { "id": 1, "from": { "element": 1 }, "to": { "element": 2 } }, { "id": 2, "from": { "element": 2 }, "to": { "element": 3 } } ] })j");
        QCOMPARE(problems(twoSaid),
            QStringLiteral("element 'B': domain 'rotation' conflicts with domain 'translation' stated by "
                           "element 'A'; they are joined "
                           "through junctions"));
        QCOMPARE(problems(oscillator(kTyped, "1/k", R"j({ "domain": "mechanical" })j")),
            QStringLiteral("element 'v': setting 'domain': unknown domain 'mechanical'; expected one of: "
                           "electrical, translation, "
                           "rotation, hydraulic, thermal, generic"));
        // Units that imply two domains in one cluster: one of them is wrong.
        QCOMPARE(
            problems(oscillator(
                R"j([ { "name": "F0", "expression": "10", "unit": "N" }, { "name": "m", "expression": "1", "unit": "kg" },
                                      { "name": "k", "expression": "100", "unit": "N/m" }, { "name": "b", "expression": "2", "unit": "Ohm" } ])j")),
            QStringLiteral("element 'damper': its parameters say electrical (its R is Ohm) but element 'F' "
                           "joined to it through "
                           "junctions says translation (its effort is N); one of them has the wrong unit, or "
                           "state the domain with "
                           "the setting 'domain'"));
    }

    void lawsAgainstTheirPortVariables()
    {
        QCOMPARE(problems(oscillator(kTyped, "1/k", "{}", "[]", "e = q/C + a*q^3")), QString());
        QCOMPARE(problems(oscillator(kTyped, "1/k", "{}", "[]", "e = q/C + a*q^2")),
            QStringLiteral("element 'C1': law 'e = q/C + a*q^2': '+' mixes N and N/m in 'q/C + a*q^2'"));
        QCOMPARE(problems(oscillator(kTyped, "1/k", "{}", "[]", "e = a*q")),
            QStringLiteral("element 'C1': law 'e = a*q': expected N for e (translation), got Pa"));
    }

    void outputUnitsMustFitTheirQuantities()
    {
        QCOMPARE(problems(oscillator(
                     kTyped, "1/k", "{}", R"j([ { "name": "x", "quantity": "C1.state", "unit": "mm" },
                                                             { "name": "v", "quantity": "mass.f", "unit": "mm" } ])j")),
            QStringLiteral("output 'v': unit 'mm' does not fit quantity 'mass.f', which is in m/s"));
    }

    void signalParametersWithFixedDimensions()
    {
        const Project sine
            = read(R"j({"formatVersion": 1, "parameters": [ { "name": "l", "expression": "1", "unit": "m" },
                                                                         { "name": "f", "expression": "50", "unit": "Hz" } ],
            "elements": [ { "id": 1, "type": "sine", "name": "s", "parameters": { "frequency": "l", "phase": "f" } },
                          { "id": 2, "type": "sine", "name": "ok", "parameters": { "frequency": "f", "phase": "pi/2" } } ] })j");
        QCOMPARE(problems(sine),
            QStringLiteral("element 's': parameter frequency: expected Hz, got m (expression 'l')\nelement "
                           "'s': parameter phase: expected "
                           "rad, got 1/s (expression 'f')"));
    }

    void runsWarnButStillSimulate()
    {
        Project p = oscillator(kTyped, "k");
        Experiment e;
        e.name = QStringLiteral("e");
        e.stop = 0.1;
        p.experiments.push_back(e);
        auto r = runExperiment(p, e);
        QVERIFY2(r, qPrintable(r.errorText()));
        QVERIFY(r->notes.toString().contains(QStringLiteral(
            "element 'C1': warning: parameter C: expected m/N (translation), got N/m (expression 'k')")));
    }
};

QTEST_GUILESS_MAIN(TestDomain)
#include "test_domain.moc"
