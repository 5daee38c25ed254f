#include "core/io/project_file.h"

#include "core/io/project_format.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>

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

} // namespace

Result<Project> loadProjectFile(const QString& path, Diagnostics* notes)
{
    const QFileInfo info(path);
    if (!info.exists())
        return Result<Project>::failure(
            path, QStringLiteral("cannot open %1: no such file").arg(shown(path)));
    if (info.isDir())
        return Result<Project>::failure(
            path, QStringLiteral("cannot open %1: it is a folder, not a project file").arg(shown(path)));
    const auto tooLarge = [&](qint64 size) {
        return Result<Project>::failure(path,
            QStringLiteral("cannot open %1: it is %2 MiB, and project files larger than %3 MiB are refused")
                .arg(shown(path), mebibytes(size), mebibytes(kMaxProjectFileSize)));
    };
    if (info.size() > kMaxProjectFileSize)
        return tooLarge(info.size());

    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return Result<Project>::failure(
            path, QStringLiteral("cannot open %1: %2").arg(shown(path), file.errorString()));
    // The size may have changed since it was checked (or be unknown, for a pipe), so the
    // limit is enforced on what is actually read too.
    const QByteArray contents = file.read(kMaxProjectFileSize + 1);
    if (contents.size() > kMaxProjectFileSize)
        return tooLarge(contents.size());
    if (file.error() != QFileDevice::NoError)
        return Result<Project>::failure(
            path, QStringLiteral("cannot read %1: %2").arg(shown(path), file.errorString()));
    return readProject(contents, QDir::toNativeSeparators(path), notes);
}

Diagnostics saveProjectFile(const Project& project, const QString& path)
{
    Diagnostics errors;
    const auto fail = [&](const QString& reason) {
        errors.error(path, QStringLiteral("cannot save %1: %2").arg(shown(path), reason));
        return errors;
    };
    const QByteArray contents = writeProject(project);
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
    return errors;
}

} // namespace paynter::io
