// Autosave, recovery and opening for editing: where side files go, that nothing else is
// written, that loading never touches the file, that a newer format is refused untouched,
// and that migrating an older one backs it up first.
#include "core/io/autosave.h"
#include "core/io/project_file.h"
#include "core/io/project_format.h"
#include "core/model/document.h"
#include "support/file_faults.h"
#include "support/testsupport.h"

#include <QDateTime>
#include <QDirIterator>
#include <QFile>
#include <QFileInfo>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <map>

using namespace paynter;

namespace {

Project sample(const QString& name)
{
    Project p;
    p.name = name;
    p.parameters = { { QStringLiteral("k"), QStringLiteral("100"), QStringLiteral("N/m"), QString() } };
    Element c;
    c.id = ElementId { 1 };
    c.kind = ElementKind::C;
    c.name = QStringLiteral("spring");
    c.parameters.insert(QStringLiteral("C"), QStringLiteral("1/k"));
    p.graph.elements.emplace(c.id, c);
    return p;
}

QByteArray readAll(const QString& path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

void writeAll(const QString& path, const QByteArray& bytes)
{
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    QCOMPARE(file.write(bytes), bytes.size());
}

// Every file under a folder with its bytes, to prove what an operation did not write.
std::map<QString, QByteArray> snapshot(const QString& folder)
{
    std::map<QString, QByteArray> files;
    QDirIterator it(folder, QDir::Files | QDir::Hidden | QDir::NoDotAndDotDot, QDirIterator::Subdirectories);
    while (it.hasNext()) {
        const QString path = it.next();
        files[path] = readAll(path);
    }
    return files;
}

// A test-only step 1 -> 2 of the format: the real chain is empty while version 1 is the
// only one, so the backup is exercised by pretending this Paynter writes version 2.
QStringList renameTitle(QJsonObject& root)
{
    if (root.contains(QStringLiteral("title")))
        root.insert(QStringLiteral("name"), root.take(QStringLiteral("title")));
    return { QStringLiteral("renamed 'title' to 'name'") };
}
const io::Migration kTestChain[] = { { 1, &renameTitle } };

QByteArray versionOneWithTitle()
{
    return "{\n  \"formatVersion\": 1,\n  \"title\": \"old style\"\n}\n";
}

} // namespace

class TestAutosave : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void autosaveNextToTheProject()
    {
        QTemporaryDir dir;
        const QString project = dir.filePath(QStringLiteral("model.bgproj"));
        QVERIFY(io::saveProjectFile(sample(QStringLiteral("saved")), project).empty());
        const QByteArray savedBytes = readAll(project);
        const QDateTime savedTime = QFileInfo(project).lastModified();

        const io::AutosaveSlot slot { project, QString(), QString() };
        QCOMPARE(io::autosavePath(slot).value(), dir.filePath(QStringLiteral(".model.bgproj.autosave")));
        const Project edited = sample(QStringLiteral("edited"));
        QVERIFY(io::writeAutosave(edited, slot).empty());
        QCOMPARE(readAll(project), savedBytes);
        QCOMPARE(QFileInfo(project).lastModified(), savedTime);
        QCOMPARE(snapshot(dir.path()).size(), std::size_t(2)); // the project and its side file

        const auto found = io::findRecoverable(dir.path());
        QCOMPARE(found.size(), std::size_t(1));
        QCOMPARE(found.front().projectPath, project);
        QVERIFY(found.front().projectModified.isValid());
        const auto recovered = io::recoverAutosave(found.front().autosavePath);
        QVERIFY2(recovered.ok(), qPrintable(recovered.errorText()));
        QVERIFY(recovered.value() == edited);

        QVERIFY(io::discardAutosave(slot).empty());
        QVERIFY(io::findRecoverable(dir.path()).empty());
        QVERIFY(io::discardAutosave(slot).empty()); // nothing to discard is fine
        QCOMPARE(readAll(project), savedBytes);
    }

    void autosaveFolderKeepsProjectsOfTheSameNameApart()
    {
        QTemporaryDir projects, autosaves;
        const QString a = projects.filePath(QStringLiteral("a/model.bgproj"));
        const QString b = projects.filePath(QStringLiteral("b/model.bgproj"));
        QVERIFY(QDir().mkpath(QFileInfo(a).path()) && QDir().mkpath(QFileInfo(b).path()));
        QVERIFY(io::saveProjectFile(sample(QStringLiteral("a")), a).empty());
        QVERIFY(io::saveProjectFile(sample(QStringLiteral("b")), b).empty());
        const auto before = snapshot(projects.path());

        const QString folder = autosaves.filePath(QStringLiteral("nested/autosave"));
        const io::AutosaveSlot slotA { a, folder, QString() }, slotB { b, folder, QString() };
        QVERIFY(io::autosavePath(slotA).value() != io::autosavePath(slotB).value());
        QVERIFY(io::writeAutosave(sample(QStringLiteral("a edited")), slotA).empty());
        QVERIFY(io::writeAutosave(sample(QStringLiteral("b edited")), slotB).empty());
        QVERIFY(snapshot(projects.path()) == before); // nothing written next to the projects

        const auto found = io::findRecoverable(folder);
        QCOMPARE(found.size(), std::size_t(2));
        QStringList owners;
        for (const auto& f : found) {
            owners << f.projectPath;
            const auto p = io::recoverAutosave(f.autosavePath);
            QVERIFY(p.ok());
            QCOMPARE(p->name, QFileInfo(f.projectPath).dir().dirName() + QStringLiteral(" edited"));
        }
        owners.sort();
        QCOMPARE(owners, (QStringList { QFileInfo(a).absoluteFilePath(), QFileInfo(b).absoluteFilePath() }));

        QVERIFY(io::discardAutosave(slotA).empty());
        QCOMPARE(io::findRecoverable(folder).size(), std::size_t(1));
        QCOMPARE(snapshot(folder).size(), std::size_t(2)); // b's autosave and its origin
    }

    void untitledDocumentsNeedAnAutosaveFolder()
    {
        QTemporaryDir dir;
        const auto noFolder = io::autosavePath({ QString(), QString(), QStringLiteral("untitled-1") });
        QVERIFY(!noFolder.ok());
        QVERIFY(noFolder.errorText().contains(QStringLiteral("never saved")));
        const auto badName = io::autosavePath({ QString(), dir.path(), QStringLiteral("../../etc/x") });
        QVERIFY(!badName.ok());
        QVERIFY(badName.errorText().contains(QStringLiteral("letters, digits")));

        const io::AutosaveSlot slot { QString(), dir.path(), QStringLiteral("untitled-1") };
        QVERIFY(io::writeAutosave(sample(QStringLiteral("new")), slot).empty());
        const auto found = io::findRecoverable(dir.path());
        QCOMPARE(found.size(), std::size_t(1));
        QVERIFY(found.front().projectPath.isEmpty());
        QVERIFY(found.front().newerThanProject);
        QCOMPARE(io::recoverAutosave(found.front().autosavePath)->name, QStringLiteral("new"));
    }

    void autosaveOfAProjectThatIsGoneIsNewer()
    {
        QTemporaryDir dir;
        const QString project = dir.filePath(QStringLiteral("gone.bgproj"));
        QVERIFY(io::writeAutosave(sample(QStringLiteral("x")), { project, QString(), QString() }).empty());
        const auto found = io::findRecoverable(dir.path());
        QCOMPARE(found.size(), std::size_t(1));
        QCOMPARE(found.front().projectPath, project);
        QVERIFY(!found.front().projectModified.isValid());
        QVERIFY(found.front().newerThanProject);
    }

    void loadingAndOpeningNeverModifyTheFile()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("p.bgproj"));
        QVERIFY(io::saveProjectFile(sample(QStringLiteral("p")), path).empty());
        QFile::setPermissions(path, QFileDevice::ReadOwner); // a read-only file opens fine
        const auto before = snapshot(dir.path());
        const QDateTime modified = QFileInfo(path).lastModified();
        QVERIFY(io::loadProjectFile(path).ok());
        const auto opened = io::openProjectForEditing(path);
        QVERIFY(opened.ok());
        QVERIFY(opened->backupPath.isEmpty());
        QCOMPARE(opened->fileVersion, io::kFormatVersion);
        QVERIFY(Document::open(path).ok());
        QVERIFY(snapshot(dir.path()) == before);
        QCOMPARE(QFileInfo(path).lastModified(), modified);
    }

    void newerFormatIsRefusedWithoutTouchingTheFile()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("future.bgproj"));
        writeAll(path, "{ \"formatVersion\": 99, \"name\": \"from the future\" }\n");
        const auto before = snapshot(dir.path());
        const QDateTime modified = QFileInfo(path).lastModified();
        for (int attempt = 0; attempt < 3; ++attempt) {
            const auto opened = attempt == 0 ? io::openProjectForEditing(path).errors()
                : attempt == 1               ? io::loadProjectFile(path).errors()
                                             : Document::open(path).errors();
            QVERIFY(opened.hasErrors());
            QVERIFY2(opened.toString().contains(QStringLiteral("version 99 is newer")),
                qPrintable(opened.toString()));
        }
        QVERIFY(snapshot(dir.path()) == before); // no backup, no change
        QCOMPARE(QFileInfo(path).lastModified(), modified);
    }

    void migrationWritesABackupFirst()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("old.bgproj"));
        writeAll(path, versionOneWithTitle());
        const QDateTime modified = QFileInfo(path).lastModified();

        Diagnostics notes;
        const auto opened = io::openProjectForEditing(path, &notes, kTestChain, 2);
        QVERIFY2(opened.ok(), qPrintable(opened.errorText()));
        QCOMPARE(opened->fileVersion, 1);
        QCOMPARE(opened->project.name, QStringLiteral("old style")); // the migration ran
        QCOMPARE(opened->backupPath, path + QStringLiteral(".v1.bak"));
        QCOMPARE(readAll(opened->backupPath), versionOneWithTitle());
        QCOMPARE(readAll(path), versionOneWithTitle()); // the original is untouched
        QCOMPARE(QFileInfo(path).lastModified(), modified);
        QVERIFY2(notes.toString().contains(QStringLiteral("kept as '%1'").arg(opened->backupPath)),
            qPrintable(notes.toString()));
        QVERIFY(notes.toString().contains(QStringLiteral("renamed 'title' to 'name'")));

        // Opening again reuses the identical backup; a backup with other bytes is kept.
        QVERIFY(io::openProjectForEditing(path, nullptr, kTestChain, 2)->backupPath == opened->backupPath);
        writeAll(opened->backupPath, "something else");
        const auto third = io::openProjectForEditing(path, nullptr, kTestChain, 2);
        QCOMPARE(third->backupPath, path + QStringLiteral(".v1-2.bak"));
        QCOMPARE(readAll(opened->backupPath), QByteArray("something else"));
        QCOMPARE(readAll(third->backupPath), versionOneWithTitle());
        QCOMPARE(snapshot(dir.path()).size(), std::size_t(3));
    }

    void migrationIsRefusedWhenNoBackupCanBeWritten()
    {
        QTemporaryDir dir;
        const QString folder = dir.filePath(QStringLiteral("locked"));
        QVERIFY(QDir().mkpath(folder));
        const QString path = folder + QStringLiteral("/old.bgproj");
        writeAll(path, versionOneWithTitle());
        Result<io::OpenedProject> opened = Diagnostic::error(QString(), QStringLiteral("not run"));
        QString how;
        {
            test::ReadOnlyFolder locked(folder);
            QVERIFY2(locked.active(), "cannot make a folder read-only here");
            how = locked.how();
            opened = io::openProjectForEditing(path, nullptr, kTestChain, 2);
        }
        qInfo("read-only folder made by %s", qPrintable(how));
        QVERIFY(!opened.ok());
        QVERIFY2(opened.errorText().contains(QStringLiteral("must be upgraded, but the backup")),
            qPrintable(opened.errorText()));
        QCOMPARE(readAll(path), versionOneWithTitle());
        QCOMPARE(snapshot(folder).size(), std::size_t(1));
    }

    void documentStaysOpenAndModifiedWhenSavingFails()
    {
        QTemporaryDir dir;
        const QString folder = dir.filePath(QStringLiteral("locked"));
        QVERIFY(QDir().mkpath(folder));
        const QString path = folder + QStringLiteral("/p.bgproj");
        QVERIFY(io::saveProjectFile(sample(QStringLiteral("on disk")), path).empty());
        const QByteArray onDisk = readAll(path);

        auto document = Document::open(path);
        QVERIFY(document.ok());
        Document& doc = *document.value();
        QVERIFY(doc.setElementParameter(ElementId { 1 }, QStringLiteral("C"), QStringLiteral("2/k")));
        QVERIFY(doc.isModified());
        const Project edited = doc.project();

        Diagnostics errors;
        {
            test::ReadOnlyFolder locked(folder);
            QVERIFY2(locked.active(), "cannot make a folder read-only here");
            errors = doc.save(path);
        }
        QVERIFY(errors.hasErrors());
        QVERIFY2(errors.toString().contains(QStringLiteral("cannot save '%1': ").arg(path)),
            qPrintable(errors.toString()));
        QVERIFY(doc.isModified());
        QCOMPARE(doc.filePath(), path);
        QVERIFY(doc.project() == edited);
        QCOMPARE(readAll(path), onDisk);

        // Save As into another unwritable place keeps the old path too.
        errors = {};
        const QString elsewhere = dir.filePath(QStringLiteral("no/such/folder/p.bgproj"));
        QVERIFY(doc.save(elsewhere).hasErrors());
        QCOMPARE(doc.filePath(), path);
        QVERIFY(doc.isModified());
    }

    void fullDiskGivesAClearErrorAndKeepsTheOldFile()
    {
        // The old file fits, the new one does not.
        Project big = sample(QStringLiteral("big"));
        big.description = QString(200000, QLatin1Char('x'));
        test::FullDisk disk(64 * 1024);
        QVERIFY2(disk.active(), "cannot make a full disk here");
        qInfo("full disk made by %s", qPrintable(disk.how()));
        const QString path = disk.folder() + QStringLiteral("/p.bgproj");
        QVERIFY(io::saveProjectFile(sample(QStringLiteral("small")), path).empty());
        const QByteArray old = readAll(path);

        Document doc(big);
        doc.setModified(true);
        const Diagnostics errors = doc.save(path);
        QVERIFY(errors.hasErrors());
        const QString message = errors.toString();
        QVERIFY2(message.contains(QStringLiteral("cannot save '%1': ").arg(path)), qPrintable(message));
        QVERIFY2(message.size() > QStringLiteral("%1: cannot save '%1': ").arg(path).size(),
            "the OS reason is missing");
        qInfo("full-disk message: %s", qPrintable(message));
        QVERIFY(doc.isModified());
        QVERIFY(doc.filePath().isEmpty());
        QCOMPARE(readAll(path), old);
        QVERIFY(io::loadProjectFile(path).ok());
        // No partial temporary file is left to fill the disk further.
        QCOMPARE(QDir(disk.folder()).entryList(QDir::Files | QDir::Hidden).size(), 1);

        // An autosave on the same full disk fails the same clear way.
        const Diagnostics autosave = io::writeAutosave(big, { path, QString(), QString() });
        QVERIFY(autosave.hasErrors());
        QVERIFY(autosave.toString().contains(QStringLiteral("cannot save")));
    }
};

QTEST_GUILESS_MAIN(TestAutosave)
#include "test_autosave.moc"
