// A project file is data. Opening, checking and running one never runs a program and never
// writes anywhere but where the user asked; the files it refers to are found by the rule
// in core/io/project_paths.h (data files inside the project's folder, library components by
// name in the library roots) and reported when refused or missing.
#include "core/experiment/compiled_model.h"
#include "core/experiment/transient.h"
#include "core/io/library.h"
#include "core/io/project_file.h"
#include "core/io/project_format.h"
#include "core/io/project_paths.h"
#include "core/io/result_files.h"
#include "core/kinds/run_experiment.h"
#include "core/model/document.h"
#include "support/project_support.h"

#include <QDateTime>
#include <QDirIterator>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <map>

using namespace paynter;

namespace {

void writeAll(const QString& path, const QByteArray& bytes)
{
    QDir().mkpath(QFileInfo(path).path());
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    QCOMPARE(file.write(bytes), bytes.size());
}

// Path -> (size, modification time) of everything under a folder, links included.
std::map<QString, std::pair<qint64, QDateTime>> snapshot(const QString& folder)
{
    std::map<QString, std::pair<qint64, QDateTime>> files;
    QDirIterator it(folder, QDir::AllEntries | QDir::Hidden | QDir::System | QDir::NoDotAndDotDot,
        QDirIterator::Subdirectories);
    while (it.hasNext()) {
        const QFileInfo info(it.next());
        files[info.filePath()] = { info.size(), info.lastModified() };
    }
    return files;
}

QString firstError(const Diagnostics& d)
{
    return d.empty() ? QString() : d.items().front().toString();
}

} // namespace

class TestProjectSafety : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void dataFilesResolveOnlyInsideTheProjectFolder()
    {
        QTemporaryDir root;
        const QString project = root.filePath(QStringLiteral("project"));
        writeAll(project + QStringLiteral("/data/ok.csv"), "0,1\n");
        writeAll(root.filePath(QStringLiteral("secret.csv")), "0,42\n");
        QVERIFY(
            QFile::link(root.filePath(QStringLiteral("secret.csv")), project + QStringLiteral("/link.csv")));
        QVERIFY(QFile::link(
            project + QStringLiteral("/data/ok.csv"), project + QStringLiteral("/inner-link.csv")));

        const auto resolve = [&](const QString& reference) {
            return io::resolveProjectDataFile(project, reference, QStringLiteral("here"));
        };
        QCOMPARE(resolve(QStringLiteral("data/ok.csv")).value(), project + QStringLiteral("/data/ok.csv"));
        QCOMPARE(resolve(QStringLiteral("data/../data/./ok.csv")).value(),
            project + QStringLiteral("/data/ok.csv"));
        QVERIFY(resolve(QStringLiteral("inner-link.csv")).ok()); // a link that stays inside is fine
        const struct {
            QString reference;
            QString reason;
        } refused[] = {
            { QStringLiteral("../secret.csv"), QStringLiteral("leads out of the project's folder") },
            { QStringLiteral("../../etc/passwd"), QStringLiteral("leads out of the project's folder") },
            { QStringLiteral("data/../../secret.csv"), QStringLiteral("leads out of the project's folder") },
            { QStringLiteral("/etc/passwd"), QStringLiteral("is an absolute path") },
            { root.filePath(QStringLiteral("secret.csv")), QStringLiteral("is an absolute path") },
            { QStringLiteral("~/secret.csv"), QStringLiteral("is an absolute path") },
            { QStringLiteral("link.csv"), QStringLiteral("is a link that leads out") },
            { QStringLiteral("missing.csv"),
                QStringLiteral("not found (looked for %1/missing.csv)").arg(project) },
            { QStringLiteral("data"), QStringLiteral("is not a file") },
            { QString(), QStringLiteral("expected the path of a file") },
        };
        for (const auto& r : refused) {
            const auto result = resolve(r.reference);
            QVERIFY2(!result.ok(), qPrintable(r.reference));
            QCOMPARE(result.errors().items().front().location, QStringLiteral("here"));
            QVERIFY2(result.errorText().contains(r.reason), qPrintable(result.errorText()));
        }
    }

    void fitDataOutsideTheProjectIsRefused()
    {
        QTemporaryDir dir;
        Project p = test::loadExample(QStringLiteral("projects/examples/mass-spring-damper.bgproj"));
        const auto fit = std::find_if(p.experiments.begin(), p.experiments.end(),
            [](const Experiment& e) { return e.kind == QStringLiteral("fit"); });
        QVERIFY(fit != p.experiments.end());
        for (const QString& data :
            { QStringLiteral("../../../../../../etc/passwd"), QStringLiteral("/etc/passwd") }) {
            fit->analysis.insert(QStringLiteral("data"), data);
            const auto result = runExperiment(p, *fit, {}, nullptr, dir.path());
            QVERIFY(!result.ok());
            const Diagnostic& d = result.errors().items().front();
            QVERIFY2(d.location.startsWith(QStringLiteral("experiment '%1': analysis.data").arg(fit->name)),
                qPrintable(d.toString()));
            QVERIFY2(d.message.contains(QStringLiteral("may only refer to files in its own folder")),
                qPrintable(d.toString()));
            QVERIFY(!d.message.contains(QStringLiteral("root:"))); // nothing of the file was read
        }
    }

    void libraryComponentsAreNamesNotPaths()
    {
        QTemporaryDir dir;
        for (const QString& name : { QStringLiteral("../../etc/passwd"), QStringLiteral("/etc/passwd"),
                 QStringLiteral("sub/x"), QStringLiteral(".."), QStringLiteral("..hidden"), QString() }) {
            const auto found = io::findLibraryComponent(name, dir.path());
            QVERIFY2(!found.ok(), qPrintable(name));
            QVERIFY2(found.errorText().contains(QStringLiteral("not a valid name")),
                qPrintable(found.errorText()));
        }
        // Through a project: the instance is named in the error.
        Project p;
        Element instance;
        instance.id = ElementId { 1 };
        instance.kind = ElementKind::Submodel;
        instance.name = QStringLiteral("evil");
        instance.settings.insert(QStringLiteral("library"), QStringLiteral("../../etc/passwd"));
        p.graph.elements.emplace(instance.id, instance);
        const auto built = CompiledModel::build(p, {}, {}, dir.path());
        QVERIFY(!built.ok());
        QVERIFY2(built.errorText().contains(QStringLiteral("evil"))
                && built.errorText().contains(QStringLiteral("not a valid name")),
            qPrintable(built.errorText()));
        // A missing component lists where it was looked for, the project's folder first.
        const auto missing = io::findLibraryComponent(QStringLiteral("no-such-component"), dir.path());
        QVERIFY(!missing.ok());
        QVERIFY2(missing.errorText().contains(
                     QDir(dir.path()).filePath(QStringLiteral("no-such-component.bgproj"))),
            qPrintable(missing.errorText()));
    }

    void submodelNestingIsLimited()
    {
        // d0 holds an instance of d1, which holds one of d2, ... 40 levels.
        Project p;
        for (int level = 0; level < 40; ++level) {
            SubmodelDefinition d;
            d.name = QStringLiteral("d%1").arg(level);
            Element inner;
            inner.id = ElementId { 1 };
            inner.kind = ElementKind::Submodel;
            inner.name = QStringLiteral("i%1").arg(level + 1);
            inner.settings.insert(QStringLiteral("definition"), QStringLiteral("d%1").arg(level + 1));
            if (level < 39)
                d.graph.elements.emplace(inner.id, inner);
            p.submodels.push_back(d);
        }
        Element top;
        top.id = ElementId { 1 };
        top.kind = ElementKind::Submodel;
        top.name = QStringLiteral("i0");
        top.settings.insert(QStringLiteral("definition"), QStringLiteral("d0"));
        p.graph.elements.emplace(top.id, top);
        const auto deep = CompiledModel::build(p);
        QVERIFY(!deep.ok());
        QVERIFY2(deep.errorText().contains(QStringLiteral("submodels nest deeper than 32 levels")),
            qPrintable(deep.errorText()));

        // A definition that contains itself is a cycle, named as such, not a stack overflow.
        p.submodels.resize(1);
        p.submodels[0].graph.elements.begin()->second.settings.insert(
            QStringLiteral("definition"), QStringLiteral("d0"));
        const auto cycle = CompiledModel::build(p);
        QVERIFY(!cycle.ok());
        QVERIFY2(cycle.errorText().contains(QStringLiteral("recursive submodel definition: d0 -> d0")),
            qPrintable(cycle.errorText()));
    }

    void resultFilesStayInTheOutputFolder()
    {
        QTemporaryDir root;
        const QString out = root.filePath(QStringLiteral("out"));
        ExperimentResult result;
        result.independent = { 0.0, 1.0 };
        for (const QString& name : { QStringLiteral("../escaped"), QStringLiteral("a/b"),
                 QStringLiteral(".."), QStringLiteral("x\\y") }) {
            result.experiment = name;
            const auto written = io::writeResultFiles(result, out);
            QVERIFY2(!written.ok(), qPrintable(name));
            QVERIFY2(written.errorText().contains(QStringLiteral("cannot be used as a file name")),
                qPrintable(written.errorText()));
        }
        QVERIFY(!QFileInfo::exists(root.filePath(QStringLiteral("escaped.csv"))));
        result.experiment = QStringLiteral("fine");
        QVERIFY(io::writeResultFiles(result, out).ok());
        QVERIFY(QFileInfo::exists(out + QStringLiteral("/fine.csv")));
    }

    void openingAndCompilingShippedProjectsWritesNothing()
    {
        // Copies of every shipped project and component, opened, listed and compiled: the
        // tree (and the folder above it) stays byte for byte, time for time, as it was.
        QTemporaryDir root;
        const QString tree = root.filePath(QStringLiteral("copy"));
        int projects = 0;
        for (const QString& folder : { QStringLiteral("projects"), QStringLiteral("resources") }) {
            QDirIterator it(test::sourcePath(folder), { QStringLiteral("*.bgproj"), QStringLiteral("*.csv") },
                QDir::Files, QDirIterator::Subdirectories);
            while (it.hasNext()) {
                const QString source = it.next();
                const QString target = tree + source.mid(test::sourcePath(QString()).size() - 1);
                QDir().mkpath(QFileInfo(target).path());
                QVERIFY(QFile::copy(source, target));
            }
        }
        const auto before = snapshot(root.path());
        QDirIterator it(tree, { QStringLiteral("*.bgproj") }, QDir::Files, QDirIterator::Subdirectories);
        while (it.hasNext()) {
            const QString path = it.next();
            auto document = Document::open(path);
            QVERIFY2(document.ok(), qPrintable(document.errorText()));
            const auto compiled
                = CompiledModel::build(document.value()->project(), {}, {}, QFileInfo(path).absolutePath());
            if (!compiled) // components with open ports do not compile alone; they must say so
                QVERIFY(!firstError(compiled.errors()).isEmpty());
            ++projects;
        }
        QVERIFY(projects > 5);
        QVERIFY(snapshot(root.path()) == before);
        qInfo("%d shipped projects opened and compiled from a copy; nothing was written", projects);
    }

    void shellTextInAProjectIsNeverExecuted()
    {
        QTemporaryDir dir;
        const QString marker = dir.filePath(QStringLiteral("pwned"));
        const QString shell = QStringLiteral("$(touch %1)`touch %1`;touch %1|touch %1").arg(marker);
        Project p = test::loadExample(QStringLiteral("projects/examples/rc-circuit.bgproj"));
        p.name = shell;
        p.description = shell;
        p.parameters.push_back({ QStringLiteral("s"), shell, shell, shell });
        p.graph.elements.begin()->second.settings.insert(QStringLiteral("library"), shell);
        p.outputs.push_back({ shell, shell, shell });
        Experiment e = p.experiments.front();
        e.name = shell;
        e.kind = QStringLiteral("fit");
        e.analysis.insert(QStringLiteral("data"), shell);
        e.analysis.insert(QStringLiteral("experiment"), p.experiments.front().name);
        p.experiments.push_back(e);
        const QString path = dir.filePath(QStringLiteral("shell.bgproj"));
        QVERIFY(io::saveProjectFile(p, path).empty());
        const auto loaded = io::loadProjectFile(path);
        if (loaded) {
            CompiledModel::build(loaded.value(), {}, {}, dir.path());
            for (const auto& experiment : loaded->experiments)
                runExperiment(loaded.value(), experiment, {}, nullptr, dir.path());
        }
        QVERIFY(!QFileInfo::exists(marker));
    }

    void coreNeverStartsProcesses()
    {
        // The core links QtCore only and runs no other program; a call that starts one
        // anywhere in core/ would make "a project is data" a matter of luck.
        const QStringList forbidden = { QStringLiteral("\\bQProcess\\b"),
            QStringLiteral("(?<![\\w.>])system\\s*\\("), QStringLiteral("\\bpopen\\s*\\("),
            QStringLiteral("\\bexec[lv]p?e?\\s*\\("), QStringLiteral("\\bv?fork\\s*\\("),
            QStringLiteral("\\bposix_spawn"), QStringLiteral("\\bdlopen\\b"),
            QStringLiteral("\\bQLibrary\\b"), QStringLiteral("\\bQPluginLoader\\b") };
        int files = 0;
        QDirIterator it(test::sourcePath(QStringLiteral("core")),
            { QStringLiteral("*.cpp"), QStringLiteral("*.h") }, QDir::Files, QDirIterator::Subdirectories);
        while (it.hasNext()) {
            QFile file(it.next());
            QVERIFY(file.open(QIODevice::ReadOnly));
            const QString text = QString::fromUtf8(file.readAll());
            for (const QString& pattern : forbidden) {
                const auto match = QRegularExpression(pattern).match(text);
                QVERIFY2(!match.hasMatch(),
                    qPrintable(QStringLiteral("%1 uses '%2'").arg(file.fileName(), match.captured())));
            }
            ++files;
        }
        QVERIFY(files > 50);
    }
};

QTEST_GUILESS_MAIN(TestProjectSafety)
#include "test_project_safety.moc"
