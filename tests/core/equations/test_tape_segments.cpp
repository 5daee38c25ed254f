// The tape runs consecutive explicit blocks as one instruction range: the derivatives of a
// long chain must equal the chain's ODE written out by hand, and a non-finite value must
// still be reported at the first variable that became non-finite in evaluation order.
#include "core/experiment/compiled_model.h"
#include "support/project_support.h"

#include <QTest>

#include <random>

using namespace paynter;

namespace {

constexpr double kMass = 2.0, kStiffness = 50.0, kDamping = 0.3, kForce = 4.0;

// N masses in a line: mass i on a 1-junction with its damper to ground, a spring on a
// 0-junction to mass i + 1, the last spring to ground; a constant force on mass 1.
Project chain(int n)
{
    Project p;
    std::uint32_t nextId = 1;
    const auto add = [&](ElementKind kind, const QString& name, QMap<QString, QString> parameters = {}) {
        Element e;
        e.id = ElementId { nextId++ };
        e.kind = kind;
        e.name = name;
        e.parameters = std::move(parameters);
        p.graph.elements[e.id] = e;
        return e.id;
    };
    std::uint32_t bondId = 1;
    const auto bond = [&](ElementId from, ElementId to) {
        Bond b;
        b.id = BondId { bondId++ };
        b.from = { from, QStringLiteral("p") };
        b.to = { to, QStringLiteral("p") };
        p.graph.bonds[b.id] = b;
    };
    ElementId previous = add(
        ElementKind::Se, QStringLiteral("F"), { { QStringLiteral("effort"), QString::number(kForce) } });
    for (int i = 1; i <= n; ++i) {
        const QString s = QString::number(i);
        const ElementId v = add(ElementKind::OneJunction, QStringLiteral("v") + s);
        bond(previous, v);
        bond(v,
            add(ElementKind::I, QStringLiteral("m") + s,
                { { QStringLiteral("I"), QString::number(kMass) } }));
        bond(v,
            add(ElementKind::R, QStringLiteral("b") + s,
                { { QStringLiteral("R"), QString::number(kDamping) } }));
        const ElementId zero = add(ElementKind::ZeroJunction, QStringLiteral("s") + s);
        bond(v, zero);
        bond(zero,
            add(ElementKind::C, QStringLiteral("k") + s,
                { { QStringLiteral("C"), QString::number(1.0 / kStiffness, 'g', 17) } }));
        previous = zero;
    }
    return p;
}

} // namespace

class TestTapeSegments : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void chainDerivativesMatchTheOdeByHand()
    {
        constexpr int n = 200;
        auto model = CompiledModel::build(chain(n));
        QVERIFY2(model, qPrintable(model.errorText()));
        QCOMPARE(model->tape.stateCount(), 2 * n);
        std::vector<int> momentum(n, -1), spring(n, -1); // state index of m_i and k_i
        for (std::size_t s = 0; s < model->system.states.size(); ++s) {
            const QString origin = model->system.states[s].origin;
            const int index = origin.mid(1).toInt() - 1;
            (origin.startsWith(QLatin1Char('m')) ? momentum : spring)[static_cast<std::size_t>(index)]
                = static_cast<int>(s);
        }
        std::mt19937 random(3);
        std::uniform_real_distribution<double> value(-1.0, 1.0);
        std::vector<double> x(static_cast<std::size_t>(2 * n)), dx(x.size());
        for (double& v : x)
            v = value(random);
        QVERIFY(model->tape.derivatives(0.5, x.data(), dx.data()));
        const auto at = [&](const std::vector<int>& which, int i) {
            return x[static_cast<std::size_t>(which[static_cast<std::size_t>(i)])];
        };
        for (int i = 0; i < n; ++i) {
            // p_i' = (force from the left) - b v_i - k q_i;  q_i' = v_i - v_{i+1}
            const double velocity = at(momentum, i) / kMass;
            const double left = i == 0 ? kForce : kStiffness * at(spring, i - 1);
            const double next = i + 1 < n ? at(momentum, i + 1) / kMass : 0.0;
            const double dp = left - kDamping * velocity - kStiffness * at(spring, i);
            const double dq = velocity - next;
            QVERIFY2(test::closeRelative(dx[static_cast<std::size_t>(momentum[static_cast<std::size_t>(i)])],
                         dp, 1e-12, 1e-12),
                qPrintable(QStringLiteral("p%1").arg(i + 1)));
            QVERIFY2(test::closeRelative(
                         dx[static_cast<std::size_t>(spring[static_cast<std::size_t>(i)])], dq, 1e-12, 1e-12),
                qPrintable(QStringLiteral("q%1").arg(i + 1)));
        }
        // evaluateAll runs every block in the same fused ranges: the spring forces agree.
        QVERIFY(model->tape.evaluateAll(0.5, x.data()));
        for (int i = 0; i < n; i += 37) {
            const int force = model->resolveQuantity(QStringLiteral("k%1.e").arg(i + 1));
            QVERIFY(force >= 0);
            QVERIFY(test::closeRelative(model->tape.value(force), kStiffness * at(spring, i), 1e-12, 1e-12));
        }
    }

    void firstNonFiniteVariableIsReported()
    {
        // The capacitor's law is NaN above 2 mC; everything after it in evaluation order (the
        // resistor's current, the derivative) turns NaN too, but the message names the cause.
        Project p = test::loadExample(QStringLiteral("projects/examples/rc-circuit.bgproj"));
        p.graph.elements[ElementId { 4 }].law = QStringLiteral("e = q/C + sqrt(2e-3 - q) - sqrt(2e-3)");
        auto model = CompiledModel::build(p);
        QVERIFY2(model, qPrintable(model.errorText()));
        double q = 1e-3, dq = 0.0;
        QVERIFY(model->tape.derivatives(0.0, &q, &dq));
        QVERIFY(std::isfinite(dq));
        q = 3e-3;
        QVERIFY(!model->tape.derivatives(0.0, &q, &dq));
        const QString failure = model->tape.failure();
        QVERIFY2(failure.contains(QStringLiteral("element 'C1'"))
                && failure.contains(QStringLiteral("became NaN")),
            qPrintable(failure));
        QVERIFY2(!failure.contains(QStringLiteral("R1")), qPrintable(failure));
    }
};

QTEST_GUILESS_MAIN(TestTapeSegments)
#include "test_tape_segments.moc"
