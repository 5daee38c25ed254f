// The component library and the submodel parts of the file format: finding components,
// a missing file, the shipped mass-spring-damper and DC motor (alone, as instances, against
// closed forms), the "ports"/"submodels" sections (round trip, errors), and paynter-cli
// working with hierarchies (check, list, --set, parameters export/import).
#include "core/experiment/transient.h"
#include "core/io/library.h"
#include "core/io/parameter_csv.h"
#include "core/io/project_file.h"
#include "core/io/project_format.h"
#include "core/kinds/run_experiment.h"
#include "support/project_support.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace paynter;
using test::sourcePath;

namespace {

struct Run {
    int exitCode = -1;
    QString out;
    QString err;
};

Run cli(const QStringList& arguments)
{
    QProcess process;
    process.start(QStringLiteral(PAYNTER_CLI_PATH), arguments);
    if (!process.waitForFinished(120000))
        qFatal("paynter-cli did not finish");
    return { process.exitCode(), QString::fromUtf8(process.readAllStandardOutput()),
        QString::fromUtf8(process.readAllStandardError()) };
}

void writeFile(const QString& path, const QByteArray& bytes)
{
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size())
        qFatal("cannot write %s", qPrintable(path));
}

Project read(const QByteArray& json)
{
    auto project = io::readProject(json, QStringLiteral("test.bgproj"));
    if (!project)
        qFatal("%s", qPrintable(project.errorText()));
    return project.value();
}

QString readError(const QByteArray& json)
{
    const auto project = io::readProject(json, QStringLiteral("test.bgproj"));
    return project ? QString() : project.errorText();
}

ExperimentResult run(const Project& project, const QString& experiment, const QString& directory = {},
    const QMap<QString, QString>& overrides = {})
{
    const Experiment* e = project.experiment(experiment);
    if (!e)
        qFatal("no experiment %s", qPrintable(experiment));
    auto result = runExperiment(project, *e, overrides, nullptr, directory);
    if (!result)
        qFatal("%s", qPrintable(result.errorText()));
    return result.value();
}

const std::vector<double>& column(const ExperimentResult& r, const char* name)
{
    for (const auto& c : r.columns)
        if (c.name == QLatin1String(name))
            return c.values;
    qFatal("no column %s", name);
}

QString library(const char* file)
{
    return sourcePath(QStringLiteral("resources/library/") + QLatin1String(file));
}

// Two library mass-spring-dampers under one force, the second one stiffer and its spring
// preloaded, and a DC motor driving a friction load.
const QByteArray kAssembly = R"j({"formatVersion": 1, "name": "assembly",
    "parameters": [ { "name": "F0", "expression": "10", "unit": "N" }, { "name": "b_load", "expression": "2e-5", "unit": "N*m*s/rad" } ],
    "elements": [
      { "id": 1, "type": "step", "name": "force", "parameters": { "amplitude": "F0" } },
      { "id": 2, "type": "MSe", "name": "F", "inputs": [1] },
      { "id": 3, "type": "0", "name": "j" },
      { "id": 4, "type": "submodel", "name": "soft", "settings": { "library": "mass-spring-damper" } },
      { "id": 5, "type": "submodel", "name": "stiff", "settings": { "library": "mass-spring-damper" }, "parameters": { "k": "400" } },
      { "id": 6, "type": "constant", "name": "supply", "parameters": { "value": "6" } },
      { "id": 7, "type": "submodel", "name": "motor", "settings": { "library": "dc-motor" }, "inputs": [6] },
      { "id": 8, "type": "R", "name": "load", "parameters": { "R": "b_load" } },
      { "id": 9, "type": "gain", "name": "x_soft_mm", "parameters": { "k": "1000" }, "inputs": [4] } ],
    "bonds": [ { "id": 1, "from": { "element": 2 }, "to": { "element": 3 } },
               { "id": 2, "from": { "element": 3 }, "to": { "element": 4, "port": "flange" } },
               { "id": 3, "from": { "element": 3 }, "to": { "element": 5, "port": "flange" } },
               { "id": 4, "from": { "element": 7, "port": "shaft" }, "to": { "element": 8 } } ],
    "outputs": [ { "name": "x_soft", "quantity": "x_soft_mm" }, { "name": "x_stiff", "quantity": "stiff.x", "unit": "mm" },
                 { "name": "speed", "quantity": "motor.speed" }, { "name": "torque", "quantity": "load.e" } ],
    "experiments": [ { "name": "settle", "stop": 20, "outputInterval": 0.01, "solver": { "relTol": 1e-10, "absTol": 1e-12 } } ] })j";

} // namespace

class TestLibrary : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void searchPathStartsWhereTheReferenceIs()
    {
        const QStringList path = io::librarySearchPath(QStringLiteral("/some/project"));
        QCOMPARE(path.front(), QStringLiteral("/some/project"));
        QCOMPARE(path.back(), QDir::cleanPath(sourcePath(QStringLiteral("resources/library"))));
        const auto found
            = io::findLibraryComponent(QStringLiteral("mass-spring-damper"), QStringLiteral("/nonexistent"));
        QVERIFY2(found, qPrintable(found.errorText()));
        QCOMPARE(found->path, QFileInfo(library("mass-spring-damper.bgproj")).absoluteFilePath());
        QCOMPARE(found->project->ports.size(), std::size_t(2));
    }

    void missingOrInvalidComponentsAreClearErrors()
    {
        const Project p = read(R"j({"formatVersion": 1, "elements": [
            { "id": 1, "type": "submodel", "name": "pzt", "settings": { "library": "no-such-part" } } ] })j");
        auto flat = io::flattenProject(p, {}, QStringLiteral("/tmp/paynter-none"));
        QVERIFY(!flat);
        const QString message = flat.errorText();
        QVERIFY2(message.startsWith(
                     QStringLiteral("element 'pzt': library component 'no-such-part' not found; looked for "
                                    "/tmp/paynter-none/no-such-part.bgproj, ")),
            qPrintable(message));
        QVERIFY2(message.endsWith(
                     QDir::cleanPath(sourcePath(QStringLiteral("resources/library/no-such-part.bgproj")))),
            qPrintable(message));
        QCOMPARE(io::findLibraryComponent(QStringLiteral("../etc/passwd"), {}).errorText(),
            QStringLiteral("library component '../etc/passwd': not a valid name (letters, digits, '_', '-', "
                           "'.', no folders)"));
        // A component that does not read is reported with its path.
        QTemporaryDir dir;
        writeFile(dir.filePath(QStringLiteral("broken.bgproj")),
            R"j({"formatVersion": 1, "elements": [ { "id": 1 } ]})j");
        const auto broken = io::findLibraryComponent(QStringLiteral("broken"), dir.path());
        QVERIFY(!broken);
        QVERIFY2(
            broken.errorText().startsWith(QStringLiteral("library component 'broken' (%1): elements[0].type:")
                                              .arg(dir.filePath(QStringLiteral("broken.bgproj")))),
            qPrintable(broken.errorText()));
    }

    void theProjectsFolderComesFirst()
    {
        QTemporaryDir dir;
        QByteArray own
            = io::writeProject(*io::findLibraryComponent(QStringLiteral("mass-spring-damper"), {})->project);
        own.replace(R"j("expression": "100")j", R"j("expression": "1000")j");
        writeFile(dir.filePath(QStringLiteral("mass-spring-damper.bgproj")), own);
        const Project p = read(kAssembly);
        auto flat = io::flattenProject(p, {}, dir.path());
        QVERIFY2(flat, qPrintable(flat.errorText()));
        const auto k = std::find_if(flat->project.parameters.begin(), flat->project.parameters.end(),
            [](const auto& e) { return e.name == QLatin1String("soft.k"); });
        QCOMPARE(k->expression, QStringLiteral("1000"));
        QCOMPARE(flat->instances[0].source,
            QFileInfo(dir.filePath(QStringLiteral("mass-spring-damper.bgproj"))).absoluteFilePath());
    }

    // Components are parsed once and kept while their file holds the same bytes: an
    // unchanged file gives the same parsed project, an edited one (even to the same size, at
    // once) is read afresh, and a file that no longer reads is an error again.
    void anEditedComponentIsReadAfresh()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("mass-spring-damper.bgproj"));
        QByteArray own
            = io::writeProject(*io::findLibraryComponent(QStringLiteral("mass-spring-damper"), {})->project);
        own.replace(R"j("expression": "100")j", R"j("expression": "200")j");
        writeFile(path, own);
        const auto first = io::findLibraryComponent(QStringLiteral("mass-spring-damper"), dir.path());
        const auto again = io::findLibraryComponent(QStringLiteral("mass-spring-damper"), dir.path());
        QVERIFY(first && again);
        QCOMPARE(again->project.get(), first->project.get());
        const auto stiffness = [&](const QString& directory) {
            auto flat = io::flattenProject(read(kAssembly), {}, directory);
            if (!flat)
                qFatal("%s", qPrintable(flat.errorText()));
            const auto k = std::find_if(flat->project.parameters.begin(), flat->project.parameters.end(),
                [](const auto& e) { return e.name == QLatin1String("soft.k"); });
            return k->expression;
        };
        QCOMPARE(stiffness(dir.path()), QStringLiteral("200"));
        own.replace(R"j("expression": "200")j", R"j("expression": "300")j");
        writeFile(path, own);
        QCOMPARE(stiffness(dir.path()), QStringLiteral("300"));
        QVERIFY(io::findLibraryComponent(QStringLiteral("mass-spring-damper"), dir.path())->project
            != first->project);
        writeFile(path, R"j({"formatVersion": 1, "elements": [ { "id": 1 } ]})j");
        QVERIFY(!io::findLibraryComponent(QStringLiteral("mass-spring-damper"), dir.path()));
    }

    void massSpringDamperRingsDownAsTheClosedForm()
    {
        const Project p = test::loadExample(QStringLiteral("resources/library/mass-spring-damper.bgproj"));
        const ExperimentResult r = run(p, QStringLiteral("ring-down"));
        // x = x0 exp(-zeta w0 t) (cos wd t + zeta/sqrt(1-zeta^2) sin wd t), x0 = 10 mm, w0 = 10, zeta = 0.1.
        const double w0 = 10.0, zeta = 0.1, wd = w0 * std::sqrt(1 - zeta * zeta);
        const auto& x = column(r, "displacement");
        double worst = 0.0;
        for (std::size_t i = 0; i < r.independent.size(); ++i) {
            const double t = r.independent[i];
            const double exact = 10.0 * std::exp(-zeta * w0 * t)
                * (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t));
            worst = std::max(worst, std::abs(x[i] - exact));
        }
        QVERIFY2(worst < 1e-6, qPrintable(QString::number(worst))); // mm
    }

    void dcMotorStartsUpLikeTheExample()
    {
        const Project component = test::loadExample(QStringLiteral("resources/library/dc-motor.bgproj"));
        const Project example = test::loadExample(QStringLiteral("projects/examples/dc-motor.bgproj"));
        const ExperimentResult a = run(component, QStringLiteral("start-up"));
        const ExperimentResult b = run(example, QStringLiteral("start-up"));
        QCOMPARE(a.independent.size(), b.independent.size());
        double worst = 0.0;
        for (std::size_t i = 0; i < a.independent.size(); ++i)
            worst = std::max(worst, std::abs(column(a, "speed")[i] - column(b, "speed")[i]));
        QVERIFY2(worst < 1e-4, qPrintable(QString::number(worst))); // rad/s, of about 238 rad/s
        // Steady state: w = K U / (R_a b + K^2).
        const double K = 0.05, U = 12, Ra = 1, bf = 1e-5;
        QVERIFY(std::abs(column(a, "speed").back() - K * U / (Ra * bf + K * K)) < 1e-3);
    }

    void instancesOfLibraryComponentsWorkTogether()
    {
        const Project p = read(kAssembly);
        const ExperimentResult r = run(p, QStringLiteral("settle"), QStringLiteral("/nonexistent"));
        // Static deflections under 10 N (their oscillations have died away after 20 s).
        QVERIFY(std::abs(column(r, "x_soft").back() - 100.0) < 1e-4); // mm: 10 N / 100 N/m
        QVERIFY(std::abs(column(r, "x_stiff").back() - 25.0) < 1e-4); // mm: 10 N / 400 N/m
        // The motor at 6 V against its own and the load's friction: w = K U / (R_a (b + b_load) + K^2).
        const double K = 0.05, U = 6, Ra = 1, b = 1e-5 + 2e-5;
        const double w = K * U / (Ra * b + K * K);
        QVERIFY(std::abs(column(r, "speed").back() - w) < 1e-6 * w);
        QVERIFY(std::abs(column(r, "torque").back() - 2e-5 * w) < 1e-9); // the load's torque b_load*w
        // Without display units the columns carry the SI unit of their domain.
        QCOMPARE(r.columns[0].siUnit, QString()); // a gain's output: signals carry no unit
        QCOMPARE(r.columns[2].siUnit, QStringLiteral("rad/s")); // a sensor of a rotational flow
        QCOMPARE(r.columns[3].siUnit, QStringLiteral("N*m"));
    }

    void submodelSectionsRoundTrip()
    {
        Project p = read(kAssembly);
        p.ports = { { QStringLiteral("drive"), PortKind::Power, QStringLiteral("translation"),
                        QStringLiteral("j"), QString(), QStringLiteral("d") },
            { QStringLiteral("x"), PortKind::Output, QString(), QStringLiteral("x_soft_mm"), QString(),
                QString() } };
        SubmodelDefinition local;
        local.name = QStringLiteral("spring");
        local.description = QStringLiteral("a spring");
        local.parameters
            = { { QStringLiteral("k"), QStringLiteral("10"), QStringLiteral("N/m"), QString() } };
        local.parameters.front().tolerance = 0.1;
        Element junction;
        junction.id = ElementId { 1 };
        junction.kind = ElementKind::ZeroJunction;
        junction.name = QStringLiteral("j");
        Element c;
        c.id = ElementId { 2 };
        c.kind = ElementKind::C;
        c.name = QStringLiteral("c");
        c.parameters.insert(QStringLiteral("C"), QStringLiteral("1/k"));
        local.graph.elements = { { junction.id, junction }, { c.id, c } };
        local.graph.bonds.emplace(BondId { 1 },
            Bond { BondId { 1 }, QString(), { junction.id, QStringLiteral("p") },
                { c.id, QStringLiteral("p") } });
        local.ports = { { QStringLiteral("p"), PortKind::Power, QStringLiteral("translation"),
            QStringLiteral("j"), QString(), QString() } };
        p.submodels = { local };
        const QByteArray bytes = io::writeProject(p);
        const Project back = read(bytes);
        QVERIFY(back == p);
        QCOMPARE(io::writeProject(back), bytes);
        // A project without them writes neither key.
        const QJsonObject plain
            = QJsonDocument::fromJson(io::writeProject(read(R"j({"formatVersion": 1})j"))).object();
        QVERIFY(!plain.contains(QStringLiteral("ports")) && !plain.contains(QStringLiteral("submodels")));
    }

    void submodelSectionsReportErrorsWithPaths()
    {
        const auto withPorts = [](const char* ports) {
            return readError(
                QByteArray(
                    R"j({"formatVersion": 1, "elements": [ { "id": 1, "type": "0", "name": "j" } ], "ports": )j")
                + ports + "}");
        };
        QCOMPARE(withPorts(R"j([ { "name": "p", "kind": "power", "element": "nope" } ])j"),
            QStringLiteral("ports[0].element: no element is named 'nope'"));
        QCOMPARE(withPorts(R"j([ { "name": "p", "kind": "wire", "element": "j" } ])j"),
            QStringLiteral("ports[0].kind: unknown port kind 'wire'; expected power, input or output"));
        QCOMPARE(withPorts(R"j([ { "name": "p", "domain": "mechanical", "element": "j" } ])j"),
            QStringLiteral("ports[0].domain: unknown domain 'mechanical'; expected one of: electrical, "
                           "translation, rotation, hydraulic, "
                           "thermal, generic"));
        QCOMPARE(
            withPorts(R"j([ { "name": "p", "kind": "input", "domain": "electrical", "element": "j" } ])j"),
            QStringLiteral("ports[0].domain: only power ports have a domain"));
        QCOMPARE(withPorts(R"j([ { "name": "p", "element": "j" }, { "name": "p", "element": "j" } ])j"),
            QStringLiteral("ports[1].name: duplicate port name 'p'; port names must be unique"));
        QCOMPARE(withPorts(R"j([ { "name": "1p", "element": "j" } ])j"),
            QStringLiteral("ports[0].name: invalid port name '1p': expected an identifier"));
        QCOMPARE(
            readError(
                R"j({"formatVersion": 1, "submodels": [ { "name": "a", "elements": [ { "id": 1, "type": "Q", "name": "x" } ] },
                                                                 { "name": "a" }, { "name": "b", "submodels": [ { "name": "c" } ] } ] })j"),
            QStringLiteral("submodels[0].elements[0].type: unknown element type 'Q'; expected one of: Se, "
                           "Sf, MSe, MSf, C, I, R, TF, MTF, "
                           "GY, MGY, 0, 1, constant, step, ramp, sine, cycloidal, chirp, table, gain, sum, "
                           "product, integrator, sensor, "
                           "submodel\nsubmodels[1].name: duplicate submodel name 'a'; names must be "
                           "unique\nsubmodels[2].submodels: "
                           "submodel definitions do not nest; put 'c' in the project's \"submodels\""));
        QCOMPARE(
            readError(
                R"j({"formatVersion": 1, "elements": [ { "id": 1, "type": "submodel", "name": "s", "settings": { "definition": "a" } },
                                                               { "id": 2, "type": "Se", "name": "S" } ],
                               "bonds": [ { "id": 1, "from": { "element": 2 }, "to": { "element": 1 } } ] })j"),
            QStringLiteral("bonds[0].to.port: missing; element 's' (submodel) is a submodel instance, so the "
                           "port must be named"));
    }

    void cliChecksListsAndSetsHierarchies()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("assembly.bgproj"));
        writeFile(path, kAssembly);
        const Run checked = cli({ QStringLiteral("check"), path });
        QVERIFY2(checked.exitCode == 0, qPrintable(checked.err));
        QVERIFY2(checked.out.contains(QStringLiteral(": ok: ")), qPrintable(checked.out));

        const Run listed = cli({ QStringLiteral("list"), path });
        QCOMPARE(listed.exitCode, 0);
        QVERIFY2(listed.out.contains(QStringLiteral("instances:\n  soft: mass-spring-damper (library ")),
            qPrintable(listed.out));
        QVERIFY2(listed.out.contains(QStringLiteral("  stiff.k = 400 [N/m]  -> 400 N/m\n")),
            qPrintable(listed.out));
        QVERIFY2(
            listed.out.contains(QStringLiteral("  motor.La.I = L_a  -> 0.0005 H\n")), qPrintable(listed.out));
        const Run json = cli({ QStringLiteral("list"), path, QStringLiteral("--json") });
        const QJsonObject root = QJsonDocument::fromJson(json.out.toUtf8()).object();
        QCOMPARE(root.value(QStringLiteral("instances")).toArray().size(), 3);

        const Run set = cli({ QStringLiteral("run"), path, QStringLiteral("--set"),
            QStringLiteral("stiff.k=200"), QStringLiteral("--out"), dir.path() });
        QVERIFY2(set.exitCode == 0, qPrintable(set.err));
        QFile csv(dir.filePath(QStringLiteral("settle.csv")));
        QVERIFY(csv.open(QIODevice::ReadOnly));
        QCOMPARE(QString::fromUtf8(csv.readLine()).trimmed(),
            QStringLiteral("time [s],x_soft [SI],x_stiff [mm],speed [rad/s],torque [N*m]"));
        const QStringList last = QString::fromUtf8(csv.readAll())
                                     .split(QLatin1Char('\n'), Qt::SkipEmptyParts)
                                     .last()
                                     .split(QLatin1Char(','));
        QVERIFY(std::abs(last.at(2).toDouble() - 50.0) < 1e-4); // 10 N / 200 N/m

        // A unit error fails `check` and names the parameter, its expression and both dimensions.
        QByteArray wrong = kAssembly;
        wrong.replace(R"j("parameters": { "k": "400" })j", R"j("parameters": { "spring.C": "400*F0" })j");
        writeFile(path, wrong);
        const Run bad = cli({ QStringLiteral("check"), path });
        QCOMPARE(bad.exitCode, 1);
        QVERIFY2(
            bad.err.contains(path
                + QStringLiteral(": element 'stiff.spring': parameter C: expected m/N (translation), got N "
                                 "(expression '400*F0')")),
            qPrintable(bad.err));
    }

    void cliExportsAndImportsTheParameterTable()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("p.bgproj"));
        QFile::copy(library("mass-spring-damper.bgproj"), path);
        const Run exported = cli({ QStringLiteral("parameters"), QStringLiteral("export"), path });
        QCOMPARE(exported.exitCode, 0);
        QVERIFY2(exported.out.startsWith(QStringLiteral(
                     "name,expression,unit,description,tolerance,distribution\nm,1,kg,mass,,\n")),
            qPrintable(exported.out));
        const QString csv = dir.filePath(QStringLiteral("p.csv"));
        writeFile(csv, "name,expression,unit,tolerance\nk,250,N/m,5%\nextra,2*k,N/m,\n");
        const Run imported = cli({ QStringLiteral("parameters"), QStringLiteral("import"), path, csv });
        QVERIFY2(imported.exitCode == 0, qPrintable(imported.err));
        auto project = io::loadProjectFile(path);
        QVERIFY(project);
        QCOMPARE(project->parameters.size(), std::size_t(5));
        QCOMPARE(project->parameters[1].expression, QStringLiteral("250"));
        QCOMPARE(project->parameters[1].tolerance, 0.05);
        QCOMPARE(project->parameters[4].name, QStringLiteral("extra"));
        writeFile(csv, "name,expression\nk,\nq,(\n");
        const Run bad = cli({ QStringLiteral("parameters"), QStringLiteral("import"), path, csv });
        QCOMPARE(bad.exitCode, 1);
        QVERIFY2(bad.err.contains(csv + QStringLiteral(": row 2: expression: empty")), qPrintable(bad.err));
        QVERIFY2(bad.err.contains(csv + QStringLiteral(": row 3: expression '(': ")), qPrintable(bad.err));
    }
};

QTEST_GUILESS_MAIN(TestLibrary)
#include "test_library.moc"
