// Nonlinear constitutive laws in either causal form, and bad models that must fail with
// a message naming the element, parameter or time.
#include "core/equations/listing.h"
#include "core/experiment/transient.h"
#include "core/io/project_format.h"
#include "core/kinds/run_experiment.h"
#include "support/project_support.h"

#include <QTest>

#include <cmath>

using namespace paynter;

namespace {

Project rcWith(const QString& resistorLaw, const QString& sourceKind = QStringLiteral("Se"))
{
    // source -> 1 -> R (with law), C; or Sf into a 0-junction with R and C.
    Project p = test::loadExample(QStringLiteral("projects/examples/rc-circuit.bgproj"));
    for (auto& [id, e] : p.graph.elements)
        if (e.name == QLatin1String("R1"))
            e.law = resistorLaw;
    Q_UNUSED(sourceKind);
    return p;
}

ExperimentResult run(const Project& p, double stop = 5.0)
{
    Experiment e = p.experiments.front();
    e.stop = stop;
    auto r = runExperiment(p, e);
    if (!r)
        qFatal("%s", qPrintable(r.errorText()));
    return r.value();
}

QString failure(const Project& p)
{
    auto r = runExperiment(p, p.experiments.front());
    return r.ok() ? QString() : r.errorText();
}

} // namespace

class TestLawsAndErrors : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void linearLawWrittenOutEqualsDefault()
    {
        // "f = e/R" in the causal form the graph needs (source and capacitor fix the
        // 1-junction's efforts, so the resistor gets effort and gives flow).
        const auto plain = run(test::loadExample(QStringLiteral("projects/examples/rc-circuit.bgproj")));
        const auto withLaw = run(rcWith(QStringLiteral("f = e/R")));
        QCOMPARE(test::column(withLaw, QStringLiteral("v_C")).values,
            test::column(plain, QStringLiteral("v_C")).values);
    }

    void lawIsInvertedWhenCausalityNeedsIt()
    {
        // Written as e = R*f, but the resistor must give flow: the engine solves the law for
        // f at every evaluation (Newton). Same curve as the linear model.
        const auto plain = run(test::loadExample(QStringLiteral("projects/examples/rc-circuit.bgproj")));
        const auto inverted = run(rcWith(QStringLiteral("e = R*f")));
        const auto& a = test::column(inverted, QStringLiteral("v_C")).values;
        const auto& b = test::column(plain, QStringLiteral("v_C")).values;
        for (std::size_t i = 0; i < a.size(); ++i)
            QVERIFY(std::abs(a[i] - b[i]) < 1e-7);
    }

    void quadraticResistorMatchesItsClosedForm()
    {
        // C dv/dt = i with V0 - v = R i|i|, so i = sqrt((V0 - v)/R): the independent method
        // is a fine-step RK4 on that hand-reduced scalar ODE.
        Project p = rcWith(QStringLiteral("e = R*f*abs(f)"));
        const auto r = run(p, 2.0);
        const double V0 = 5, R = 1000, C = 1e-3;
        double v = 0, t = 0;
        const double h = 1e-5;
        const auto& values = test::column(r, QStringLiteral("v_C")).values;
        std::size_t row = 0;
        double worst = 0;
        const auto slope = [&](double x) { return std::sqrt(std::max(0.0, V0 - x) / R) / C; };
        while (row < r.independent.size()) {
            if (std::abs(t - r.independent[row]) < h / 2) {
                worst = std::max(worst, std::abs(values[row] - v));
                ++row;
            }
            const double k1 = slope(v), k2 = slope(v + h / 2 * k1), k3 = slope(v + h / 2 * k2),
                         k4 = slope(v + h * k3);
            v += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
            t += h;
        }
        QVERIFY2(worst < 1e-4, qPrintable(QString::number(worst)));
    }

    void listingShowsTheSolvedLaw()
    {
        Project p = rcWith(QStringLiteral("e = R*f"));
        auto model = CompiledModel::build(p);
        QVERIFY2(model.ok(), qPrintable(model.errorText()));
        const QString text = equations::listing(model->system, equations::ListingFormat::Text);
        QVERIFY2(text.contains(QStringLiteral("solved for R1.f")), qPrintable(text));
    }

    void badLawsAreReported()
    {
        QVERIFY(failure(rcWith(QStringLiteral("e R*f"))).contains(QStringLiteral("element 'R1': law")));
        QVERIFY(failure(rcWith(QStringLiteral("q = R*f"))).contains(QStringLiteral("left side")));
        const QString unknown = failure(rcWith(QStringLiteral("e = Rx*f")));
        QVERIFY2(unknown.contains(QStringLiteral("element 'R1'")) && unknown.contains(QStringLiteral("'Rx'")),
            qPrintable(unknown));
    }

    void divisionByZeroInAParameterNamesIt()
    {
        Project p = test::loadExample(QStringLiteral("projects/examples/rc-circuit.bgproj"));
        p.parameters.push_back({ QStringLiteral("zero"), QStringLiteral("R - R"), QString(), QString() });
        p.graph.elements[ElementId { 4 }].parameters[QStringLiteral("C")] = QStringLiteral("1/zero");
        const QString text = failure(p);
        QVERIFY2(text.contains(QStringLiteral("C1.C")) && text.contains(QStringLiteral("division by zero")),
            qPrintable(text));
    }

    void parameterCycleNamesTheCycle()
    {
        Project p = test::loadExample(QStringLiteral("projects/examples/rc-circuit.bgproj"));
        p.parameters[1].expression = QStringLiteral("tau/C"); // R = tau/C while tau = R*C
        const QString text = failure(p);
        QVERIFY2(
            text.contains(QStringLiteral("cycle")) && text.contains(QStringLiteral("tau")), qPrintable(text));
    }

    void unknownElementParameterIsReported()
    {
        Project p = test::loadExample(QStringLiteral("projects/examples/rc-circuit.bgproj"));
        p.graph.elements[ElementId { 4 }].parameters[QStringLiteral("Cap")] = QStringLiteral("1");
        const QString text = failure(p);
        QVERIFY2(text.contains(QStringLiteral("element 'C1': unknown parameter 'Cap'")), qPrintable(text));
    }

    void solverFailureNamesTheTime()
    {
        // A law that becomes NaN once the voltage passes 2 V: sqrt of a negative number.
        Project p = test::loadExample(QStringLiteral("projects/examples/rc-circuit.bgproj"));
        p.graph.elements[ElementId { 4 }].law = QStringLiteral("e = q/C + sqrt(2e-3 - q) - sqrt(2e-3)");
        const QString text = failure(p);
        QVERIFY2(text.contains(QStringLiteral("solver failed at t = ")), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("experiment 'charge'")), qPrintable(text));
    }

    void badOutputQuantityIsReported()
    {
        Project p = test::loadExample(QStringLiteral("projects/examples/rc-circuit.bgproj"));
        p.outputs.push_back({ QStringLiteral("nonsense"), QStringLiteral("C9.e"), QString() });
        const QString text = failure(p);
        QVERIFY2(
            text.contains(QStringLiteral("output 'nonsense': unknown quantity 'C9.e'")), qPrintable(text));
    }
};

QTEST_GUILESS_MAIN(TestLawsAndErrors)
#include "test_laws_and_errors.moc"
