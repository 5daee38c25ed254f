// The HTML report (widgets/report/html_report, `paynter-cli report`, File > Export report):
// one well-formed XHTML file with no scripts or external references, the bond graph and the
// standard plot as inline SVG, every project parameter with its SI value, every metric of the
// run with its value, the solver settings and statistics, and the messages.
#include "core/io/project_file.h"
#include "core/kinds/run_experiment.h"
#include "support/project_support.h"
#include "widgets/editor/editor_window.h"
#include "widgets/report/html_report.h"

#include <QAction>
#include <QProcess>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QXmlStreamReader>

#include <cmath>

using namespace paynter;

namespace {

struct Parsed {
    QString error;
    int svgs = 0;
    QStringList cells; // text of every <td>
    QStringList references; // src= and href= attributes
    QStringList svgText; // text drawn in the SVGs
    bool script = false;
};

Parsed parse(const QByteArray& html)
{
    Parsed p;
    QXmlStreamReader xml(html);
    int inSvg = 0;
    while (!xml.atEnd()) {
        const auto token = xml.readNext();
        if (token == QXmlStreamReader::StartElement) {
            const QString name = xml.name().toString();
            if (name == QLatin1String("svg")) {
                if (inSvg == 0)
                    ++p.svgs;
                ++inSvg;
            }
            if (name == QLatin1String("script"))
                p.script = true;
            for (const auto& a : xml.attributes())
                if (a.name() == QLatin1String("src") || a.name() == QLatin1String("href"))
                    p.references << a.value().toString();
            if (name == QLatin1String("td"))
                p.cells << xml.readElementText(QXmlStreamReader::IncludeChildElements);
            else if (name == QLatin1String("text") && inSvg > 0)
                p.svgText << xml.readElementText(QXmlStreamReader::IncludeChildElements).trimmed();
        } else if (token == QXmlStreamReader::EndElement && xml.name() == QLatin1String("svg")) {
            --inSvg;
        }
    }
    if (xml.hasError())
        p.error = QStringLiteral("line %1: %2").arg(xml.lineNumber()).arg(xml.errorString());
    return p;
}

QString number(double v)
{
    return QString::number(v, 'g', 10);
}

} // namespace

class TestHtmlReport : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void aSelfContainedReportOfARun()
    {
        // The step response has metrics (overshoot, settling time, ...).
        const QString path = test::sourcePath(QStringLiteral("projects/examples/mass-spring-damper.bgproj"));
        const Project project
            = test::loadExample(QStringLiteral("projects/examples/mass-spring-damper.bgproj"));
        const Experiment& experiment = *project.experiment(QStringLiteral("step"));
        auto result = runExperiment(project, experiment, {}, nullptr, QFileInfo(path).absolutePath());
        QVERIFY2(result.ok(), qPrintable(result.errorText()));
        QVERIFY(!result->metrics.isEmpty());
        auto html
            = widgets::htmlReport({ project, path, experiment, *result, QStringLiteral("Paynter test") });
        QVERIFY2(html.ok(), qPrintable(html.errorText()));
        const Parsed p = parse(*html);
        QVERIFY2(p.error.isEmpty(), qPrintable(p.error));
        QCOMPARE(p.svgs, 2); // the bond graph and the plot
        QVERIFY(!p.script);
        QVERIFY2(p.references.isEmpty(), qPrintable(p.references.join(QLatin1Char(' '))));
        // The diagram names the elements, as the editor draws them.
        QVERIFY2(p.svgText.join(QLatin1Char(' ')).contains(QStringLiteral("spring")),
            qPrintable(p.svgText.join(QLatin1Char(' '))));
        auto model = CompiledModel::build(project);
        QVERIFY(model.ok());
        for (const params::Parameter& parameter : project.parameters) {
            QVERIFY2(p.cells.contains(parameter.name), qPrintable(parameter.name));
            const double si
                = model->system.parameters.value(model->system.parameters.indexOf(parameter.name));
            QVERIFY2(std::any_of(p.cells.begin(), p.cells.end(),
                         [&](const QString& c) { return c.startsWith(number(si)); }),
                qPrintable(QStringLiteral("%1 = %2").arg(parameter.name, number(si))));
        }
        for (const Metric& metric : result->metrics) {
            QVERIFY2(p.cells.contains(metric.name), qPrintable(metric.name));
            QVERIFY2(p.cells.contains(std::isfinite(metric.value)
                             ? QStringLiteral("%1 %2").arg(number(metric.value), metric.unit).trimmed()
                             : QStringLiteral("-")),
                qPrintable(metric.name));
        }
        QVERIFY(!p.cells.contains(QStringLiteral("nan")));
        QVERIFY(p.cells.contains(QStringLiteral("%1, %2").arg(
            number(experiment.solver.relTol), number(experiment.solver.absTol))));
        QVERIFY(p.cells.contains(methodName(experiment.solver.method)));
    }

    void metricsReadInTheirDisplayUnitsBesideSi()
    {
        // The flagship's stroke as the run panel shows it, 289.8 um, and in SI beside it.
        const QString path = test::sourcePath(QStringLiteral("projects/piezo-platform.bgproj"));
        const Project project = test::loadExample(QStringLiteral("projects/piezo-platform.bgproj"));
        const Experiment& experiment = *project.experiment(QStringLiteral("travel-x"));
        auto result = runExperiment(project, experiment, {}, nullptr, QFileInfo(path).absolutePath());
        QVERIFY2(result.ok(), qPrintable(result.errorText()));
        auto html
            = widgets::htmlReport({ project, path, experiment, *result, QStringLiteral("Paynter test") });
        QVERIFY2(html.ok(), qPrintable(html.errorText()));
        const Parsed p = parse(*html);
        const Metric* stroke = result->metrics.find(QStringLiteral("stroke"));
        QVERIFY(stroke);
        const int row = static_cast<int>(p.cells.indexOf(QStringLiteral("stroke")));
        QVERIFY(row >= 0 && row + 2 < p.cells.size());
        QVERIFY2(p.cells[row + 1].startsWith(QStringLiteral("289.8"))
                && p.cells[row + 1].endsWith(QStringLiteral(" um")),
            qPrintable(p.cells[row + 1]));
        QCOMPARE(p.cells[row + 2], QStringLiteral("%1 m").arg(number(stroke->value)));
    }

    void theCliWritesAReport()
    {
        QTemporaryDir dir;
        const QString out = dir.filePath(QStringLiteral("report.html"));
        QProcess cli;
        cli.start(QStringLiteral(PAYNTER_CLI_PATH),
            { QStringLiteral("report"),
                test::sourcePath(QStringLiteral("projects/examples/mass-spring-damper.bgproj")),
                QStringLiteral("--experiment"), QStringLiteral("step"), QStringLiteral("--out"), out });
        QVERIFY(cli.waitForFinished(120000));
        QVERIFY2(cli.exitCode() == 0, cli.readAllStandardError().constData());
        QFile file(out);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const Parsed p = parse(file.readAll());
        QVERIFY2(p.error.isEmpty(), qPrintable(p.error));
        QCOMPARE(p.svgs, 2);

        cli.start(QStringLiteral(PAYNTER_CLI_PATH),
            { QStringLiteral("report"),
                test::sourcePath(QStringLiteral("projects/examples/rc-circuit.bgproj")),
                QStringLiteral("--experiment"), QStringLiteral("nosuch"), QStringLiteral("--out"), out });
        QVERIFY(cli.waitForFinished(60000));
        QVERIFY(cli.exitCode() != 0);
        QVERIFY(QString::fromUtf8(cli.readAllStandardError()).contains(QStringLiteral("nosuch")));
    }

    void theEditorExportsTheLastRun()
    {
        QTemporaryDir dir;
        const QString project = dir.filePath(QStringLiteral("rc.bgproj"));
        QVERIFY(
            QFile::copy(test::sourcePath(QStringLiteral("projects/examples/rc-circuit.bgproj")), project));
        QFile::setPermissions(project, QFile::ReadOwner | QFile::WriteOwner);
        widgets::EditorWindow window;
        QVERIFY(window.openProject(project));
        const QString out = dir.filePath(QStringLiteral("rc.html"));
        window.setSaveFileChooser([&](const QString&, const QString&, const QString&) { return out; });
        auto* action = window.findChild<QAction*>(QStringLiteral("report"));
        QVERIFY(action);
        action->trigger(); // nothing run yet: a message, no file
        QVERIFY(!QFileInfo::exists(out));
        QVERIFY(window.messages().contains(QStringLiteral("Run an experiment first")));
        QSignalSpy finished(&window, &widgets::EditorWindow::runFinished);
        QVERIFY(window.runExperiment(QStringLiteral("charge")));
        QVERIFY(finished.wait(60000) && finished.first().first().toBool());
        action->trigger();
        QFile file(out);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const Parsed p = parse(file.readAll());
        QVERIFY2(p.error.isEmpty(), qPrintable(p.error));
        QCOMPARE(p.svgs, 2);
    }
};

QTEST_MAIN(TestHtmlReport)
#include "test_html_report.moc"
