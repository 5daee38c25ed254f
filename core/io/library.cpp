#include "core/io/library.h"

#include "core/io/install_paths.h"
#include "core/io/project_file.h"

#include <QDir>
#include <QFileInfo>
#include <QRegularExpression>

namespace paynter::io {

QStringList librarySearchPath(const QString& fromDirectory)
{
    QStringList folders;
    if (!fromDirectory.isEmpty())
        folders << fromDirectory;
    for (const QString& folder :
        qEnvironmentVariable("PAYNTER_LIBRARY_PATH").split(QLatin1Char(':'), Qt::SkipEmptyParts))
        folders << folder;
    folders << shippedLibraryDirectory();
    QStringList unique;
    for (const QString& folder : folders) {
        const QString clean = QDir::cleanPath(folder);
        if (!unique.contains(clean))
            unique << clean;
    }
    return unique;
}

Result<LibraryComponent> findLibraryComponent(const QString& name, const QString& fromDirectory)
{
    static const QRegularExpression validName(QStringLiteral("^[A-Za-z0-9_][A-Za-z0-9_.-]*$"));
    if (!validName.match(name).hasMatch() || name.contains(QLatin1String("..")))
        return Result<LibraryComponent>::failure(QString(),
            QStringLiteral(
                "library component '%1': not a valid name (letters, digits, '_', '-', '.', no folders)")
                .arg(name));
    QStringList tried;
    for (const QString& folder : librarySearchPath(fromDirectory)) {
        const QString path = QDir(folder).filePath(name + QStringLiteral(".bgproj"));
        tried << path;
        if (!QFileInfo(path).isFile())
            continue;
        auto project = loadProjectFile(path);
        if (!project) {
            Diagnostics errors;
            for (const auto& d : project.errors())
                errors.error(QString(),
                    QStringLiteral("library component '%1' (%2): %3").arg(name, path, d.toString()));
            return errors;
        }
        return LibraryComponent { QFileInfo(path).absoluteFilePath(),
            std::make_shared<const Project>(std::move(project.value())) };
    }
    return Result<LibraryComponent>::failure(QString(),
        QStringLiteral("library component '%1' not found; looked for %2")
            .arg(name, tried.join(QStringLiteral(", "))));
}

Result<FlatModel> flattenProject(
    const Project& project, const QString& model, const QString& projectDirectory)
{
    FlattenOptions options;
    options.model = model;
    options.directory = projectDirectory;
    options.library = &findLibraryComponent;
    return flatten(project, options);
}

} // namespace paynter::io
