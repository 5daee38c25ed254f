// A save keeps the user's file: every shipped project opened and saved through the editor's
// path (Document) is byte-identical, and a one-value edit changes exactly the line of that
// value (docs/file-format.md, "How a save writes the file").
#include "core/io/autosave.h"
#include "core/io/json_patch.h"
#include "core/io/json_text.h"
#include "core/io/project_file.h"
#include "core/io/project_format.h"
#include "core/model/document.h"
#include "support/testsupport.h"

#include <QDir>
#include <QDirIterator>
#include <QTemporaryDir>
#include <QTest>

using namespace paynter;

namespace {

QStringList shippedProjects()
{
    QStringList files;
    for (const char* folder : { "projects", "projects/examples", "resources/library" }) {
        const QDir dir(test::sourcePath(QString::fromLatin1(folder)));
        for (const QString& name : dir.entryList({ QStringLiteral("*.bgproj") }, QDir::Files, QDir::Name))
            files << dir.filePath(name);
    }
    return files;
}

QByteArray readAll(const QString& path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

// The lines of `after` that differ from `before`, when both have the same number of lines
// (a one-value edit must not add or remove any); {-1} if the counts differ.
QList<int> changedLines(const QByteArray& before, const QByteArray& after)
{
    const QList<QByteArray> a = before.split('\n');
    const QList<QByteArray> b = after.split('\n');
    if (a.size() != b.size())
        return { -1 };
    QList<int> changed;
    for (qsizetype i = 0; i < a.size(); ++i)
        if (a[i] != b[i])
            changed << static_cast<int>(i);
    return changed;
}

// The number of lines of `before` missing from `after` and of `after` missing from `before`,
// as a line diff (longest common subsequence) counts them.
std::pair<int, int> lineDiff(const QByteArray& before, const QByteArray& after)
{
    const QList<QByteArray> a = before.split('\n');
    const QList<QByteArray> b = after.split('\n');
    std::vector<std::vector<int>> lcs(a.size() + 1, std::vector<int>(b.size() + 1, 0));
    for (qsizetype i = a.size() - 1; i >= 0; --i)
        for (qsizetype j = b.size() - 1; j >= 0; --j)
            lcs[i][j] = a[i] == b[j] ? lcs[i + 1][j + 1] + 1 : std::max(lcs[i + 1][j], lcs[i][j + 1]);
    const int common = lcs[0][0];
    return { static_cast<int>(a.size()) - common, static_cast<int>(b.size()) - common };
}

struct OpenedCopy {
    QString path;
    QByteArray original;
    std::unique_ptr<Document> document;
};

// A copy of a shipped project in `dir` (so that saving it leaves the source tree alone),
// opened as the editor opens it.
OpenedCopy openCopy(const QString& source, const QTemporaryDir& dir)
{
    OpenedCopy copy;
    copy.path = dir.filePath(QFileInfo(source).fileName());
    copy.original = readAll(source);
    QFile::remove(copy.path);
    if (!test::writeFile(copy.path, copy.original))
        return copy;
    auto opened = Document::open(copy.path);
    if (opened)
        copy.document = std::move(opened.value());
    return copy;
}

QByteArray saveAndRead(OpenedCopy& copy)
{
    const Diagnostics errors = copy.document->save(copy.path);
    return errors.hasErrors() ? QByteArray() : readAll(copy.path);
}

// The reloaded file must hold exactly what the document held.
bool reloadsAs(const QString& path, const Project& expected)
{
    const auto reloaded = io::loadProjectFile(path);
    return reloaded && reloaded.value() == expected;
}

} // namespace

class TestFaithfulSave : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void shipped_data()
    {
        QTest::addColumn<QString>("path");
        const QStringList files = shippedProjects();
        QVERIFY(files.size() >= 11); // the flagship, six examples, four library components
        for (const QString& file : files)
            QTest::newRow(qPrintable(QDir(test::sourcePath({})).relativeFilePath(file))) << file;
    }

    void shipped()
    {
        QFETCH(QString, path);
        QTemporaryDir dir;
        OpenedCopy copy = openCopy(path, dir);
        QVERIFY2(copy.document, qPrintable(path));
        QVERIFY(copy.document->savedText());

        // Open and save without edits: byte for byte the same file.
        QCOMPARE(saveAndRead(copy), copy.original);

        // A parameter expression: that parameter's line only.
        const Project& p = copy.document->project();
        if (!p.parameters.empty()) {
            const int index = static_cast<int>(p.parameters.size()) / 2;
            params::Parameter changed = p.parameters[static_cast<std::size_t>(index)];
            changed.expression = QStringLiteral("(%1)*1.5").arg(changed.expression);
            QVERIFY(copy.document->setParameter(index, changed));
            const QByteArray before = readAll(copy.path);
            const QByteArray after = saveAndRead(copy);
            const QList<int> lines = changedLines(before, after);
            QCOMPARE(lines.size(), 1);
            QVERIFY(lines.front() >= 0);
            QVERIFY(after.split('\n')[lines.front()].contains(io::formatJsonString(changed.expression)));
            QVERIFY(reloadsAs(copy.path, copy.document->project()));
        }

        // An element moved: one coordinate's line (both, for a one-line [x, y]).
        if (!p.graph.elements.empty()) {
            const Element& element = std::next(p.graph.elements.begin(), p.graph.elements.size() / 2)->second;
            QVERIFY(copy.document->setElementPosition(element.id, element.position + QPointF(20.0, 0.0)));
            const QByteArray before = readAll(copy.path);
            const QByteArray after = saveAndRead(copy);
            QCOMPARE(changedLines(before, after).size(), 1);
            QVERIFY(reloadsAs(copy.path, copy.document->project()));
        }

        // An experiment's stop time.
        if (!p.experiments.empty()) {
            std::vector<Experiment> experiments = p.experiments;
            experiments.front().stop = experiments.front().stop * 2 + 1;
            QVERIFY(copy.document->setExperiments(experiments));
            const QByteArray before = readAll(copy.path);
            const QByteArray after = saveAndRead(copy);
            const auto [removed, added] = lineDiff(before, after);
            QCOMPARE(added, 1); // a "stop" line replaced or, where the default was left out, added
            QVERIFY(removed <= 1);
            QVERIFY(reloadsAs(copy.path, copy.document->project()));
        }

        // Undoing the edits by hand gives the original bytes back.
        const Project original = io::readProject(copy.original, path).value();
        copy.document->setParameters(original.parameters);
        for (const auto& [id, element] : original.graph.elements)
            copy.document->setElementPosition(id, element.position);
        copy.document->setExperiments(original.experiments);
        QCOMPARE(saveAndRead(copy), copy.original);
    }

    // Adding and removing entries touches only their own lines (and the comma before them).
    void additionsAndRemovalsAreLocal()
    {
        QTemporaryDir dir;
        for (const QString& name : { QStringLiteral("projects/examples/rc-circuit.bgproj"),
                 QStringLiteral("projects/piezo-platform.bgproj") }) {
            OpenedCopy copy = openCopy(test::sourcePath(name), dir);
            QVERIFY(copy.document);
            params::Parameter added { QStringLiteral("extra"), QStringLiteral("2*3"), QStringLiteral("m"),
                QStringLiteral("a new entry"), 0.0, true, params::Distribution::Uniform };
            QVERIFY(copy.document->addParameter(added) >= 0);
            QByteArray after = saveAndRead(copy);
            auto [removed, inserted] = lineDiff(copy.original, after);
            QVERIFY2(removed <= 1, qPrintable(name)); // the previous last entry gains a comma
            // On one line beside one-line neighbours, expanded (6 lines) beside expanded ones.
            QCOMPARE(inserted, removed + (name.contains(QLatin1String("rc-")) ? 1 : 6));
            QVERIFY(reloadsAs(copy.path, copy.document->project()));

            const ElementId firstElement = copy.document->project().graph.elements.begin()->first;
            const QByteArray beforeRemoval = after;
            QVERIFY(copy.document->removeElement(firstElement));
            after = saveAndRead(copy);
            std::tie(removed, inserted) = lineDiff(beforeRemoval, after);
            QCOMPARE(inserted, 0);
            QVERIFY(removed > 0);
            QVERIFY(reloadsAs(copy.path, copy.document->project()));
        }
    }

    // Renaming an element rewrites its "name" line, not its neighbours (items are matched by id).
    void renameIsOneLine()
    {
        QTemporaryDir dir;
        OpenedCopy copy = openCopy(test::sourcePath(QStringLiteral("projects/piezo-platform.bgproj")), dir);
        QVERIFY(copy.document);
        const ElementId id = copy.document->project().graph.elements.begin()->first;
        QVERIFY(copy.document->setElementName(id, QStringLiteral("renamed_drive")));
        QCOMPARE(changedLines(copy.original, saveAndRead(copy)).size(), 1);
    }

    // Notes written on an element add their one member to it and touch no other line
    // (its last member gains a comma), and clearing them gives the file back as it was.
    void notesAreOneMemberOfTheirElement()
    {
        QTemporaryDir dir;
        OpenedCopy copy = openCopy(test::sourcePath(QStringLiteral("projects/piezo-platform.bgproj")), dir);
        QVERIFY(copy.document);
        const ElementId id = copy.document->project().graph.elements.begin()->first;
        const QString notes = QStringLiteral("Stiffness from FEA, \"run 3\"\nsee the paper's Table 2");
        QVERIFY(copy.document->setElementNotes(id, notes));
        QVERIFY(copy.document->isModified());
        const QByteArray after = saveAndRead(copy);
        const auto [removed, inserted] = lineDiff(copy.original, after);
        QCOMPARE(removed, 1);
        QCOMPARE(inserted, 2);
        QVERIFY(after.contains("\"notes\": \"Stiffness from FEA, \\\"run 3\\\"\\nsee the paper's Table 2\""));
        QVERIFY(reloadsAs(copy.path, copy.document->project()));
        QVERIFY(copy.document->setElementNotes(id, QString()));
        QCOMPARE(saveAndRead(copy), copy.original);
    }

    // What the format does not define is kept where it was; defaults spelt out stay spelt out.
    void unknownContentAndExplicitDefaultsAreKept()
    {
        const QByteArray text = R"({
  "formatVersion": 1,
  "name": "kept",
  "note": "a key this version does not know",
  "parameters": [
    { "name": "a", "expression": 1, "unit": "", "distribution": "uniform" }
  ],
  "elements": [
    { "id": 1, "type": "Se", "name": "S", "position": [0, 0], "parameters": { "effort": "a" }, "law": "" },
    { "id": 2, "type": "R", "name": "R1", "position": [ 10, 0 ], "parameters": { "R": "2" } }
  ],
  "bonds": [ { "id": 1, "from": { "element": 1 }, "to": { "element": 2 } } ],
  "experiments": [ { "name": "e", "kind": "transient", "start": 0.0, "stop": 1e0,
    "solver": { "method": "bdf", "relTol": 1e-6 } } ]
}
)";
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("kept.bgproj"));
        QVERIFY(test::writeFile(path, text));
        auto opened = Document::open(path);
        QVERIFY(opened);
        Document& document = *opened.value();
        QVERIFY(document.save(path).empty());
        QCOMPARE(readAll(path), text);

        QVERIFY(document.setElementParameter(ElementId { 2 }, QStringLiteral("R"), QStringLiteral("3")));
        QVERIFY(document.setElementPosition(ElementId { 1 }, QPointF(5, 0)));
        QVERIFY(document.save(path).empty());
        const QByteArray after = readAll(path);
        QCOMPARE(changedLines(text, after), (QList<int> { 8, 9 }));
        QVERIFY(after.contains(R"("note": "a key this version does not know")"));
        QVERIFY(after.contains(R"("position": [5, 0], "parameters": { "effort": "a" }, "law": "" })"));
        QVERIFY(after.contains(R"("position": [ 10, 0 ], "parameters": { "R": "3" } })"));
        QVERIFY(after.contains(R"("expression": 1, "unit": "", "distribution": "uniform" })"));
        QVERIFY(after.contains(R"("start": 0.0, "stop": 1e0,)"));
    }

    // A new file: documented key order, no defaults, two-space house style.
    void freshFileIsHouseStyle()
    {
        Project p;
        p.name = QStringLiteral("new");
        Element c;
        c.id = ElementId { 1 };
        c.kind = ElementKind::C;
        c.name = QStringLiteral("C1");
        c.parameters.insert(QStringLiteral("C"), QStringLiteral("1e-6"));
        p.graph.elements.emplace(c.id, c);
        Experiment e;
        e.name = QStringLiteral("run");
        e.solver.relTol = 1e-8;
        p.experiments.push_back(e);
        const QByteArray expected = R"({
  "formatVersion": 1,
  "name": "new",
  "elements": [
    {
      "id": 1,
      "type": "C",
      "name": "C1",
      "parameters": {
        "C": "1e-6"
      }
    }
  ],
  "experiments": [
    {
      "name": "run",
      "kind": "transient",
      "solver": {
        "relTol": 1e-08
      }
    }
  ]
}
)";
        QCOMPARE(io::writeProject(p), expected);
        QCOMPARE(io::readProject(expected, {}).value(), p);
    }

    // A new file of each shipped project reads back as the same project.
    void freshWriteRoundTrips()
    {
        for (const QString& file : shippedProjects()) {
            const auto project = io::loadProjectFile(file);
            QVERIFY2(project, qPrintable(file));
            const QByteArray fresh = io::writeProject(*project);
            QCOMPARE(io::readProject(fresh, file).value(), project.value());
            QCOMPARE(io::writeProject(*project, io::ProjectText { fresh, *project }), fresh);
        }
    }

    // The autosave is what the next save writes: the file's text with the unsaved edits.
    void autosaveUsesTheSameWriter()
    {
        QTemporaryDir dir;
        OpenedCopy copy
            = openCopy(test::sourcePath(QStringLiteral("projects/examples/rc-circuit.bgproj")), dir);
        QVERIFY(copy.document);
        QVERIFY(
            copy.document->setElementParameter(ElementId { 4 }, QStringLiteral("C"), QStringLiteral("2*C")));
        const io::AutosaveSlot slot { copy.path, {}, {} };
        QVERIFY(io::writeAutosave(copy.document->project(), slot, copy.document->savedText()).empty());
        const QByteArray autosaved = readAll(io::autosavePath(slot).value());
        QCOMPARE(changedLines(copy.original, autosaved).size(), 1);
        QCOMPARE(saveAndRead(copy), autosaved);
    }

    // Text that is not JSON (it cannot have been read, but a caller may pass anything) is
    // written afresh rather than patched.
    void unparsableTextIsWrittenAfresh()
    {
        Project p;
        p.name = QStringLiteral("x");
        Project q = p;
        q.name = QStringLiteral("y");
        QCOMPARE(io::writeProject(q, io::ProjectText { "{ not json", p }), io::writeProject(q));
        QVERIFY(!io::parseJsonText("[1, 2"));
        QVERIFY(!io::parseJsonText("{\"a\": 1} x"));
        QVERIFY(io::parseJsonText(" {\"a\": [1, {\"b\": \"\\u00e9\\n\"}]} "));
    }
};

QTEST_GUILESS_MAIN(TestFaithfulSave)
#include "test_faithful_save.moc"
