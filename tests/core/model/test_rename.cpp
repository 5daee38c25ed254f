// Renaming keeps the model working: a rename in the Document rewrites every reference
// (outputs, expressions, overrides, study settings) as one edit, refuses a taken or invalid
// name with the reason, and renaming back restores the project and its saved bytes exactly.
#include "core/experiment/compiled_model.h"
#include "core/experiment/transient.h"
#include "core/io/project_file.h"
#include "core/kinds/run_experiment.h"
#include "core/model/document.h"
#include "core/model/rename.h"
#include "core/parameters/parameter_table.h"
#include "support/testsupport.h"

#include <QDirIterator>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

using namespace paynter;

namespace {

QByteArray readAll(const QString& path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

// The RC example with a study and an override that name the capacitor `--set` style.
Project rcWithStudies()
{
    Project p = io::loadProjectFile(test::sourcePath(QStringLiteral("projects/examples/rc-circuit.bgproj")))
                    .value();
    Experiment doubled = *p.experiment(QStringLiteral("charge"));
    doubled.name = QStringLiteral("charge-2C");
    doubled.parameters.insert(QStringLiteral("C1.C"), QStringLiteral("2*C"));
    doubled.outputs = QStringList { QStringLiteral("v_C") };
    p.experiments.push_back(doubled);
    Experiment sweep;
    sweep.name = QStringLiteral("sweep-C");
    sweep.kind = QStringLiteral("parameter_sweep");
    sweep.analysis = QJsonObject { { QStringLiteral("experiment"), QStringLiteral("charge") },
        { QStringLiteral("parameters"),
            QJsonArray { QJsonObject { { QStringLiteral("name"), QStringLiteral("C1.C") },
                { QStringLiteral("values"), QJsonArray { 0.5, 1.0 } } } } } };
    p.experiments.push_back(sweep);
    return p;
}

std::vector<double> column(const ExperimentResult& result, const QString& name)
{
    for (const OutputColumn& c : result.columns)
        if (c.name == name)
            return c.values;
    return {};
}

std::vector<double> parameterValues(const Project& p)
{
    const auto table = params::ParameterTable::build(p.parameters);
    std::vector<double> values;
    if (table)
        for (std::size_t i = 0; i < p.parameters.size(); ++i)
            values.push_back(table->value(i));
    return values;
}

bool mentionsToken(const QString& text, const QString& name)
{
    return QRegularExpression(QStringLiteral("(^|[^A-Za-z0-9_.])%1($|[^A-Za-z0-9_.])").arg(name))
        .match(text)
        .hasMatch();
}

// Every .bgproj shipped in projects/.
QStringList shippedProjects()
{
    QStringList paths;
    QDirIterator it(test::sourcePath(QStringLiteral("projects")), { QStringLiteral("*.bgproj") }, QDir::Files,
        QDirIterator::Subdirectories);
    while (it.hasNext())
        paths << it.next();
    paths.sort();
    return paths;
}

// Renames every element of the main graph and every global parameter (`x` -> `x_renamed`),
// one rename at a time as the editor does; the first refusal is returned.
Result<Project> renameEverything(Project project)
{
    std::vector<ElementId> ids;
    for (const auto& [id, element] : project.graph.elements)
        ids.push_back(id);
    for (const ElementId id : ids) {
        auto next = renameElement(project, id, project.graph.element(id)->name + QStringLiteral("_renamed"));
        if (!next)
            return next;
        project = std::move(next).value();
    }
    QStringList names;
    for (const auto& p : project.parameters)
        names << p.name;
    for (const QString& name : names) {
        auto next = renameParameter(project, name, name + QStringLiteral("_renamed"));
        if (!next)
            return next;
        project = std::move(next).value();
    }
    return project;
}

void compareRuns(
    const Result<ExperimentResult>& old, const Result<ExperimentResult>& renamed, const QString& what)
{
    QVERIFY2(old, qPrintable(what + QStringLiteral(": ") + old.errorText()));
    QVERIFY2(renamed, qPrintable(what + QStringLiteral(" renamed: ") + renamed.errorText()));
    QCOMPARE(renamed->independent, old->independent);
    // Metrics of studies are named after parameters (`k.stderr`, `S.damping.k`): the same
    // values under the renamed names, in the same order (the suffix keeps it).
    QCOMPARE(renamed->metrics.size(), old->metrics.size());
    for (auto o = old->metrics.begin(), r = renamed->metrics.begin(); o != old->metrics.end(); ++o, ++r) {
        QVERIFY2(r->value == o->value || (std::isnan(r->value) && std::isnan(o->value)), qPrintable(o->name));
        QCOMPARE(r->unit, o->unit);
        QCOMPARE(r->displayUnit, o->displayUnit);
    }
    QCOMPARE(renamed->columns.size(), old->columns.size());
    for (std::size_t i = 0; i < old->columns.size(); ++i)
        QCOMPARE(renamed->columns[i].values, old->columns[i].values);
}

} // namespace

class TestRename : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void elementRenameKeepsTheRcExampleRunning()
    {
        const Project before = rcWithStudies();
        Document document(before);
        QSignalSpy changed(&document, &Document::modelChanged);
        const ElementId c1 = before.graph.elementByName(QStringLiteral("C1"))->id;
        QVERIFY(document.renameElement(c1, QStringLiteral("cap")).empty());
        QCOMPARE(changed.count(), 1); // one edit
        const Project& after = document.project();
        QCOMPARE(after.graph.element(c1)->name, QStringLiteral("cap"));
        QCOMPARE(after.outputs[0].quantity, QStringLiteral("cap.e"));
        QCOMPARE(after.experiment(QStringLiteral("charge-2C"))->parameters.value(QStringLiteral("cap.C")),
            QStringLiteral("2*C"));
        QCOMPARE(after.experiment(QStringLiteral("sweep-C"))
                     ->analysis[QStringLiteral("parameters")][0][QStringLiteral("name")]
                     .toString(),
            QStringLiteral("cap.C"));

        // Every experiment runs and gives the same numbers to the last bit.
        for (const Experiment& e : before.experiments) {
            auto old = runExperiment(before, e);
            auto renamed = runExperiment(after, *after.experiment(e.name));
            QVERIFY2(old, qPrintable(old.errorText()));
            QVERIFY2(renamed, qPrintable(renamed.errorText()));
            QCOMPARE(renamed->independent, old->independent);
            QCOMPARE(renamed->metrics, old->metrics);
            QCOMPARE(renamed->columns.size(), old->columns.size());
            for (std::size_t i = 0; i < old->columns.size(); ++i)
                QCOMPARE(renamed->columns[i].values, old->columns[i].values);
        }
        // And the numbers are right: v_C(5 s) = V0 (1 - exp(-t/RC)), RC = 1 s (relTol 1e-8).
        const auto charge = runExperiment(after, *after.experiment(QStringLiteral("charge")));
        QVERIFY(test::closeRelative(
            column(*charge, QStringLiteral("v_C")).back(), 5.0 * (1.0 - std::exp(-5.0)), 1e-6));
        const auto doubled = runExperiment(after, *after.experiment(QStringLiteral("charge-2C")));
        QVERIFY(test::closeRelative(
            column(*doubled, QStringLiteral("v_C")).back(), 5.0 * (1.0 - std::exp(-2.5)), 1e-6));

        // Renaming back is the exact inverse.
        QVERIFY(document.renameElement(c1, QStringLiteral("C1")).empty());
        QCOMPARE(document.project(), before);
    }

    void parameterRenameInTheFlagship()
    {
        const QString path = test::sourcePath(QStringLiteral("projects/piezo-platform.bgproj"));
        const Project before = io::loadProjectFile(path).value();
        Document document(before);
        // k_out: used in expressions, element parameters and variants' override keys.
        QVERIFY(document.renameParameter(QStringLiteral("k_out"), QStringLiteral("k_bridge_out")).empty());
        // m_load: the parameter a sweep varies.
        QVERIFY(document.renameParameter(QStringLiteral("m_load"), QStringLiteral("m_payload")).empty());
        const Project& after = document.project();
        QCOMPARE(parameterValues(after), parameterValues(before));
        QVERIFY(!parameterValues(after).empty());
        const QByteArray text = io::writeProject(after);
        for (const QString& old : { QStringLiteral("k_out"), QStringLiteral("m_load") })
            for (const auto& p : after.parameters)
                QVERIFY2(!mentionsToken(p.expression, old), qPrintable(p.expression));
        const Experiment* sweep = after.experiment(QStringLiteral("load-z"));
        QVERIFY(sweep);
        QCOMPARE(sweep->analysis[QStringLiteral("parameters")][0][QStringLiteral("name")].toString(),
            QStringLiteral("m_payload"));
        const Experiment* variants = after.experiment(QStringLiteral("readings-x"));
        bool keyRenamed = false;
        for (const QJsonValue& v : variants->analysis[QStringLiteral("variants")].toArray()) {
            const QJsonObject overrides = v[QStringLiteral("parameters")].toObject();
            QVERIFY(!overrides.contains(QStringLiteral("k_out")));
            keyRenamed = keyRenamed || overrides.contains(QStringLiteral("k_bridge_out"));
            // An instance's own k_out is another parameter: untouched.
            if (!overrides.isEmpty())
                QVERIFY(overrides.contains(QStringLiteral("bridge_I.k_out"))
                    || overrides.contains(QStringLiteral("bridge_Z.k_out"))
                    || overrides.contains(QStringLiteral("pzt_I.C_p")));
        }
        QVERIFY(keyRenamed);
        // The model builds and evaluates as before: the z-axis load point's static deflection.
        const Experiment& point = *after.experiment(QStringLiteral("load-z-point"));
        auto old = runExperiment(before, *before.experiment(point.name), {}, nullptr,
            test::sourcePath(QStringLiteral("projects")));
        auto renamed = runExperiment(after, point, {}, nullptr, test::sourcePath(QStringLiteral("projects")));
        QVERIFY2(renamed, qPrintable(renamed.errorText()));
        QCOMPARE(renamed->metrics, old->metrics);
    }

    // Every element and parameter of every shipped project renamed: every experiment's model
    // still compiles with the same parameter values, and the experiments run with the same
    // numbers to the last bit (all of the examples'; the flagship's linear ones, its
    // transients take minutes).
    void everyShippedProjectKeepsWorking()
    {
        const QStringList paths = shippedProjects();
        QVERIFY(paths.size() >= 7);
        for (const QString& path : paths) {
            const Project before = io::loadProjectFile(path).value();
            const auto after = renameEverything(before);
            QVERIFY2(after, qPrintable(path + QStringLiteral(": ") + after.errorText()));
            QCOMPARE(parameterValues(*after), parameterValues(before));
            const QString directory = QFileInfo(path).absolutePath();
            const bool flagship = path.endsWith(QStringLiteral("piezo-platform.bgproj"));
            for (const Experiment& e : before.experiments) {
                const QString what
                    = QStringLiteral("%1: experiment '%2'").arg(QFileInfo(path).fileName(), e.name);
                const Experiment& renamed = *after->experiment(e.name);
                auto oldModel = CompiledModel::build(before, e.parameters, e.model, directory);
                auto newModel = CompiledModel::build(*after, renamed.parameters, renamed.model, directory);
                // Some experiments only compile inside their study (their overrides name a
                // child's parameters): then the renamed one must fail in the same way.
                QCOMPARE(newModel.ok(), oldModel.ok());
                if (!oldModel)
                    continue;
                QCOMPARE(newModel->system.equations.size(), oldModel->system.equations.size());
                QCOMPARE(newModel->system.parameters.values(), oldModel->system.parameters.values());
                if (flagship && e.kind != QLatin1String("linear"))
                    continue;
                compareRuns(runExperiment(before, e, {}, nullptr, directory),
                    runExperiment(*after, renamed, {}, nullptr, directory), what);
            }
        }
    }

    void refusesWithTheReason()
    {
        const Project p = rcWithStudies();
        Document document(p);
        QSignalSpy changed(&document, &Document::modelChanged);
        const ElementId c1 = p.graph.elementByName(QStringLiteral("C1"))->id;
        Diagnostics refused = document.renameElement(c1, QStringLiteral("R1"));
        QVERIFY(refused.hasErrors());
        QVERIFY2(refused.items().front().message.contains(QStringLiteral("another element is called 'R1'")),
            qPrintable(refused.items().front().message));
        QCOMPARE(refused.items().front().location, QStringLiteral("element 'C1'"));
        QVERIFY(document.renameElement(c1, QStringLiteral("1cap"))
                    .items()
                    .front()
                    .message.contains(QStringLiteral("invalid name")));
        QVERIFY(document.renameElement(c1, QString()).hasErrors());
        QVERIFY(document.renameParameter(QStringLiteral("R"), QStringLiteral("C"))
                    .items()
                    .front()
                    .message.contains(QStringLiteral("another parameter is called 'C'")));
        QVERIFY(document.renameParameter(QStringLiteral("nope"), QStringLiteral("x")).hasErrors());
        QVERIFY(document.renameOutput(QStringLiteral("v_C"), QStringLiteral("i")).hasErrors());
        // A name something already refers to (here a dangling reference) would merge them.
        Project dangling = p;
        dangling.outputs.push_back({ QStringLiteral("ghost"), QStringLiteral("cap.e"), {} });
        const auto merged = renameElement(dangling, c1, QStringLiteral("cap"));
        QVERIFY(!merged);
        QVERIFY(merged.errors().items().front().message.contains(QStringLiteral("already refers")));
        QCOMPARE(changed.count(), 0);
        QCOMPARE(document.project(), p);
    }

    void outputAndPortRenames()
    {
        Document document(rcWithStudies());
        QVERIFY(document.renameOutput(QStringLiteral("v_C"), QStringLiteral("voltage")).empty());
        QCOMPARE(document.project().experiment(QStringLiteral("charge-2C"))->outputs,
            QStringList { QStringLiteral("voltage") });
        auto run
            = runExperiment(document.project(), *document.project().experiment(QStringLiteral("charge-2C")));
        QVERIFY2(run, qPrintable(run.errorText()));
        QVERIFY(!column(*run, QStringLiteral("voltage")).empty());

        // A local definition's port: the bond ends at its instances follow.
        Project p;
        SubmodelDefinition cell;
        cell.name = QStringLiteral("cell");
        cell.ports.push_back({ QStringLiteral("a"), PortKind::Power, {}, QStringLiteral("j"), {}, {} });
        cell.ports.push_back({ QStringLiteral("c"), PortKind::Power, {}, QStringLiteral("j"), {}, {} });
        p.submodels.push_back(cell);
        Element instance;
        instance.id = ElementId { 1 };
        instance.kind = ElementKind::Submodel;
        instance.name = QStringLiteral("u");
        instance.settings.insert(kDefinitionSetting, QStringLiteral("cell"));
        Element spring;
        spring.id = ElementId { 2 };
        spring.kind = ElementKind::C;
        spring.name = QStringLiteral("k");
        p.graph.elements.emplace(instance.id, instance);
        p.graph.elements.emplace(spring.id, spring);
        Bond bond;
        bond.id = BondId { 1 };
        bond.from = { spring.id, QStringLiteral("p") };
        bond.to = { instance.id, QStringLiteral("a") };
        p.graph.bonds.emplace(bond.id, bond);
        const auto renamed = renamePort(p, QStringLiteral("cell"), QStringLiteral("a"), QStringLiteral("b"));
        QVERIFY(renamed);
        QCOMPARE(renamed->submodels[0].ports[0].name, QStringLiteral("b"));
        QCOMPARE(renamed->graph.bonds.at(bond.id).to.port, QStringLiteral("b"));
        QCOMPARE(renamed->graph.bonds.at(bond.id).from.port, QStringLiteral("p")); // the spring's own port
        QVERIFY(!renamePort(p, QStringLiteral("cell"), QStringLiteral("a"), QStringLiteral("c")));
        QVERIFY(!renamePort(p, QStringLiteral("none"), QStringLiteral("a"), QStringLiteral("b")));
        QCOMPARE(
            renamePort(*renamed, QStringLiteral("cell"), QStringLiteral("b"), QStringLiteral("a")).value(),
            p);
    }

    // An element inside a local definition, reached directly (Sub) and through an instance of
    // another definition (pair.inner): its name changes inside (the port leading to it, a sensor,
    // the definition's expressions) and in every path outside, and the model runs the same.
    void elementOfADefinitionIsRenamedInsideAndOutside()
    {
        const auto read = io::readProject(R"j({ "formatVersion": 1, "name": "nested",
  "elements": [
    { "id": 1, "type": "Se", "name": "Vs", "parameters": { "effort": "5" } },
    { "id": 2, "type": "submodel", "name": "Sub", "settings": { "definition": "rc" } },
    { "id": 3, "type": "Se", "name": "Vt", "parameters": { "effort": "2" } },
    { "id": 4, "type": "submodel", "name": "pair", "settings": { "definition": "wrap" } } ],
  "bonds": [ { "id": 1, "from": { "element": 1 }, "to": { "element": 2, "port": "p" } },
             { "id": 2, "from": { "element": 3 }, "to": { "element": 4, "port": "q" } } ],
  "submodels": [
    { "name": "rc", "parameters": [ { "name": "Cap", "expression": "0.5" } ],
      "ports": [ { "name": "p", "kind": "power", "element": "loop" },
                 { "name": "v", "kind": "output", "element": "probe" } ],
      "elements": [
        { "id": 1, "type": "1", "name": "loop" },
        { "id": 2, "type": "R", "name": "R1", "parameters": { "R": "2" } },
        { "id": 3, "type": "C", "name": "C1", "parameters": { "C": "Cap" } },
        { "id": 4, "type": "sensor", "name": "probe", "settings": { "of": "C1", "quantity": "effort" } } ],
      "bonds": [ { "id": 1, "from": { "element": 1 }, "to": { "element": 2 } },
                 { "id": 2, "from": { "element": 1 }, "to": { "element": 3 } } ] },
    { "name": "wrap", "ports": [ { "name": "q", "kind": "power", "element": "inner", "port": "p" } ],
      "elements": [ { "id": 1, "type": "submodel", "name": "inner", "settings": { "definition": "rc" } } ] } ],
  "outputs": [ { "name": "v1", "quantity": "Sub.C1.e" }, { "name": "v2", "quantity": "pair.inner.C1.e" },
               { "name": "vR", "quantity": "Sub.R1.e" } ],
  "experiments": [ { "name": "charge", "kind": "transient", "stop": 2, "outputInterval": 0.5,
      "parameters": { "Sub.C1.C": "0.25" } } ] })j",
            QStringLiteral("nested.bgproj"));
        QVERIFY2(read, qPrintable(read.errorText()));
        const Project before = read.value();
        QCOMPARE(instancePathsOf(before, before.graph, QStringLiteral("rc")),
            (QStringList { QStringLiteral("Sub"), QStringLiteral("pair.inner") }));
        const ElementId c1
            = before.submodel(QStringLiteral("rc"))->graph.elementByName(QStringLiteral("C1"))->id;
        const auto renamed = renameDefinitionElement(before, QStringLiteral("rc"), c1, QStringLiteral("cap"));
        QVERIFY2(renamed, qPrintable(renamed.errorText()));
        const SubmodelDefinition& rc = *renamed->submodel(QStringLiteral("rc"));
        QCOMPARE(rc.graph.element(c1)->name, QStringLiteral("cap"));
        QCOMPARE(rc.graph.elementByName(QStringLiteral("probe"))->settings.value(QStringLiteral("of")),
            QStringLiteral("cap"));
        QCOMPARE(renamed->outputs[0].quantity, QStringLiteral("Sub.cap.e"));
        QCOMPARE(renamed->outputs[1].quantity, QStringLiteral("pair.inner.cap.e"));
        QCOMPARE(renamed->outputs[2].quantity, QStringLiteral("Sub.R1.e")); // another element
        QCOMPARE(
            renamed->experiments[0].parameters.value(QStringLiteral("Sub.cap.C")), QStringLiteral("0.25"));

        const auto old = runExperiment(before, before.experiments[0]);
        const auto now = runExperiment(renamed.value(), renamed->experiments[0]);
        QVERIFY2(old, qPrintable(old.errorText()));
        QVERIFY2(now, qPrintable(now.errorText()));
        // Sub's C is 0.25 (the override), pair's 0.5: v = E (1 - exp(-t/(R C))) with R = 2.
        QVERIFY(test::closeRelative(
            column(*now, QStringLiteral("v1")).back(), 5.0 * (1.0 - std::exp(-2.0 / 0.5)), 1e-5));
        QVERIFY(test::closeRelative(
            column(*now, QStringLiteral("v2")).back(), 2.0 * (1.0 - std::exp(-2.0 / 1.0)), 1e-5));
        QCOMPARE(column(*now, QStringLiteral("v1")), column(*old, QStringLiteral("v1")));
        QCOMPARE(column(*now, QStringLiteral("v2")), column(*old, QStringLiteral("v2")));

        // Refused with the reason: a name taken inside, an invalid one; renaming back restores it all.
        const auto taken = renameDefinitionElement(before, QStringLiteral("rc"), c1, QStringLiteral("R1"));
        QVERIFY(!taken);
        QVERIFY2(taken.errorText().contains(QStringLiteral("another element of 'rc' is called 'R1'")),
            qPrintable(taken.errorText()));
        QVERIFY(!renameDefinitionElement(before, QStringLiteral("rc"), c1, QStringLiteral("2c")));
        QCOMPARE(
            renameDefinitionElement(renamed.value(), QStringLiteral("rc"), c1, QStringLiteral("C1")).value(),
            before);
    }

    void undoRestoresTheSavedBytes()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("piezo-platform.bgproj"));
        QVERIFY(QFile::copy(test::sourcePath(QStringLiteral("projects/piezo-platform.bgproj")), path));
        QFile::setPermissions(path, QFile::ReadOwner | QFile::WriteOwner);
        const QByteArray original = readAll(path);
        auto opened = Document::open(path);
        QVERIFY(opened);
        Document& document = *opened.value();
        const ElementId drive = document.project().graph.elementByName(QStringLiteral("sweep_drive"))->id;
        QVERIFY(document.renameElement(drive, QStringLiteral("chirp_drive")).empty());
        QVERIFY(document.renameParameter(QStringLiteral("k_amp"), QStringLiteral("driver_gain")).empty());
        QVERIFY(document.save(path).empty());
        const QByteArray renamed = readAll(path);
        QVERIFY(renamed.contains("\"name\": \"chirp_drive\""));
        // Submodel definitions have elements of their own called sweep_drive: those stay.
        QVERIFY(renamed.count("\"sweep_drive\"") < original.count("\"sweep_drive\""));
        QVERIFY(!io::loadProjectFile(path).value().graph.elementByName(QStringLiteral("sweep_drive")));
        QVERIFY(document.renameParameter(QStringLiteral("driver_gain"), QStringLiteral("k_amp")).empty());
        QVERIFY(document.renameElement(drive, QStringLiteral("sweep_drive")).empty());
        QVERIFY(document.save(path).empty());
        QCOMPARE(readAll(path), original);
    }
};

QTEST_GUILESS_MAIN(TestRename)
#include "test_rename.moc"
