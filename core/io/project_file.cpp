#include "core/io/project_file.h"

#include "core/io/project_format.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>
#include <QStorageInfo>

namespace paynter::io {

namespace {

    QString shown(const QString& path)
    {
        return QLatin1Char('\'') + QDir::toNativeSeparators(path) + QLatin1Char('\'');
    }

    QString mebibytes(qint64 bytes)
    {
        return QString::number(double(bytes) / (1024.0 * 1024.0), 'f', 1);
    }

    // The file's bytes, with every check a load makes before parsing.
    Result<QByteArray> readProjectBytes(const QString& path)
    {
        const QFileInfo info(path);
        if (!info.exists())
            return Result<QByteArray>::failure(
                path, QStringLiteral("cannot open %1: no such file").arg(shown(path)));
        if (info.isDir())
            return Result<QByteArray>::failure(
                path, QStringLiteral("cannot open %1: it is a folder, not a project file").arg(shown(path)));
        const auto tooLarge = [&](qint64 size) {
            return Result<QByteArray>::failure(path,
                QStringLiteral(
                    "cannot open %1: it is %2 MiB, and project files larger than %3 MiB are refused")
                    .arg(shown(path), mebibytes(size), mebibytes(kMaxProjectFileSize)));
        };
        if (info.size() > kMaxProjectFileSize)
            return tooLarge(info.size());

        QFile file(path);
        if (!file.open(QIODevice::ReadOnly))
            return Result<QByteArray>::failure(
                path, QStringLiteral("cannot open %1: %2").arg(shown(path), file.errorString()));
        // The size may have changed since it was checked (or be unknown, for a pipe), so the
        // limit is enforced on what is actually read too.
        const QByteArray contents = file.read(kMaxProjectFileSize + 1);
        if (contents.size() > kMaxProjectFileSize)
            return tooLarge(contents.size());
        if (file.error() != QFileDevice::NoError)
            return Result<QByteArray>::failure(
                path, QStringLiteral("cannot read %1: %2").arg(shown(path), file.errorString()));
        return contents;
    }

    // A backup name next to `path` that is free or already holds exactly `contents`; "" if a
    // thousand names are all taken by other bytes.
    QString backupName(const QString& path, int version, const QByteArray& contents, bool& alreadyThere)
    {
        // Multi-argument arg(): a '%' in the path must not be taken for a placeholder.
        const QString base = QStringLiteral("%1.v%2").arg(path, QString::number(version));
        for (int k = 1; k <= 1000; ++k) {
            const QString candidate = k == 1 ? base + QStringLiteral(".bak")
                                             : QStringLiteral("%1-%2.bak").arg(base, QString::number(k));
            QFile existing(candidate);
            if (!existing.exists()) {
                alreadyThere = false;
                return candidate;
            }
            if (existing.size() == contents.size() && existing.open(QIODevice::ReadOnly)
                && existing.readAll() == contents) {
                alreadyThere = true;
                return candidate;
            }
        }
        return {};
    }

} // namespace

Result<QByteArray> readProjectFileBytes(const QString& path)
{
    return readProjectBytes(path);
}

Result<Project> loadProjectFile(const QString& path, Diagnostics* notes)
{
    const auto contents = readProjectBytes(path);
    if (!contents)
        return contents.errors();
    return readProject(contents.value(), QDir::toNativeSeparators(path), notes);
}

std::optional<ProjectText> readProjectText(const QString& path)
{
    const auto contents = readProjectBytes(path);
    if (!contents)
        return std::nullopt;
    int fileVersion = 0;
    auto project = readProject(contents.value(), path, nullptr, migrations(), kFormatVersion, &fileVersion);
    if (!project || fileVersion != kFormatVersion)
        return std::nullopt;
    return ProjectText { contents.value(), std::move(project).value() };
}

Result<OpenedProject> openProjectForEditing(const QString& path, Diagnostics* notes)
{
    return openProjectForEditing(path, notes, migrations(), kFormatVersion);
}

Result<OpenedProject> openProjectForEditing(
    const QString& path, Diagnostics* notes, std::span<const Migration> chain, int currentVersion)
{
    const auto contents = readProjectBytes(path);
    if (!contents)
        return contents.errors();
    OpenedProject opened;
    Diagnostics readNotes;
    auto project = readProject(contents.value(), QDir::toNativeSeparators(path), &readNotes, chain,
        currentVersion, &opened.fileVersion);
    if (!project)
        return project.errors();
    if (opened.fileVersion < currentVersion) {
        bool alreadyThere = false;
        opened.backupPath = backupName(path, opened.fileVersion, contents.value(), alreadyThere);
        const auto refuse = [&](const QString& reason) {
            return Result<OpenedProject>::failure(path,
                QStringLiteral("cannot open %1 for editing: it is in format version %2 and must be upgraded, "
                               "but %3")
                    .arg(shown(path), QString::number(opened.fileVersion), reason));
        };
        if (opened.backupPath.isEmpty())
            return refuse(QStringLiteral("there is no free name for a backup next to it"));
        if (!alreadyThere) {
            QSaveFile backup(opened.backupPath);
            if (!backup.open(QIODevice::WriteOnly) || backup.write(contents.value()) != contents->size()
                || !backup.commit())
                return refuse(QStringLiteral("the backup %1 cannot be written: %2")
                                  .arg(shown(opened.backupPath), backup.errorString()));
        }
        readNotes.warning(path,
            QStringLiteral("upgraded from format version %1 to %2; the original is kept as %3")
                .arg(QString::number(opened.fileVersion), QString::number(currentVersion),
                    shown(opened.backupPath)));
    }
    if (notes)
        notes->append(readNotes);
    opened.project = std::move(project).value();
    if (opened.fileVersion == currentVersion)
        opened.text = ProjectText { contents.value(), opened.project };
    return opened;
}

Diagnostics saveProjectFile(
    const Project& project, const QString& path, const ProjectText* previous, QByteArray* written)
{
    Diagnostics errors;
    const QByteArray contents = previous ? writeProject(project, *previous) : writeProject(project);
    const auto fail = [&](QString reason) {
        // A full disk often surfaces from the buffered write as "Unknown error"; the free
        // space says what is wrong.
        const QStorageInfo disk(QFileInfo(path).absolutePath());
        if (disk.isValid() && disk.bytesAvailable() >= 0 && disk.bytesAvailable() < contents.size() + 4096)
            reason = QStringLiteral("the disk is full (%1 KiB needed, %2 KiB free; %3)")
                         .arg(QString::number((contents.size() + 1023) / 1024),
                             QString::number(disk.bytesAvailable() / 1024), reason);
        errors.error(path, QStringLiteral("cannot save %1: %2").arg(shown(path), reason));
        return errors;
    };
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return fail(file.errorString());
    if (file.write(contents) != contents.size()) {
        const QString reason = file.errorString();
        file.cancelWriting();
        return fail(reason);
    }
    if (!file.commit())
        return fail(file.errorString());
    if (written)
        *written = contents;
    return errors;
}

} // namespace paynter::io
