#include "core/io/autosave.h"

#include "core/io/project_file.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QSaveFile>

#include <algorithm>

namespace paynter::io {

namespace {

    const QString kSuffix = QStringLiteral(".autosave");
    const QString kOriginSuffix = QStringLiteral(".origin");
    const QString kUntitledSuffix = QStringLiteral(".untitled.autosave");

    QString shown(const QString& path)
    {
        return QLatin1Char('\'') + QDir::toNativeSeparators(path) + QLatin1Char('\'');
    }

    // The hash only has to tell folders apart, not resist anyone; SHA-1 is in QtCore and,
    // unlike qHash, gives the same digits in every process and Qt version.
    QString pathDigest(const QString& absolutePath)
    {
        return QString::fromLatin1(
            QCryptographicHash::hash(absolutePath.toUtf8(), QCryptographicHash::Sha1).toHex().left(8));
    }

    QString originPath(const QString& autosave)
    {
        return autosave + kOriginSuffix;
    }

    Diagnostics writeSmallFile(const QString& path, const QByteArray& contents)
    {
        Diagnostics errors;
        QSaveFile file(path);
        if (!file.open(QIODevice::WriteOnly) || file.write(contents) != contents.size() || !file.commit())
            errors.error(path, QStringLiteral("cannot write %1: %2").arg(shown(path), file.errorString()));
        return errors;
    }

    Diagnostics removeIfPresent(const QString& path)
    {
        Diagnostics errors;
        QFile file(path);
        if (file.exists() && !file.remove())
            errors.error(path, QStringLiteral("cannot remove %1: %2").arg(shown(path), file.errorString()));
        return errors;
    }

    // The project a side file belongs to: its origin file, or for a hidden side file next to a
    // project, the name without the leading '.' and the suffix.
    QString projectOf(const QFileInfo& autosave)
    {
        QFile origin(originPath(autosave.filePath()));
        if (origin.open(QIODevice::ReadOnly))
            return QString::fromUtf8(origin.read(64 * 1024)).trimmed();
        const QString name = autosave.fileName();
        if (name.endsWith(kUntitledSuffix) || !name.startsWith(QLatin1Char('.')))
            return {};
        return autosave.dir().filePath(name.mid(1, name.size() - 1 - kSuffix.size()));
    }

} // namespace

Result<QString> autosavePath(const AutosaveSlot& slot)
{
    if (slot.projectPath.isEmpty()) {
        static const QRegularExpression safeName(QStringLiteral("^[A-Za-z0-9_-]{1,64}$"));
        if (slot.autosaveFolder.isEmpty())
            return Result<QString>::failure(QStringLiteral("autosave"),
                QStringLiteral(
                    "a document that was never saved can only be autosaved to an autosave folder"));
        if (!safeName.match(slot.untitledName).hasMatch())
            return Result<QString>::failure(QStringLiteral("autosave"),
                QStringLiteral("untitled name '%1' must be 1 to 64 letters, digits, '-' or '_'")
                    .arg(slot.untitledName.left(80)));
        return QDir(slot.autosaveFolder).filePath(slot.untitledName + kUntitledSuffix);
    }
    const QFileInfo project(slot.projectPath);
    if (slot.autosaveFolder.isEmpty())
        return project.dir().filePath(QLatin1Char('.') + project.fileName() + kSuffix);
    return QDir(slot.autosaveFolder)
        .filePath(project.fileName() + QLatin1Char('.') + pathDigest(project.absoluteFilePath()) + kSuffix);
}

Diagnostics writeAutosave(const Project& project, const AutosaveSlot& slot, const ProjectText* previous)
{
    const auto path = autosavePath(slot);
    if (!path)
        return path.errors();
    if (!slot.autosaveFolder.isEmpty()) {
        Diagnostics errors;
        if (!QDir().mkpath(slot.autosaveFolder)) {
            errors.error(slot.autosaveFolder,
                QStringLiteral("cannot create the autosave folder %1").arg(shown(slot.autosaveFolder)));
            return errors;
        }
        // The origin goes first: an autosave without one would be orphaned, an origin
        // without an autosave is ignored.
        if (!slot.projectPath.isEmpty()) {
            errors = writeSmallFile(
                originPath(path.value()), QFileInfo(slot.projectPath).absoluteFilePath().toUtf8() + '\n');
            if (errors.hasErrors())
                return errors;
        }
    }
    return saveProjectFile(project, path.value(), previous);
}

Diagnostics discardAutosave(const AutosaveSlot& slot)
{
    const auto path = autosavePath(slot);
    if (!path)
        return path.errors();
    Diagnostics errors = removeIfPresent(path.value());
    errors.append(removeIfPresent(originPath(path.value())));
    return errors;
}

std::vector<RecoverableFile> findRecoverable(const QString& folder)
{
    std::vector<RecoverableFile> found;
    const QFileInfoList entries = QDir(folder).entryInfoList(
        { QLatin1Char('*') + kSuffix }, QDir::Files | QDir::Hidden | QDir::NoDotAndDotDot, QDir::Name);
    for (const QFileInfo& entry : entries) {
        RecoverableFile file;
        file.autosavePath = entry.filePath();
        file.projectPath = projectOf(entry);
        file.autosaved = entry.lastModified();
        const QFileInfo project(file.projectPath);
        if (!file.projectPath.isEmpty() && project.exists())
            file.projectModified = project.lastModified();
        file.newerThanProject = !file.projectModified.isValid() || file.autosaved > file.projectModified;
        found.push_back(std::move(file));
    }
    std::stable_sort(found.begin(), found.end(),
        [](const RecoverableFile& a, const RecoverableFile& b) { return a.autosaved < b.autosaved; });
    return found;
}

Result<Project> recoverAutosave(const QString& autosavePath, Diagnostics* notes)
{
    return loadProjectFile(autosavePath, notes);
}

} // namespace paynter::io
