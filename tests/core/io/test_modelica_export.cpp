// Modelica export (core/io/modelica_export): every example project, the flagship and its
// library component export as flat models that our own Modelica reader (support/modelica_check.h)
// parses strictly, that are balanced with every name declared, whose parameters carry the
// SI units Paynter derived, and whose equations, evaluated by that reader (substitution,
// Newton for loops), give the derivatives and variables of Paynter's tape at a state and
// time away from the start (1e-9 relative). `paynter-cli export-modelica` writes the same text.
#include "core/io/modelica_export.h"
#include "support/modelica_check.h"
#include "support/project_support.h"

#include <QDir>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

using namespace paynter;
namespace mo = paynter::test::modelica;

namespace {

struct Exported {
    CompiledModel compiled;
    QString text;
    mo::Model model;
};

// Exports `model` of the project at `relative`, parses and checks it; fails the test on errors.
std::optional<Exported> exportAndParse(const QString& relative, const QString& model = {})
{
    const QString path = test::sourcePath(relative);
    auto project = io::loadProjectFile(path);
    if (!project) {
        qWarning("%s", qPrintable(project.errorText()));
        return std::nullopt;
    }
    const QString directory = QFileInfo(path).absolutePath();
    auto text = io::exportModelica(*project, model, directory);
    auto compiled = CompiledModel::build(*project, {}, model, directory);
    if (!text || !compiled) {
        qWarning("%s: %s", qPrintable(relative), qPrintable(text ? compiled.errorText() : text.errorText()));
        return std::nullopt;
    }
    auto parsed = mo::parse(*text);
    if (!parsed.model) {
        qWarning("%s: %s\n%s", qPrintable(relative), qPrintable(parsed.error), qPrintable(*text));
        return std::nullopt;
    }
    return Exported { std::move(compiled.value()), *text, std::move(*parsed.model) };
}

QString modelicaNameOf(const QString& name)
{
    return io::modelicaName(name);
}

// Compares the reader's solution with the tape at time t and states x0 + offset.
bool agreesWithTape(Exported& e, double t, QString& why)
{
    auto& system = e.compiled.system;
    auto& tape = e.compiled.tape;
    std::vector<double> x = tape.initialState(system);
    mo::Values known;
    known.insert(QStringLiteral("time"), t);
    for (std::size_t k = 0; k < x.size(); ++k) {
        x[k] += 0.01 * double(k + 1) * (1.0 + std::abs(x[k]));
        known.insert(modelicaNameOf(system.variables[std::size_t(system.states[k].variable)].name), x[k]);
    }
    // The start values the model declares are the tape's initial state.
    const std::vector<double> initial = tape.initialState(system);
    mo::Values parameters;
    mo::solveParameters(e.model, parameters);
    for (std::size_t k = 0; k < initial.size(); ++k) {
        const QString name = modelicaNameOf(system.variables[std::size_t(system.states[k].variable)].name);
        const auto d = std::find_if(e.model.declarations.begin(), e.model.declarations.end(),
            [&](const mo::Declaration& d) { return d.name == name; });
        const auto start = d == e.model.declarations.end() || !d->start ? std::nullopt
                                                                        : mo::evaluate(d->start, parameters);
        if (!start || !test::closeRelative(*start, initial[k], 1e-12, 1e-300)) {
            why = QStringLiteral("start value of %1: %2, tape %3")
                      .arg(name)
                      .arg(start.value_or(NAN))
                      .arg(initial[k]);
            return false;
        }
    }
    QString error;
    const auto values = mo::solve(e.model, known, error);
    if (!values) {
        why = error;
        return false;
    }
    if (!tape.evaluateAll(t, x.data())) {
        why = tape.failure();
        return false;
    }
    // Values that cancel to about zero are compared to the system's scale.
    double scale = 0.0;
    for (std::size_t i = 0; i < system.variables.size(); ++i)
        scale = std::max(scale, std::abs(tape.value(int(i))));
    int compared = 0;
    for (std::size_t i = 0; i < system.variables.size(); ++i) {
        if (int(i) == system.timeVariable)
            continue;
        const QString& name = system.variables[i].name;
        // Derivative variables are der(x) in Modelica.
        QString key = modelicaNameOf(name);
        for (const auto& s : system.states)
            if (s.derivative == int(i))
                key = QStringLiteral("der(%1)").arg(
                    modelicaNameOf(system.variables[std::size_t(s.variable)].name));
        if (!values->contains(key)) {
            why = QStringLiteral("no value for %1").arg(key);
            return false;
        }
        const double expected = tape.value(int(i));
        const double actual = values->value(key);
        if (!test::closeRelative(actual, expected, 1e-9, 1e-13 * scale)) {
            why = QStringLiteral("%1 = %2 in Modelica, %3 in Paynter")
                      .arg(key)
                      .arg(actual, 0, 'g', 17)
                      .arg(expected, 0, 'g', 17);
            return false;
        }
        ++compared;
    }
    return compared > 0;
}

} // namespace

class TestModelicaExport : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void names()
    {
        QCOMPARE(io::modelicaName(QStringLiteral("k_lh")), QStringLiteral("k_lh"));
        QCOMPARE(io::modelicaName(QStringLiteral("C1.q")), QStringLiteral("'C1.q'"));
        QCOMPARE(io::modelicaName(QStringLiteral("end")), QStringLiteral("'end'")); // a keyword
        QCOMPARE(io::modelicaName(QStringLiteral("1x")), QStringLiteral("'1x'"));
    }

    // The reader itself refuses what Modelica refuses, so its acceptance means something.
    void theReaderIsStrict()
    {
        const auto wrap = [](const char* equation) {
            return QStringLiteral("model M\n  parameter Real a = 2;\n  Real x(start = 1, fixed = "
                                  "true);\nequation\n  %1\nend M;\n")
                .arg(QLatin1String(equation));
        };
        auto ok = mo::parse(wrap("der(x) = -a*x;"));
        QVERIFY2(ok.model, qPrintable(ok.error));
        QVERIFY(mo::problems(*ok.model).isEmpty());
        QVERIFY(!mo::parse(wrap("der(x) = a*-x;")).model); // unary minus inside a product
        QVERIFY(!mo::parse(wrap("der(x) = a^2^x;")).model); // chained power
        QVERIFY(!mo::parse(wrap("der(x) = -a*x")).model); // no ';'
        QVERIFY(!mo::parse(wrap("der(x) = C1.q;")).model); // unquoted dotted name is no identifier here
        QVERIFY(!mo::parse(QStringLiteral("model M\nequation\nend N;\n")).model); // end names another class
        auto undeclared = mo::parse(wrap("der(x) = -b*x;"));
        QVERIFY(undeclared.model);
        QVERIFY(mo::problems(*undeclared.model)
                    .join(QLatin1Char(' '))
                    .contains(QStringLiteral("b is not declared")));
        auto unbalanced = mo::parse(wrap("der(x) = -a*x;\n  der(x) = 0;"));
        QVERIFY(unbalanced.model);
        QVERIFY(
            mo::problems(*unbalanced.model).join(QLatin1Char(' ')).contains(QStringLiteral("unbalanced")));
        QVERIFY(mo::isModelicaUnit(QStringLiteral("kg.m/s2")));
        QVERIFY(mo::isModelicaUnit(QStringLiteral("m/(N.s)")));
        QVERIFY(mo::isModelicaUnit(QStringLiteral("1/s")));
        QVERIFY(
            !mo::isModelicaUnit(QStringLiteral("m/N.s"))); // a denominator of two factors needs parentheses
        QVERIFY(!mo::isModelicaUnit(QStringLiteral("kg*m"))); // Paynter's syntax, not Modelica's
        QVERIFY(!mo::isModelicaUnit(QStringLiteral("s^2")));
        auto function = mo::parse(wrap("der(x) = frobnicate(x);"));
        QVERIFY(function.model);
        QVERIFY(!mo::problems(*function.model).isEmpty());
    }

    void everyExampleIsABalancedModelWithPaynterNumbers_data()
    {
        QTest::addColumn<QString>("project");
        QTest::addColumn<QString>("model");
        const QDir dir(test::sourcePath(QStringLiteral("projects/examples")));
        for (const QString& file : dir.entryList({ QStringLiteral("*.bgproj") }))
            QTest::newRow(qPrintable(file)) << QStringLiteral("projects/examples/") + file << QString();
        QTest::newRow("flagship") << QStringLiteral("projects/piezo-platform.bgproj") << QString();
        QTest::newRow("library pzt-actuator")
            << QStringLiteral("resources/library/pzt-actuator.bgproj") << QString();
        QTest::newRow("bridge as printed")
            << QStringLiteral("tests/data/bridge-tf-as-printed.bgproj") << QString();
    }

    void everyExampleIsABalancedModelWithPaynterNumbers()
    {
        QFETCH(QString, project);
        QFETCH(QString, model);
        auto exported = exportAndParse(project, model);
        QVERIFY(exported);
        const QStringList problems = mo::problems(exported->model);
        QVERIFY2(problems.isEmpty(),
            qPrintable(problems.join(QLatin1Char('\n')) + QLatin1Char('\n') + exported->text));
        QString why;
        QVERIFY2(agreesWithTape(*exported, 0.37, why), qPrintable(why + QLatin1Char('\n') + exported->text));
    }

    // Parameters keep the user's names and get the SI unit of their dimension; states are
    // in the element names.
    void parametersHaveUnitsAndUserNames()
    {
        auto exported = exportAndParse(QStringLiteral("projects/examples/rc-circuit.bgproj"));
        QVERIFY(exported);
        const auto& table = exported->compiled.system.parameters;
        int withUnit = 0;
        for (int i = 0; i < table.size(); ++i) {
            const QString name = io::modelicaName(table.parameter(i).name);
            const auto d = std::find_if(exported->model.declarations.begin(),
                exported->model.declarations.end(), [&](const mo::Declaration& d) { return d.name == name; });
            QVERIFY2(d != exported->model.declarations.end() && d->parameter, qPrintable(name));
            withUnit += d->unit.isEmpty() ? 0 : 1;
        }
        QVERIFY(withUnit > 0);
        QVERIFY2(exported->text.contains(QStringLiteral("'C1.q'(start")), qPrintable(exported->text));
        QVERIFY(exported->text.contains(QStringLiteral("der('C1.q') =")));
    }

    void theCliWritesTheSameText()
    {
        QTemporaryDir dir;
        const QString out = dir.filePath(QStringLiteral("rc.mo"));
        const QString project = test::sourcePath(QStringLiteral("projects/examples/rc-circuit.bgproj"));
        QProcess cli;
        cli.start(QStringLiteral(PAYNTER_CLI_PATH),
            { QStringLiteral("export-modelica"), project, QStringLiteral("--out"), out });
        QVERIFY(cli.waitForFinished(60000));
        QCOMPARE(cli.exitCode(), 0);
        QFile file(out);
        QVERIFY(file.open(QIODevice::ReadOnly));
        auto loaded = io::loadProjectFile(project);
        QVERIFY(loaded.ok());
        auto text = io::exportModelica(*loaded, {}, QFileInfo(project).absolutePath());
        QVERIFY(text.ok());
        QCOMPARE(QString::fromUtf8(file.readAll()), *text);

        // An unknown submodel is an error naming it; no file is written.
        const QString missing = dir.filePath(QStringLiteral("none.mo"));
        cli.start(QStringLiteral(PAYNTER_CLI_PATH),
            { QStringLiteral("export-modelica"), project, QStringLiteral("--model"), QStringLiteral("nosuch"),
                QStringLiteral("--out"), missing });
        QVERIFY(cli.waitForFinished(60000));
        QVERIFY(cli.exitCode() != 0);
        QVERIFY2(QString::fromUtf8(cli.readAllStandardError()).contains(QStringLiteral("nosuch")),
            "the error names the model");
        QVERIFY(!QFileInfo::exists(missing));
    }
};

QTEST_MAIN(TestModelicaExport)
#include "test_modelica_export.moc"
