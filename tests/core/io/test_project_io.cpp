// The .bgproj format: round trips, every kind of error the reader reports, file handling,
// and every project shipped with the sources.
#include "core/io/project_file.h"
#include "core/io/project_format.h"
#include "support/testsupport.h"

#include <QDateTime>
#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QTest>

#include <limits>

#include <algorithm>
#include <optional>

#ifdef Q_OS_LINUX
#include <fcntl.h>
#include <linux/fs.h>
#include <sys/ioctl.h>
#include <unistd.h>
#endif

using namespace paynter;

namespace {

Project everyFieldProject()
{
    Project p;
    p.name = QStringLiteral("Everything");
    p.description = QStringLiteral("Every element kind and every field, with non-default values.");
    p.parameters
        = { { QStringLiteral("m"), QStringLiteral("1.5"), QStringLiteral("kg"), QStringLiteral("mass") },
              { QStringLiteral("k"), QStringLiteral("2*m"), QStringLiteral("N/m"), QString() } };

    // One element of each kind, named by id, with every parameter of its kind set.
    for (int k = 0; k <= static_cast<int>(ElementKind::Sensor); ++k) {
        Element e;
        e.id = ElementId { static_cast<std::uint32_t>(k + 1) };
        e.kind = static_cast<ElementKind>(k);
        e.name = QStringLiteral("E%1").arg(e.id.value);
        e.position = QPointF(10.5 * k, -0.1 * k);
        for (const auto& spec : kindInfo(e.kind).parameters)
            e.parameters.insert(spec.name, QStringLiteral("%1*k").arg(k + 1));
        p.graph.elements.emplace(e.id, e);
    }
    const auto element = [&](ElementKind kind) -> Element& {
        return p.graph.elements.at(ElementId { static_cast<std::uint32_t>(kind) + 1 });
    };
    const auto idOf = [&](ElementKind kind) { return element(kind).id; };
    element(ElementKind::C).law = QStringLiteral("e = q/C + a*q^3");
    element(ElementKind::C).parameters.insert(QStringLiteral("a"), QStringLiteral("0.25"));
    element(ElementKind::MSe).inputs = { idOf(ElementKind::Constant) };
    element(ElementKind::MTF).inputs = { idOf(ElementKind::Sine) };
    element(ElementKind::Sum).inputs = { idOf(ElementKind::Step), idOf(ElementKind::Ramp) };
    element(ElementKind::Sum).settings.insert(QStringLiteral("signs"), QStringLiteral("+-"));
    element(ElementKind::Sensor).settings.insert(QStringLiteral("of"), QStringLiteral("E8.p2"));
    element(ElementKind::Sensor).settings.insert(QStringLiteral("quantity"), QStringLiteral("flow"));
    element(ElementKind::Chirp).settings.insert(QStringLiteral("mode"), QStringLiteral("log"));
    element(ElementKind::Table).table = { { 0.0, 0.0 }, { 0.5, 1.25 }, { 2.0, -1e-7 } };

    const auto bond = [&](std::uint32_t id, ElementKind from, const char* fromPort, ElementKind to,
                          const char* toPort, const char* name = "") {
        p.graph.bonds.emplace(BondId { id },
            Bond { BondId { id }, QString::fromLatin1(name),
                PortRef { idOf(from), QString::fromLatin1(fromPort) },
                PortRef { idOf(to), QString::fromLatin1(toPort) } });
    };
    using K = ElementKind;
    bond(1, K::Se, "p", K::OneJunction, "p", "B_in");
    bond(2, K::OneJunction, "p", K::I, "p");
    bond(3, K::OneJunction, "p", K::R, "p");
    bond(4, K::OneJunction, "p", K::TF, "p1");
    bond(5, K::TF, "p2", K::ZeroJunction, "p", "B_tf");
    bond(6, K::ZeroJunction, "p", K::C, "p");
    bond(7, K::ZeroJunction, "p", K::GY, "p1");
    bond(8, K::GY, "p2", K::MTF, "p1");
    bond(9, K::MTF, "p2", K::MGY, "p1");
    bond(10, K::MGY, "p2", K::Sf, "p");
    bond(11, K::MSe, "p", K::OneJunction, "p");
    bond(12, K::MSf, "p", K::ZeroJunction, "p");

    p.outputs = { { QStringLiteral("velocity"), QStringLiteral("E7.f"), QStringLiteral("mm/s") },
        { QStringLiteral("tf out"), QStringLiteral("E8.p2.e"), QString() },
        { QStringLiteral("sum"), QStringLiteral("E23"), QString() } };

    Experiment run;
    run.name = QStringLiteral("run");
    run.description = QStringLiteral("non-default everything");
    run.start = -0.5;
    run.stop = 12.75;
    run.outputInterval = 1e-3;
    run.solver = SolverSettings { SolverMethod::Adams, LinearSolverKind::Band, 1e-8, 1e-12, 0.125, 5000, 3 };
    run.outputs = { QStringLiteral("velocity"), QStringLiteral("sum") };
    run.parameters
        = { { QStringLiteral("m"), QStringLiteral("3") }, { QStringLiteral("E5.C"), QStringLiteral("k/2") } };
    run.model = QStringLiteral("variant");
    MetricSpec stroke { QStringLiteral("stroke_x"), QStringLiteral("stroke"), QStringLiteral("velocity"), 0.5,
        2.0, {} };
    MetricSpec settling { QStringLiteral("t_s"), QStringLiteral("settling_time"), QStringLiteral("velocity"),
        -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
        { { QStringLiteral("band"), QStringLiteral("0.05") } } };
    run.metrics = { stroke, settling };
    run.analysis
        = QJsonObject { { QStringLiteral("input"), QStringLiteral("u") }, { QStringLiteral("points"), 100 } };
    Experiment defaults;
    defaults.name = QStringLiteral("defaults");
    defaults.solver.method = SolverMethod::Rk4;
    p.experiments = { run, defaults };

    p.ui = QJsonObject { { QStringLiteral("zoom"), 1.5 },
        { QStringLiteral("view"),
            QJsonObject { { QStringLiteral("x"), 3 }, { QStringLiteral("y"), -2.5 } } } };
    return p;
}

// A small valid project to break in one place per error case.
QByteArray validJson()
{
    return R"({
  "formatVersion": 1,
  "elements": [
    {"id": 1, "type": "Se", "name": "Se1", "parameters": {"effort": "1"}},
    {"id": 2, "type": "1", "name": "J1"},
    {"id": 3, "type": "C", "name": "C1", "parameters": {"C": 1e-6}}
  ],
  "bonds": [
    {"id": 1, "from": {"element": 1}, "to": {"element": 2}},
    {"id": 2, "from": {"element": 2, "port": "p"}, "to": {"element": 3, "port": "p"}}
  ]
})";
}

// `json` with its first occurrence of `from` replaced by `to`.
QByteArray patched(const char* from, const char* to)
{
    QByteArray json = validJson();
    const qsizetype at = json.indexOf(from);
    Q_ASSERT(at >= 0);
    return json.replace(at, qstrlen(from), to);
}

bool hasError(const Diagnostics& errors, const QString& location, const QString& phrase)
{
    return std::any_of(errors.begin(), errors.end(), [&](const Diagnostic& d) {
        return d.severity == Severity::Error && d.location == location && d.message.contains(phrase);
    });
}

#ifdef Q_OS_LINUX
// Makes a folder immutable while it lives: the only way to make a folder unwritable for a
// test that runs as root, which ignores permission bits.
class ImmutableFolder {
public:
    explicit ImmutableFolder(const QString& path)
        : m_fd(::open(QFile::encodeName(path).constData(), O_RDONLY | O_DIRECTORY))
    {
        int flags = 0;
        if (m_fd >= 0 && ::ioctl(m_fd, FS_IOC_GETFLAGS, &flags) == 0) {
            flags |= FS_IMMUTABLE_FL;
            m_active = ::ioctl(m_fd, FS_IOC_SETFLAGS, &flags) == 0;
        }
    }
    ~ImmutableFolder()
    {
        int flags = 0;
        if (m_active && ::ioctl(m_fd, FS_IOC_GETFLAGS, &flags) == 0) {
            flags &= ~FS_IMMUTABLE_FL;
            ::ioctl(m_fd, FS_IOC_SETFLAGS, &flags);
        }
        if (m_fd >= 0)
            ::close(m_fd);
    }
    ImmutableFolder(const ImmutableFolder&) = delete;
    ImmutableFolder& operator=(const ImmutableFolder&) = delete;

private:
    int m_fd;
    bool m_active = false;
};
#endif

bool canCreateFileIn(const QString& folder)
{
    QFile probe(folder + QStringLiteral("/probe"));
    if (!probe.open(QIODevice::WriteOnly))
        return false;
    probe.close();
    probe.remove();
    return true;
}

} // namespace

class TestProjectIo : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void roundTripKeepsEveryField()
    {
        const Project original = everyFieldProject();
        const QByteArray saved = io::writeProject(original);
        const auto loaded = io::readProject(saved, QStringLiteral("memory"));
        QVERIFY2(loaded.ok(), qPrintable(loaded.errorText()));
        QVERIFY(*loaded == original);
        QCOMPARE(io::writeProject(*loaded), saved);
        QVERIFY(saved.contains("\"formatVersion\": 1"));
    }

    void roundTripThroughFiles()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString path = dir.filePath(QStringLiteral("every.bgproj"));
        const Project original = everyFieldProject();
        QVERIFY(io::saveProjectFile(original, path).empty());
        const auto loaded = io::loadProjectFile(path);
        QVERIFY2(loaded.ok(), qPrintable(loaded.errorText()));
        QVERIFY(*loaded == original);
        QFile first(path);
        QVERIFY(first.open(QIODevice::ReadOnly));
        const QByteArray firstBytes = first.readAll();
        first.close();
        const QString again = dir.filePath(QStringLiteral("again.bgproj"));
        QVERIFY(io::saveProjectFile(*loaded, again).empty());
        QFile second(again);
        QVERIFY(second.open(QIODevice::ReadOnly));
        QCOMPARE(second.readAll(), firstBytes);
    }

    void writesInIdOrderWhateverTheInsertionOrder()
    {
        Project p = everyFieldProject();
        Project reversed = p;
        reversed.graph.elements.clear();
        for (auto it = p.graph.elements.rbegin(); it != p.graph.elements.rend(); ++it)
            reversed.graph.elements.emplace(it->first, it->second);
        QCOMPARE(io::writeProject(reversed), io::writeProject(p));
        const QByteArray json = io::writeProject(p);
        QVERIFY(json.indexOf("\"name\": \"E2\"") < json.indexOf("\"name\": \"E10\""));
    }

    void optionalFieldsTakeDefaults()
    {
        const auto loaded = io::readProject(validJson(), QStringLiteral("memory"));
        QVERIFY2(loaded.ok(), qPrintable(loaded.errorText()));
        const Element* se = loaded->graph.elementByName(QStringLiteral("Se1"));
        QVERIFY(se);
        QCOMPARE(se->position, QPointF(0, 0));
        QVERIFY(se->law.isEmpty() && se->inputs.empty() && se->settings.isEmpty() && se->table.empty());
        // A one-port's port may be omitted; a number is accepted as an expression.
        QCOMPARE(loaded->graph.bond(BondId { 1 })->from.port, QStringLiteral("p"));
        QCOMPARE(loaded->graph.elementByName(QStringLiteral("C1"))
                     ->parameters.value(QStringLiteral("C"))
                     .toDouble(),
            1e-6);

        const QByteArray withExperiment = patched("\"bonds\"", R"("experiments": [{"name": "x"}], "bonds")");
        const auto withDefaults = io::readProject(withExperiment, QStringLiteral("memory"));
        QVERIFY2(withDefaults.ok(), qPrintable(withDefaults.errorText()));
        Experiment expected;
        expected.name = QStringLiteral("x");
        QVERIFY(withDefaults->experiments.at(0) == expected);
    }

    void errors_data()
    {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("location");
        QTest::addColumn<QString>("phrase");
        const auto row = [](const char* name, QByteArray json, const char* location, const char* phrase) {
            QTest::newRow(name) << json << QString::fromLatin1(location) << QString::fromUtf8(phrase);
        };
        row("truncated", validJson().left(validJson().size() / 2), "", "is not valid JSON");
        row("truncated names the line", validJson().left(60), "", "line 4, column");
        row("empty", QByteArray(), "", "is not valid JSON");
        row("top-level array", "[1, 2]", "", "expected a JSON object at the top level");
        row("missing formatVersion", patched("\"formatVersion\": 1,", ""), "formatVersion", "missing");
        row("formatVersion as string", patched("\"formatVersion\": 1", "\"formatVersion\": \"1\""),
            "formatVersion", "expected a positive integer");
        row("newer formatVersion", patched("\"formatVersion\": 1", "\"formatVersion\": 7"), "formatVersion",
            "file format version 7 is newer than this Paynter supports (1); open it with a newer Paynter");
        row("id is a string", patched("\"id\": 1", "\"id\": \"x\""), "elements[0].id",
            "expected a positive integer, found the string \"x\"");
        row("id is zero", patched("\"id\": 1", "\"id\": 0"), "elements[0].id", "expected a positive integer");
        row("id is fractional", patched("\"id\": 1", "\"id\": 1.5"), "elements[0].id",
            "expected a positive integer");
        row("missing id", patched("\"id\": 1, ", ""), "elements[0].id", "missing");
        row("unknown type", patched("\"type\": \"Se\"", "\"type\": \"Foo\""), "elements[0].type",
            "unknown element type 'Foo'; expected one of: Se, Sf, MSe");
        row("type is a number", patched("\"type\": \"Se\"", "\"type\": 3"), "elements[0].type",
            "expected a string");
        row("missing name", patched("\"name\": \"Se1\"", "\"nom\": \"Se1\""), "elements[0].name", "missing");
        row("invalid name", patched("\"name\": \"Se1\"", "\"name\": \"Se 1\""), "elements[0].name",
            "invalid name 'Se 1'");
        row("duplicate element id", patched("\"id\": 2", "\"id\": 1"), "elements[1].id",
            "duplicate element id 1 (also used by elements[0])");
        row("duplicate element name", patched("\"name\": \"J1\"", "\"name\": \"Se1\""), "elements[1].name",
            "duplicate element name 'Se1'");
        row("parameter is an array", patched("\"C\": 1e-6", "\"C\": [1]"), "elements[2].parameters.C",
            "expected an expression (a string or a number), found an array");
        row("parameter is true", patched("\"effort\": \"1\"", "\"effort\": true"),
            "elements[0].parameters.effort", "expected an expression");
        row("parameters not an object", patched("\"parameters\": {\"effort\": \"1\"}", "\"parameters\": 5"),
            "elements[0].parameters", "expected an object");
        row("position has one number", patched("\"name\": \"J1\"", "\"name\": \"J1\", \"position\": [1]"),
            "elements[1].position", "[x, y]");
        row("position has a string",
            patched("\"name\": \"J1\"", "\"name\": \"J1\", \"position\": [1, \"2\"]"),
            "elements[1].position[1]", "expected a finite number");
        row("table times decrease",
            patched("\"name\": \"J1\"", "\"name\": \"J1\", \"table\": [[0, 1], [2, 3], [1, 4]]"),
            "elements[1].table[2]", "times must increase");
        row("unknown signal input", patched("\"name\": \"J1\"", "\"name\": \"J1\", \"inputs\": [42]"),
            "elements[1].inputs[0]", "no element has id 42");
        row("setting is a number", patched("\"name\": \"J1\"", "\"name\": \"J1\", \"settings\": {\"of\": 3}"),
            "elements[1].settings.of", "expected a string");
        row("dangling bond", patched("\"to\": {\"element\": 2}", "\"to\": {\"element\": 9}"),
            "bonds[0].to.element", "no element has id 9");
        row("bad port name", patched("\"port\": \"p\"}, \"to\"", "\"port\": \"p2\"}, \"to\""),
            "bonds[1].from.port", "element 'J1' (1) has no port 'p2'; expected one of: p");
        row("duplicate bond id", patched("{\"id\": 2, \"from\"", "{\"id\": 1, \"from\""), "bonds[1].id",
            "duplicate bond id 1");
        row("bond without from", patched("\"from\": {\"element\": 1}, ", ""), "bonds[0].from", "missing");
        row("bond to itself", patched("\"to\": {\"element\": 2}", "\"to\": {\"element\": 1}"),
            "bonds[0].to.element", "two different elements");
        row("bond end id wrong type", patched("\"to\": {\"element\": 2}", "\"to\": {\"element\": \"J1\"}"),
            "bonds[0].to.element", "expected a positive integer");
        row("elements not an array", patched("\"elements\": [", "\"elements\": {}, \"x\": ["), "elements",
            "expected an array, found an object");
        row("global parameter without expression",
            patched("\"elements\"", "\"parameters\": [{\"name\": \"k\"}], \"elements\""),
            "parameters[0].expression", "missing");
        row("global parameter expression is true",
            patched(
                "\"elements\"", "\"parameters\": [{\"name\": \"k\", \"expression\": true}], \"elements\""),
            "parameters[0].expression", "expected an expression (a string or a number)");
        row("duplicate parameter name",
            patched("\"elements\"",
                "\"parameters\": [{\"name\": \"k\", \"expression\": 1}, {\"name\": \"k\", \"expression\": "
                "2}], \"elements\""),
            "parameters[1].name", "duplicate parameter name 'k'");
        row("unknown solver method",
            patched("\"elements\"",
                "\"experiments\": [{\"name\": \"x\", \"solver\": {\"method\": \"euler\"}}], \"elements\""),
            "experiments[0].solver.method",
            "unknown method 'euler'; expected one of: auto, exact, adams, bdf, rk4 (cvode-adams, cvode-bdf), "
            "arkode-esdirk4, arkode-sdirk4, arkode-kvaerno5");
        row("zero max steps",
            patched("\"elements\"",
                "\"experiments\": [{\"name\": \"x\", \"solver\": {\"maxSteps\": 0}}], \"elements\""),
            "experiments[0].solver.maxSteps", "expected a positive integer");
        row("stop is a string",
            patched("\"elements\"", "\"experiments\": [{\"name\": \"x\", \"stop\": \"1\"}], \"elements\""),
            "experiments[0].stop", "expected a finite number");
        row("output without quantity",
            patched("\"elements\"", "\"outputs\": [{\"name\": \"v\"}], \"elements\""), "outputs[0].quantity",
            "missing");
        row("ui not an object", patched("\"elements\"", "\"ui\": [], \"elements\""), "ui",
            "expected an object");
    }

    void errors()
    {
        QFETCH(QByteArray, json);
        QFETCH(QString, location);
        QFETCH(QString, phrase);
        const auto result = io::readProject(json, QStringLiteral("test.bgproj"));
        QVERIFY2(!result.ok(), "the load should have failed");
        QVERIFY2(hasError(result.errors(), location, phrase),
            qPrintable(QStringLiteral("expected an error at '%1' containing \"%2\"; got:\n%3")
                           .arg(location, phrase, result.errorText())));
    }

    void twoPortWithoutPortIsAnError()
    {
        const QByteArray json = R"({"formatVersion": 1, "elements": [
            {"id": 1, "type": "TF", "name": "TF1"}, {"id": 2, "type": "C", "name": "C1"}, {"id": 3, "type": "gain", "name": "K"}],
            "bonds": [{"id": 1, "from": {"element": 1}, "to": {"element": 2}},
                      {"id": 2, "from": {"element": 3}, "to": {"element": 2}}]})";
        const auto result = io::readProject(json, QStringLiteral("test.bgproj"));
        QVERIFY(!result.ok());
        QVERIFY2(hasError(result.errors(), QStringLiteral("bonds[0].from.port"),
                     QStringLiteral("has ports p1, p2")),
            qPrintable(result.errorText()));
        QVERIFY2(hasError(result.errors(), QStringLiteral("bonds[1].from.element"),
                     QStringLiteral("is a signal block")),
            qPrintable(result.errorText()));
    }

    void collectsAllErrors()
    {
        QByteArray json = patched("\"type\": \"Se\"", "\"type\": \"Foo\"");
        json.replace("\"name\": \"J1\"", "\"name\": \"C1\"");
        json.replace("\"to\": {\"element\": 3, \"port\": \"p\"}", "\"to\": {\"element\": 8}");
        const auto result = io::readProject(json, QStringLiteral("test.bgproj"));
        QVERIFY(!result.ok());
        QVERIFY(hasError(
            result.errors(), QStringLiteral("elements[0].type"), QStringLiteral("unknown element type")));
        QVERIFY(hasError(
            result.errors(), QStringLiteral("elements[2].name"), QStringLiteral("duplicate element name")));
        QVERIFY(hasError(
            result.errors(), QStringLiteral("bonds[1].to.element"), QStringLiteral("no element has id 8")));
        // The element with the unknown type still exists for references: no cascade.
        QCOMPARE(result.errors().size(), std::size_t(3));
    }

    void unknownFieldsAndDanglingExperimentOutputsAreWarnings()
    {
        QByteArray json = patched("\"name\": \"J1\"", "\"name\": \"J1\", \"postion\": [1, 2]");
        json.replace("\"effort\": \"1\"", "\"efort\": 2");
        json.replace(
            "\"elements\"", "\"experiments\": [{\"name\": \"x\", \"outputs\": [\"nope\"]}], \"elements\"");
        Diagnostics notes;
        const auto result = io::readProject(json, QStringLiteral("test.bgproj"), &notes);
        QVERIFY2(result.ok(), qPrintable(result.errorText()));
        QVERIFY(!notes.hasErrors());
        QVERIFY2(std::any_of(notes.begin(), notes.end(),
                     [](const Diagnostic& d) { return d.location == QStringLiteral("elements[1].postion"); }),
            qPrintable(notes.toString()));
        QVERIFY2(std::any_of(notes.begin(), notes.end(),
                     [](const Diagnostic& d) {
                         return d.location == QStringLiteral("elements[0].parameters.efort")
                             && d.message.contains(QStringLiteral("no parameter 'efort'"));
                     }),
            qPrintable(notes.toString()));
        QVERIFY2(std::any_of(notes.begin(), notes.end(),
                     [](const Diagnostic& d) {
                         return d.location == QStringLiteral("experiments[0].outputs[0]")
                             && d.message.contains(QStringLiteral("'nope'"));
                     }),
            qPrintable(notes.toString()));
    }

    void migrationChainUpgradesStepByStep()
    {
        QCOMPARE(io::migrations().size(), std::size_t(0)); // version 1 is the first
        const io::Migration renameTitle { 1,
            [](QJsonObject& root) {
                root.insert(QStringLiteral("name"), root.take(QStringLiteral("title")));
                return QStringList { QStringLiteral("renamed 'title' to 'name'") };
            } };
        const io::Migration noop { 2, [](QJsonObject&) { return QStringList(); } };
        const std::vector<io::Migration> chain { noop, renameTitle };
        QJsonObject root { { QStringLiteral("formatVersion"), 1 },
            { QStringLiteral("title"), QStringLiteral("T") } };
        const Diagnostics report = io::migrate(root, 1, chain, 3);
        QVERIFY(!report.hasErrors());
        QCOMPARE(root.value(QStringLiteral("formatVersion")).toInt(), 3);
        QCOMPARE(root.value(QStringLiteral("name")).toString(), QStringLiteral("T"));
        QCOMPARE(report.size(), std::size_t(1));
        QVERIFY(
            report.items().front().message.contains(QStringLiteral("from format version 1 to 2: renamed")));

        QJsonObject stuck { { QStringLiteral("formatVersion"), 1 } };
        const Diagnostics missing = io::migrate(stuck, 1, std::vector<io::Migration> { noop }, 3);
        QVERIFY(missing.hasErrors());
        QVERIFY(missing.items().front().message.contains(QStringLiteral("no migration from it")));
    }

    void damagedInputNeverCrashes()
    {
        // Every prefix and many single-byte corruptions of a rich file: the reader must
        // answer each with a value or errors, never crash or hang.
        const QByteArray json = io::writeProject(everyFieldProject());
        const qsizetype step = std::max<qsizetype>(1, json.size() / 400);
        int failures = 0;
        for (qsizetype length = 0; length < json.size(); length += step)
            failures += io::readProject(json.left(length), QStringLiteral("prefix")).ok() ? 0 : 1;
        const char replacements[] = { '"', '{', ']', '0', '-', ' ', 'x', ',' };
        for (qsizetype at = 0; at < json.size(); at += step)
            for (const char c : replacements) {
                QByteArray damaged = json;
                damaged[at] = c;
                const auto result = io::readProject(damaged, QStringLiteral("damaged"));
                QVERIFY(result.ok() || result.errors().hasErrors());
            }
        QVERIFY(failures > 0);
    }

    void missingFileIsReported()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("absent.bgproj"));
        const auto result = io::loadProjectFile(path);
        QVERIFY(!result.ok());
        QCOMPARE(result.errors().items().front().location, path);
        QVERIFY(result.errorText().contains(QStringLiteral("no such file")));
        QVERIFY(result.errorText().contains(QStringLiteral("absent.bgproj")));

        const auto folder = io::loadProjectFile(dir.path());
        QVERIFY(!folder.ok());
        QVERIFY(folder.errorText().contains(QStringLiteral("is a folder")));
    }

    void hugeFileIsRefused()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("huge.bgproj"));
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly));
        QVERIFY(file.resize(io::kMaxProjectFileSize + 1)); // sparse: costs no disk space
        file.close();
        const auto result = io::loadProjectFile(path);
        QVERIFY(!result.ok());
        QCOMPARE(result.errors().items().front().location, path);
        QVERIFY2(result.errorText().contains(QStringLiteral("larger than 64.0 MiB are refused")),
            qPrintable(result.errorText()));
    }

    void loadingLeavesTheFileUntouched()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("p.bgproj"));
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(validJson());
        file.close();
        const QDateTime modified = QFileInfo(path).lastModified();
        QVERIFY(io::loadProjectFile(path).ok());
        QVERIFY(file.open(QIODevice::ReadOnly));
        QCOMPARE(file.readAll(), validJson());
        QCOMPARE(QFileInfo(path).lastModified(), modified);
    }

    void formatErrorFromFileNamesTheFile()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("broken.bgproj"));
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write("{\"formatVersion\": 1,");
        file.close();
        const auto result = io::loadProjectFile(path);
        QVERIFY(!result.ok());
        QVERIFY(result.errorText().contains(QStringLiteral("broken.bgproj' is not valid JSON")));
    }

    void saveIntoReadOnlyFolderKeepsTheOldFile()
    {
        QTemporaryDir dir;
        const QString folder = dir.filePath(QStringLiteral("locked"));
        QVERIFY(QDir().mkdir(folder));
        const QString path = folder + QStringLiteral("/p.bgproj");
        QVERIFY(io::saveProjectFile(Project {}, path).empty());
        QFile old(path);
        QVERIFY(old.open(QIODevice::ReadOnly));
        const QByteArray oldBytes = old.readAll();
        old.close();

        QVERIFY(QFile::setPermissions(folder, QFileDevice::ReadOwner | QFileDevice::ExeOwner));
#ifdef Q_OS_LINUX
        std::optional<ImmutableFolder> immutable;
        if (canCreateFileIn(folder)) // running as root, which ignores permission bits
            immutable.emplace(folder);
#endif
        const bool locked = !canCreateFileIn(folder);
        Diagnostics errors;
        if (locked)
            errors = io::saveProjectFile(everyFieldProject(), path);
#ifdef Q_OS_LINUX
        immutable.reset();
#endif
        QFile::setPermissions(
            folder, QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner);
        if (!locked)
            QSKIP("cannot make a folder unwritable here");

        QVERIFY(errors.hasErrors());
        QCOMPARE(errors.items().front().location, path);
        const QString message = errors.items().front().message;
        QVERIFY2(message.contains(QStringLiteral("cannot save '%1'").arg(path)), qPrintable(message));
        QVERIFY2(message.size() > QStringLiteral("cannot save '%1': ").arg(path).size(),
            "the OS reason is missing");
        QVERIFY(old.open(QIODevice::ReadOnly));
        QCOMPARE(old.readAll(), oldBytes);
    }

    void saveWhereTheFolderIsAFileFails()
    {
        QTemporaryDir dir;
        const QString notAFolder = dir.filePath(QStringLiteral("file"));
        QVERIFY(io::saveProjectFile(Project {}, notAFolder).empty());
        const QString path = notAFolder + QStringLiteral("/p.bgproj");
        const Diagnostics errors = io::saveProjectFile(Project {}, path);
        QVERIFY(errors.hasErrors());
        QCOMPARE(errors.items().front().location, path);
        QVERIFY(errors.items().front().message.startsWith(QStringLiteral("cannot save '%1': ").arg(path)));
    }

    void documentedExampleLoads()
    {
        QFile doc(test::sourcePath(QStringLiteral("docs/file-format.md")));
        QVERIFY(doc.open(QIODevice::ReadOnly));
        const QByteArray text = doc.readAll();
        const QByteArray fence = "```json\n";
        const qsizetype start = text.indexOf(fence);
        QVERIFY(start >= 0);
        const qsizetype end = text.indexOf("```", start + fence.size());
        QVERIFY(end > start);
        Diagnostics warnings;
        const auto loaded = io::readProject(text.mid(start + fence.size(), end - start - fence.size()),
            QStringLiteral("docs/file-format.md"), &warnings);
        QVERIFY2(loaded.ok(), qPrintable(loaded.errorText()));
        QVERIFY2(warnings.empty(), qPrintable(warnings.toString()));
        QCOMPARE(loaded->graph.elements.size(), std::size_t(7));
    }

    void shippedProjectsLoad()
    {
        int count = 0;
        for (const char* folder : { "projects", "resources" }) {
            QDirIterator it(test::sourcePath(QString::fromLatin1(folder)), { QStringLiteral("*.bgproj") },
                QDir::Files, QDirIterator::Subdirectories);
            while (it.hasNext()) {
                const QString path = it.next();
                ++count;
                Diagnostics warnings;
                const auto loaded = io::loadProjectFile(path, &warnings);
                QVERIFY2(loaded.ok(), qPrintable(path + QStringLiteral(":\n") + loaded.errorText()));
                // Shipped files are examples to copy: not even a misspelt field.
                QVERIFY2(warnings.empty(), qPrintable(path + QStringLiteral(":\n") + warnings.toString()));
                // Canonical form is a fixed point: load(save(p)) == p and bytes are stable.
                const QByteArray saved = io::writeProject(*loaded);
                const auto reloaded = io::readProject(saved, path);
                QVERIFY2(reloaded.ok() && *reloaded == *loaded, qPrintable(path));
                QCOMPARE(io::writeProject(*reloaded), saved);
            }
        }
        if (count == 0)
            QSKIP("no .bgproj files under projects/ or resources/ yet");
    }
};

QTEST_GUILESS_MAIN(TestProjectIo)
#include "test_project_io.moc"
