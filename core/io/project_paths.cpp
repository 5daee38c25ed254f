#include "core/io/project_paths.h"

#include <QDir>
#include <QFileInfo>

namespace paynter::io {

namespace {

    bool inside(const QString& folder, const QString& path)
    {
        const QString prefix = folder.endsWith(QLatin1Char('/')) ? folder : folder + QLatin1Char('/');
        return path.startsWith(prefix);
    }

} // namespace

Result<QString> resolveProjectDataFile(
    const QString& projectDirectory, const QString& reference, const QString& location)
{
    const auto refuse = [&](const QString& why) {
        return Result<QString>::failure(location,
            QStringLiteral(
                "'%1' %2; a project may only refer to files in its own folder or below, by a relative "
                "path")
                .arg(reference, why));
    };
    if (reference.isEmpty())
        return Result<QString>::failure(
            location, QStringLiteral("expected the path of a file, relative to the project"));
    if (QDir::isAbsolutePath(reference) || reference.startsWith(QLatin1Char('~')))
        return refuse(QStringLiteral("is an absolute path"));
    const QDir base(projectDirectory.isEmpty() ? QDir::currentPath() : projectDirectory);
    const QString folder = QDir::cleanPath(base.absolutePath());
    const QString path = QDir::cleanPath(base.absoluteFilePath(reference));
    if (!inside(folder, path))
        return refuse(QStringLiteral("leads out of the project's folder"));
    const QFileInfo info(path);
    if (!info.exists())
        return Result<QString>::failure(
            location, QStringLiteral("file '%1' not found (looked for %2)").arg(reference, path));
    // Symbolic links are followed for the check, so a link cannot smuggle a path out.
    const QString canonicalFolder = QFileInfo(folder).canonicalFilePath();
    if (!inside(canonicalFolder, info.canonicalFilePath()))
        return refuse(QStringLiteral("is a link that leads out of the project's folder"));
    if (!info.isFile())
        return Result<QString>::failure(location, QStringLiteral("'%1' is not a file").arg(reference));
    return path;
}

Result<QString> fileInDirectory(
    const QString& directory, const QString& name, const QString& suffix, const QString& location)
{
    if (name.isEmpty() || name == QStringLiteral(".") || name == QStringLiteral("..")
        || name.contains(QLatin1Char('/')) || name.contains(QLatin1Char('\\')) || name.contains(QChar(0)))
        return Result<QString>::failure(location,
            QStringLiteral(
                "'%1' cannot be used as a file name (it must not be empty, '.', '..' or contain '/' or "
                "'\\')")
                .arg(name));
    return QDir(directory).filePath(name + suffix);
}

} // namespace paynter::io
