#include "core/io/library.h"

#include "core/io/install_paths.h"
#include "core/io/project_file.h"
#include "core/io/project_format.h"

#include <QDir>
#include <QFileInfo>
#include <QRegularExpression>

#include <map>
#include <mutex>

namespace paynter::io {

namespace {

    // A component is read at every run that instantiates it (each GUI run, each study
    // child compiled afresh): parsing the flagship's two was a fifth of its compile. The
    // parsed project is kept while the file holds the same bytes, so an edited component
    // is read afresh at the next run; only the bytes are read each time.
    Result<std::shared_ptr<const Project>> readComponent(const QString& path, const QString& absolutePath)
    {
        struct Parsed {
            QByteArray bytes;
            std::shared_ptr<const Project> project;
        };
        static std::mutex mutex;
        static std::map<QString, Parsed> parsed; // by absolute path
        auto bytes = readProjectFileBytes(path);
        if (!bytes)
            return Result<std::shared_ptr<const Project>>(bytes.errors());
        {
            const std::lock_guard lock(mutex);
            if (const auto it = parsed.find(absolutePath);
                it != parsed.end() && it->second.bytes == bytes.value())
                return it->second.project;
        }
        auto project = readProject(bytes.value(), QDir::toNativeSeparators(path));
        if (!project)
            return Result<std::shared_ptr<const Project>>(project.errors());
        auto shared = std::make_shared<const Project>(std::move(project.value()));
        const std::lock_guard lock(mutex);
        parsed.insert_or_assign(absolutePath, Parsed { std::move(bytes.value()), shared });
        return shared;
    }

} // namespace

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
        const QString absolute = QFileInfo(path).absoluteFilePath();
        auto project = readComponent(path, absolute);
        if (!project) {
            Diagnostics errors;
            for (const auto& d : project.errors())
                errors.error(QString(),
                    QStringLiteral("library component '%1' (%2): %3").arg(name, path, d.toString()));
            return errors;
        }
        return LibraryComponent { absolute, std::move(project.value()) };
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
