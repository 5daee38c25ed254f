// BondGraphTools .bg import: every base component, compound models, positional and named
// parameters. Each imported model's state equations (A, B of x' = A x + B u, exact by
// automatic differentiation for these linear graphs) are compared with ones derived by hand
// from BondGraphTools' conventions (components/base.json: every port's power into its
// component; 0: equal efforts, flows into the junction sum to zero; 1: sigma_i f_i equal,
// sum sigma_i e_i = 0 with sigma = +1 non_inverting, -1 inverting; TF e_1 = r e_0,
// f_0 = -r f_1; GY e_1 = -R f_0, e_0 = R f_1; Sf f_0 = -f; a bond makes f_tail = -f_head).
#include "core/analysis/linear_model.h"
#include "core/io/bgt_import.h"
#include "core/kinds/run_experiment.h"
#include "support/project_support.h"

#include <QTemporaryDir>
#include <QTest>

#include <set>

using namespace paynter;

namespace {

Project imported(const QString& name, Diagnostics* notes = nullptr)
{
    auto project
        = io::importBondGraphToolsFile(test::sourcePath(QStringLiteral("tests/data/bgt/") + name), notes);
    if (!project)
        qFatal("import of %s failed: %s", qPrintable(name), qPrintable(project.errorText()));
    return project.value();
}

struct StateSpace {
    Eigen::MatrixXd a, b;
};

// A and B in the order of `states` (variable names such as "C1.q"), from `inputs` (source
// quantities such as "Sf.f").
StateSpace linearised(const Project& project, const QStringList& states, const QStringList& inputs)
{
    auto model = CompiledModel::build(project);
    if (!model)
        qFatal("build failed: %s", qPrintable(model.errorText()));
    std::vector<int> in;
    for (const QString& q : inputs) {
        const int v = model->resolveQuantity(q);
        if (v < 0)
            qFatal("no input %s", qPrintable(q));
        in.push_back(v);
    }
    auto linear = analysis::linearise(
        *model, analysis::OperatingPoint::Initial, 0.0, in, {}, Subject::experiment(QStringLiteral("test")));
    if (!linear)
        qFatal("linearise failed: %s", qPrintable(linear.errorText()));
    const auto& system = model->system;
    if (system.states.size() != std::size_t(states.size()))
        qFatal("%d states, expected %d", int(system.states.size()), int(states.size()));
    std::vector<Eigen::Index> order;
    for (const QString& s : states) {
        Eigen::Index found = -1;
        for (std::size_t k = 0; k < system.states.size(); ++k)
            if (system.variables[std::size_t(system.states[k].variable)].name == s)
                found = Eigen::Index(k);
        if (found < 0)
            qFatal("no state %s", qPrintable(s));
        order.push_back(found);
    }
    StateSpace out { Eigen::MatrixXd(states.size(), states.size()),
        Eigen::MatrixXd(states.size(), inputs.size()) };
    for (Eigen::Index i = 0; i < states.size(); ++i) {
        for (Eigen::Index j = 0; j < states.size(); ++j)
            out.a(i, j) = linear->a(order[std::size_t(i)], order[std::size_t(j)]);
        for (Eigen::Index j = 0; j < inputs.size(); ++j)
            out.b(i, j) = linear->b(order[std::size_t(i)], j);
    }
    return out;
}

// Exact up to rounding: the graphs are linear and the derivatives exact.
constexpr double kTol = 1e-12;

bool near(const Eigen::MatrixXd& actual, const Eigen::MatrixXd& expected)
{
    if (actual.rows() != expected.rows() || actual.cols() != expected.cols())
        return false;
    return (actual - expected).cwiseAbs().maxCoeff() <= kTol;
}

QByteArray show(const Eigen::MatrixXd& m)
{
    QByteArray text;
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
        for (Eigen::Index j = 0; j < m.cols(); ++j)
            text += QByteArray::number(m(i, j), 'g', 15) + ' ';
        text += "; ";
    }
    return text;
}

#define COMPARE_MATRIX(actual, expected)                                                                     \
    QVERIFY2(near((actual), (expected)), ("got " + show(actual) + " expected " + show(expected)).constData())

QString importError(const QByteArray& yaml)
{
    auto project = io::importBondGraphTools(yaml, QStringLiteral("test.bg"));
    return project ? QString() : project.errorText();
}

} // namespace

class TestBgtImport : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void parallelRlcWithAControlledFlowSource()
    {
        // 0-junction, flows into the components sum to zero: dq + e/r + p/L - f = 0,
        // e = q/C; dp = e. r = 4 (named), C = 0.5, L = 2 (positional).
        Diagnostics notes;
        const Project p = imported(QStringLiteral("parallel_rlc.bg"), &notes);
        const double r = 4, C = 0.5, L = 2;
        const StateSpace s
            = linearised(p, { QStringLiteral("C1.q"), QStringLiteral("L1.p") }, { QStringLiteral("Sf.f") });
        Eigen::MatrixXd a(2, 2), b(2, 1);
        a << -1 / (r * C), -1 / L, 1 / C, 0;
        b << 1, 0;
        COMPARE_MATRIX(s.a, a);
        COMPARE_MATRIX(s.b, b);
        // The valueless Sf is a control variable in BondGraphTools: a note names its line.
        QVERIFY2(
            notes.toString().contains(QStringLiteral("parallel_rlc.bg:13: warning: Sf 'Sf' has no value")),
            qPrintable(notes.toString()));
    }

    void seriesRlcOnOneJunctionAndItsSimulation()
    {
        // 1-junction, common flow F = p/L into R, C and L (inverting ports), F out of Se:
        // dq = p/L, dp = u - R p/L - q/C. R = 2 (positional), C = 0.5, L = 4, u = 3 (named).
        const Project p = imported(QStringLiteral("series_rlc.bg"));
        const double R = 2, C = 0.5, L = 4, u = 3;
        const StateSpace s
            = linearised(p, { QStringLiteral("C1.q"), QStringLiteral("L1.p") }, { QStringLiteral("Se.e") });
        Eigen::MatrixXd a(2, 2), b(2, 1);
        a << 0, 1 / L, -1 / C, -R / L;
        b << 0, 1;
        COMPARE_MATRIX(s.a, a);
        COMPARE_MATRIX(s.b, b);
        // The default experiment simulates; from rest the charge settles at C u (poles
        // -0.25 +- 0.66j: after 80 s the transient is e^-20 of its size).
        QCOMPARE(p.experiments.size(), std::size_t(1));
        Experiment e = p.experiments.front();
        e.stop = 80;
        e.solver.relTol = 1e-10;
        e.solver.absTol = 1e-12;
        auto result = runExperiment(p, e);
        QVERIFY2(result, qPrintable(result.errorText()));
        QVERIFY(
            std::abs(test::column(result.value(), QStringLiteral("C1_state")).values.back() - C * u) < 1e-7);
        QVERIFY(std::abs(test::column(result.value(), QStringLiteral("L1_state")).values.back()) < 1e-7);
    }

    void transformerAndGyratorWithNumberedPorts()
    {
        // j1 (1): Se +, R1 -, I1 -, TF.0 -; F = p1/L1, e_TF0 = e_TF1/n with e_TF1 = q2/C2.
        // TF: f_1 = -F/n. j0 (0): TF.1, C2, GY.0: dq2 = F/n - f_GY0. GY: e_1 = q4/C4 = -g f_0,
        // e_0 = q2/C2 = g f_1, flow into C4 = -f_1. So
        //   dp1 = u - R p1/L1 - q2/(n C2), dq2 = p1/(n L1) + q4/(g C4), dq4 = -q2/(g C2).
        const Project p = imported(QStringLiteral("two_ports.bg"));
        const double R = 2, L1 = 0.5, n = 3, C2 = 0.25, g = 5, C4 = 4;
        const StateSpace s
            = linearised(p, { QStringLiteral("I1.p"), QStringLiteral("C2.q"), QStringLiteral("C4.q") },
                { QStringLiteral("Se.e") });
        Eigen::MatrixXd a(3, 3), b(3, 1);
        a << -R / L1, -1 / (n * C2), 0, //
            1 / (n * L1), 0, 1 / (g * C4), //
            0, -1 / (g * C2), 0;
        b << 1, 0, 0;
        COMPARE_MATRIX(s.a, a);
        COMPARE_MATRIX(s.b, b);
        const Element* tf = p.graph.elementByName(QStringLiteral("TF"));
        const Element* gy = p.graph.elementByName(QStringLiteral("GY"));
        QVERIFY(tf && gy);
        QCOMPARE(tf->parameters.value(QStringLiteral("n")), QStringLiteral("1/3"));
        QCOMPARE(gy->parameters.value(QStringLiteral("r")), QStringLiteral("-5"));
    }

    void oneJunctionsJoinedAtLikePorts()
    {
        // j1: Se +, I1 -, link +; j2: link +, C2 -, R3 -. The link makes F2 = -F1, so
        //   dp1 = u + q2/C2 - R3 p1/L1, dq2 = -p1/L1.
        Diagnostics notes;
        const Project p = imported(QStringLiteral("junction_link.bg"), &notes);
        const double L1 = 2, C2 = 0.5, R3 = 3;
        const StateSpace s
            = linearised(p, { QStringLiteral("I1.p"), QStringLiteral("C2.q") }, { QStringLiteral("Se.e") });
        Eigen::MatrixXd a(2, 2), b(2, 1);
        a << -R3 / L1, 1 / C2, -1 / L1, 0;
        b << 1, 0;
        COMPARE_MATRIX(s.a, a);
        COMPARE_MATRIX(s.b, b);
        QVERIFY2(notes.toString().contains(
                     QStringLiteral("junction_link.bg:17: warning: bond j1 j2 joins two non_inverting ports; "
                                    "imported through the 0-junction 'j1_j2_link'")),
            qPrintable(notes.toString()));
    }

    void compoundModelsBecomeSubmodels()
    {
        // The SS ports pass flows through: the Sf's f reaches the load's 0-junction, so
        // with the load's R = 2, L = 3, C = 0.5: dq = f - q/(R C) - p/L, dp = q/C.
        const Project p = imported(QStringLiteral("compound.bg"));
        QCOMPARE(p.submodels.size(), std::size_t(2));
        const SubmodelDefinition* load = p.submodel(QStringLiteral("load"));
        QVERIFY(load);
        QCOMPARE(load->ports.size(), std::size_t(1));
        QCOMPARE(load->ports.front().name, QStringLiteral("A"));
        QCOMPARE(load->ports.front().element, QStringLiteral("pin"));
        const double R = 2, L = 3, C = 0.5;
        const StateSpace s = linearised(
            p, { QStringLiteral("Z.C1.q"), QStringLiteral("Z.L1.p") }, { QStringLiteral("Vs.Sf.f") });
        Eigen::MatrixXd a(2, 2), b(2, 1);
        a << -1 / (R * C), -1 / L, 1 / C, 0;
        b << 1, 0;
        COMPARE_MATRIX(s.a, a);
        COMPARE_MATRIX(s.b, b);
        // Outputs for every storage state of the hierarchy.
        QVERIFY(p.output(QStringLiteral("Z_C1_state")) && p.output(QStringLiteral("Z_L1_state")));
    }

    void compoundPortOnAOneJunction()
    {
        // Se -> P -> pin -> j (non_inverting); R1, C1, L1 inverting: a series RLC,
        // dq = p/L, dp = u - R p/L - q/C with R = 1, C = 0.25, L = 0.5.
        const Project p = imported(QStringLiteral("compound_series.bg"));
        const double R = 1, C = 0.25, L = 0.5;
        const StateSpace s = linearised(
            p, { QStringLiteral("Z.C1.q"), QStringLiteral("Z.L1.p") }, { QStringLiteral("Se.e") });
        Eigen::MatrixXd a(2, 2), b(2, 1);
        a << 0, 1 / L, -1 / C, -R / L;
        b << 0, 1;
        COMPARE_MATRIX(s.a, a);
        COMPARE_MATRIX(s.b, b);
    }

    void importedProjectsSaveLoadAndAreLaidOut()
    {
        QTemporaryDir dir;
        for (const char* name : { "parallel_rlc.bg", "series_rlc.bg", "two_ports.bg", "junction_link.bg",
                 "compound.bg", "compound_series.bg" }) {
            const Project p = imported(QLatin1String(name));
            const QString path = dir.filePath(QLatin1String(name) + QStringLiteral("proj"));
            QVERIFY(!io::saveProjectFile(p, path).hasErrors());
            auto back = io::loadProjectFile(path);
            QVERIFY2(back, qPrintable(back.errorText()));
            QVERIFY2(back.value() == p, name);
            // Every element of a graph has its own place.
            std::vector<const Graph*> graphs { &p.graph };
            for (const auto& d : p.submodels)
                graphs.push_back(&d.graph);
            for (const Graph* g : graphs) {
                std::set<std::pair<double, double>> places;
                for (const auto& [id, e] : g->elements)
                    places.insert({ e.position.x(), e.position.y() });
                QCOMPARE(places.size(), g->elements.size());
            }
        }
    }

    void unsupportedThingsNameTheirLine()
    {
        const QByteArray head = "version: 0.1\nroot: m\nmodels:\n  /:\n    components:\n";
        struct Case {
            QByteArray body;
            QString expected;
        };
        const std::vector<Case> cases {
            { "      - X base/PH\n", QStringLiteral("test.bg:6: component 'X': base/PH is not supported") },
            { "      - D elec/Di\n",
                QStringLiteral(
                    "test.bg:6: component 'D': template 'elec/Di' is from BondGraphTools' 'elec' library") },
            { "      - C1 base/C c=10\n",
                QStringLiteral(
                    "test.bg:6: component 'C1': base/C has no parameter 'c' (its parameters: C)") },
            { "      - C1 base/C 1 2\n",
                QStringLiteral("test.bg:6: component 'C1': 2 values given, base/C has 1 parameter(s)") },
            { "      - R1 base/R r=R_load\n",
                QStringLiteral("test.bg:6: component 'R1': parameter r = 'R_load' is not a number") },
            { "      - M nowhere\n",
                QStringLiteral("test.bg:6: component 'M': no model 'nowhere' in this file") },
            { "      - C1 base/C\n      - j base/1\n    netlist:\n      - C1 j\n",
                QStringLiteral(
                    "test.bg:9: bond: j: a 1-junction's port must be 'inverting' or 'non_inverting'") },
            { "      - C1 base/C\n      - j base/0\n    netlist:\n      - C1 k\n",
                QStringLiteral("test.bg:9: bond: no component 'k' in model '/'") },
            { "      - C1 base/C\n      - j base/0\n    netlist:\n      - C1 j\n      - j C1\n",
                QStringLiteral("test.bg:10: bond: port C1 is already bonded") },
            { "      - C1 base/C\n      - T base/TF\n    netlist:\n      - C1 T\n",
                QStringLiteral("test.bg:9: bond: T: a two-port's port must be 0 or 1") },
            { "      - C1 base/C\n      - j base/0\n",
                QStringLiteral("test.bg:6: component 'C1': port(s) 0 not bonded") },
            { "      - s base/SS\n",
                QStringLiteral("test.bg:6: SS component 's' is not one of the model's ports") },
            { "      - C1 base/C\n      - C1 base/I\n",
                QStringLiteral("test.bg:7: a second component named 'C1'") },
            { "      - C1 base/C\n    netlist:\n      - C1\n",
                QStringLiteral("test.bg:8: bond 'C1': expected 'TAIL HEAD'") },
            { "      - C1 base/C\n    colour: red\n",
                QStringLiteral("test.bg:7: model '/': unknown key 'colour' (not supported)") },
        };
        for (const Case& c : cases) {
            const QString text = importError(head + c.body);
            QVERIFY2(text.contains(c.expected),
                qPrintable(QStringLiteral("expected '%1', got '%2'").arg(c.expected, text)));
        }
        QVERIFY(
            importError("version: 0.2\nroot: m\nmodels:\n  m:\n    components: []\n")
                .contains(QStringLiteral("test.bg:1: file format version 0.2 is not supported (only 0.1)")));
        QVERIFY(importError("version: 0.1\nroot: m\nmodels:\n  x:\n    components: []\n")
                    .contains(QStringLiteral("the root model is neither models['/'] nor models['m']")));
        QVERIFY(importError("version: 0.1\nroot: m\nmodels:\n  m: [a, b\n")
                    .contains(QStringLiteral("not valid YAML")));
        QVERIFY(importError("- just\n- a list\n")
                    .contains(QStringLiteral("test.bg:1: a BondGraphTools file is a YAML mapping")));
        QVERIFY(importError("version: 0.1\nroot: m\nmodels:\n  /:\n    components:\n      - Z m2\n  m2:\n    "
                            "components:\n      - Y m2\n")
                    .contains(QStringLiteral("test.bg:9: component 'Y': model 'm2' contains itself")));
        QVERIFY(importError("version: 0.1\nroot: m\nmodels:\n  /:\n    components:\n      - Z m2\n  m2:\n    "
                            "components:\n      - C1 base/C\n    ports:\n      - C1 A\n")
                    .contains(QStringLiteral("test.bg:11: port 'A': component 'C1' is not an SS")));
    }
};

QTEST_GUILESS_MAIN(TestBgtImport)
#include "test_bgt_import.moc"
