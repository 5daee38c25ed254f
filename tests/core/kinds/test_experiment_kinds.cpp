// The table of experiment kinds: complete, consistent with what the kinds' readers accept,
// and `checkExperiment` finds what a run would refuse, with the run's words and locations.
#include "core/analysis/plot_spec.h"
#include "core/kinds/experiment_kinds.h"
#include "core/kinds/run_experiment.h"

#include "core/analysis/study_projects.h"

#include <QSet>
#include <QTest>

#include <complex>

using namespace paynter;

namespace {

Project withExperiment(const QString& json)
{
    return test::massSpringDamperProject(json);
}

const Experiment& last(const Project& project)
{
    return project.experiments.back();
}

QStringList errorTexts(const Diagnostics& diagnostics)
{
    QStringList texts;
    for (const Diagnostic& d : diagnostics)
        if (d.severity == Severity::Error)
            texts << d.toString();
    return texts;
}

Diagnostics check(const Project& project, const Experiment& experiment)
{
    return checkExperiment(kinds::RunContext { project }, experiment);
}

// Every kind with a minimal valid "analysis" on the mass-spring-damper.
const QMap<QString, QString>& validSettings()
{
    static const QMap<QString, QString> settings {
        { "transient", "{}" },
        { "linear", R"({ "inputs": ["force"] })" },
        { "sweep_response", R"({ "input": "force", "f_start": 0.5, "f_stop": 5, "duration": 2 })" },
        { "parameter_sweep",
            R"({ "experiment": "step", "parameters": [ { "name": "k", "values": [100, 200] } ] })" },
        { "monte_carlo",
            R"({ "experiment": "step", "samples": 2, "parameters": [ { "name": "k", "tolerance": "10%" } ] })" },
        { "workspace", R"({ "axes": [ { "axis": "x", "experiment": "step", "metric": "peak" } ] })" },
        { "sensitivity", R"({ "experiment": "step" })" },
        { "variants",
            R"({ "experiment": "step", "variants": [ { "name": "stiff", "parameters": { "k": "200" } } ] })" },
        { "fit",
            R"({ "experiment": "step", "output": "displacement", "data": "measured.csv", "parameters": [ { "name": "k" } ] })" },
    };
    return settings;
}

} // namespace

class TestExperimentKinds : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void everyKindIsComplete()
    {
        QSet<QString> names;
        for (const kinds::ExperimentKind& kind : kinds::experimentKinds()) {
            QVERIFY2(!names.contains(kind.name), qPrintable(kind.name));
            names.insert(kind.name);
            QVERIFY2(!kind.title.isEmpty() && !kind.description.isEmpty(), qPrintable(kind.name));
            QVERIFY2(kind.check && kind.run && kind.plot, qPrintable(kind.name));
            QCOMPARE(kinds::findExperimentKind(kind.name), &kind);
            QSet<QString> keys;
            for (const kinds::SettingField& field : kind.settings) {
                QVERIFY2(!keys.contains(field.key), qPrintable(kind.name + QLatin1Char('.') + field.key));
                keys.insert(field.key);
                QVERIFY2(!field.help.isEmpty(), qPrintable(kind.name + QLatin1Char('.') + field.key));
                QCOMPARE(field.type == kinds::SettingType::Records, !field.items.empty());
                QCOMPARE(field.type == kinds::SettingType::Choice, !field.choices.isEmpty());
            }
            QVERIFY2(validSettings().contains(kind.name),
                qPrintable(kind.name + QStringLiteral(" has no test settings")));
        }
        QCOMPARE(kinds::findExperimentKind(QStringLiteral("nonsense")), nullptr);
        QCOMPARE(
            kinds::experimentKindNames().size(), static_cast<qsizetype>(kinds::experimentKinds().size()));
    }

    // The readers warn about exactly the keys the table does not list: a key of the table is
    // never "unknown", and any other key is.
    void readersAcceptTheTableKeysAndWarnAboutOthers()
    {
        for (const kinds::ExperimentKind& kind : kinds::experimentKinds()) {
            if (kind.settings.empty())
                continue;
            QJsonObject analysis
                = QJsonDocument::fromJson(validSettings().value(kind.name).toUtf8()).object();
            analysis.insert(QStringLiteral("bogus_key"), 1);
            const Project project
                = withExperiment(QStringLiteral(R"({ "name": "probe", "kind": "%1" })").arg(kind.name));
            Experiment probe = last(project);
            probe.analysis = analysis;
            bool warned = false;
            for (const Diagnostic& d : check(project, probe)) {
                if (d.location.endsWith(QLatin1String("analysis.bogus_key")))
                    warned = d.severity == Severity::Warning;
                for (const kinds::SettingField& field : kind.settings)
                    QVERIFY2(!d.location.endsWith(QStringLiteral("analysis.") + field.key)
                            || !d.message.contains(QLatin1String("unknown")),
                        qPrintable(d.toString()));
            }
            QVERIFY2(warned, qPrintable(kind.name));
        }
    }

    void validSettingsCheckWithoutErrors()
    {
        for (auto it = validSettings().begin(); it != validSettings().end(); ++it) {
            if (it.key() == QLatin1String("fit"))
                continue; // needs its data file, below
            const Project project = withExperiment(QStringLiteral(
                R"({ "name": "probe", "kind": "%1", "stop": 3, "outputInterval": 0.01, "analysis": %2 })")
                                                       .arg(it.key(), it.value()));
            const Diagnostics found = check(project, last(project));
            QVERIFY2(!found.hasErrors(), qPrintable(it.key() + QStringLiteral(": ") + found.toString()));
        }
    }

    // What `run` refuses before computing, `check` reports with the same text and location.
    void checkReportsWhatRunRefuses_data()
    {
        QTest::addColumn<QString>("experiment");
        QTest::addColumn<QString>("expected"); // a part of the first error
        QTest::newRow("sweep range typo")
            << R"({ "name": "load", "kind": "parameter_sweep", "analysis": { "experiment": "step",
            "parameters": [ { "name": "k", "form": 50, "to": 200, "points": 4 } ] } })"
            << "analysis.parameters[0].from";
        QTest::newRow("linear points of 1")
            << R"({ "name": "bode", "kind": "linear", "analysis": { "inputs": ["force"], "points": 1 } })"
            << "analysis.points";
        QTest::newRow("missing child")
            << R"({ "name": "load", "kind": "parameter_sweep", "analysis": { "experiment": "stpe",
            "parameters": [ { "name": "k", "values": [1, 2] } ] } })"
            << "analysis.experiment";
        QTest::newRow("unknown parameter")
            << R"({ "name": "load", "kind": "parameter_sweep", "analysis": { "experiment": "step",
            "parameters": [ { "name": "kk", "values": [1, 2] } ] } })"
            << "analysis.parameters[0].name";
        QTest::newRow("unknown kind") << R"({ "name": "x", "kind": "transeint" })"
                                      << "unknown experiment kind 'transeint'";
        QTest::newRow("unknown output")
            << R"({ "name": "x", "kind": "transient", "outputs": ["displacment"] })"
            << "unknown output 'displacment'";
        QTest::newRow("bad metric")
            << R"({ "name": "x", "kind": "transient", "metrics": [ { "name": "s", "kind": "strok", "output": "displacement" } ] })"
            << "metric 's'";
        QTest::newRow("workspace child")
            << R"({ "name": "reach", "kind": "workspace", "analysis": { "axes": [ { "axis": "x", "experiment": "none" } ] } })"
            << "analysis.axes[0].experiment";
        QTest::newRow("variants child")
            << R"({ "name": "cmp", "kind": "variants", "analysis": { "experiment": "none", "variants": [ { "name": "a" } ] } })"
            << "analysis.experiment";
        QTest::newRow("monte carlo samples")
            << R"({ "name": "mc", "kind": "monte_carlo", "analysis": { "experiment": "step", "samples": 0 } })"
            << "analysis.samples";
        QTest::newRow("sweep_response input")
            << R"({ "name": "sw", "kind": "sweep_response", "analysis": { "input": "nothing" } })"
            << "analysis.input";
        QTest::newRow("frequencies not increasing")
            << R"({ "name": "bode", "kind": "linear", "analysis": { "inputs": ["force"], "frequencies": [10, 5] } })"
            << "analysis.frequencies[1]";
    }

    void checkReportsWhatRunRefuses()
    {
        QFETCH(QString, experiment);
        QFETCH(QString, expected);
        const Project project = withExperiment(experiment);
        const QStringList checked = errorTexts(check(project, last(project)));
        QVERIFY2(!checked.isEmpty(), "check found nothing");
        QVERIFY2(
            checked.join(QLatin1Char('\n')).contains(expected), qPrintable(checked.join(QLatin1Char('\n'))));
        const auto ran = runExperiment(project, last(project));
        QVERIFY(!ran);
        QCOMPARE(checked, errorTexts(ran.errors()));
    }

    // Explicit frequencies of a linear analysis: |H| of the mass-spring-damper x/F at exactly
    // those points, against the closed form 1/|k - m w^2 + j b w| (tolerance 1e-9 relative).
    void linearAtExplicitFrequencies()
    {
        const Project project = withExperiment(QStringLiteral(
            R"({ "name": "bode", "kind": "linear", "outputs": ["displacement"], "analysis": { "inputs": [{ "name": "force", "unit": "N" }], "frequencies": [0.3, 1.5915494309189535, 7, 40] } })"));
        auto result = runExperiment(project, last(project));
        QVERIFY2(result, qPrintable(result.errorText()));
        const std::vector<double> expected { 0.3, 1.5915494309189535, 7, 40 };
        QCOMPARE(result->independent, expected);
        const auto& magnitude = result->columns.front(); // |H| in mm/N
        QCOMPARE(magnitude.values.size(), expected.size());
        for (std::size_t i = 0; i < expected.size(); ++i) {
            const double w = 2 * M_PI * expected[i];
            const double exact = 1e3 / std::abs(std::complex<double>(100.0 - w * w, 2.0 * w));
            QVERIFY2(std::abs(magnitude.values[i] - exact) <= 1e-9 * exact,
                qPrintable(
                    QStringLiteral("%1 Hz: %2 vs %3").arg(expected[i]).arg(magnitude.values[i]).arg(exact)));
        }
    }

    // A grid bound given as an expression over the parameters: "fmin": "f0/10" with f0 the
    // undamped natural frequency sqrt(k/m)/(2 pi) of the mass-spring-damper.
    void gridBoundsAreExpressions()
    {
        const Project project = withExperiment(QStringLiteral(
            R"({ "name": "bode", "kind": "linear", "parameters": { "F0": "10" }, "outputs": ["displacement"],
                 "analysis": { "inputs": ["force"], "fmin": "sqrt(k/m)/(2*pi)/10", "fmax": "sqrt(k/m)/(2*pi)*10", "points": 5 } })"));
        auto result = runExperiment(project, last(project));
        QVERIFY2(result, qPrintable(result.errorText()));
        const double f0 = 10.0 / (2 * M_PI);
        QVERIFY(std::abs(result->independent.front() - f0 / 10) <= 1e-12 * f0);
        QVERIFY(std::abs(result->independent.back() - f0 * 10) <= 1e-12 * f0);

        const Project broken = withExperiment(QStringLiteral(
            R"({ "name": "bode", "kind": "linear", "analysis": { "inputs": ["force"], "fmin": "k/", "fmax": "-k" } })"));
        const QStringList checked = errorTexts(check(broken, last(broken)));
        QVERIFY2(checked.size() == 2 && checked[0].contains(QLatin1String("analysis.fmin"))
                && checked[1].contains(QLatin1String("analysis.fmax")),
            qPrintable(checked.join(QLatin1Char('\n'))));
        QCOMPARE(checked, errorTexts(runExperiment(broken, last(broken)).errors()));
    }

    // The standard plot comes from the kind's entry: a linear result gets Bode panels.
    void standardPlotFollowsTheTable()
    {
        const Project project = withExperiment(QStringLiteral(
            R"({ "name": "bode", "kind": "linear", "outputs": ["displacement"], "analysis": { "inputs": ["force"], "points": 20 } })"));
        auto result = runExperiment(project, last(project));
        QVERIFY2(result, qPrintable(result.errorText()));
        const analysis::PlotSpec spec = analysis::standardPlot(result.value());
        QCOMPARE(spec.panels.size(), std::size_t(2));
        QVERIFY(spec.panels[0].x.log);
    }
};

QTEST_GUILESS_MAIN(TestExperimentKinds)
#include "test_experiment_kinds.moc"
