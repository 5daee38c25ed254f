#include "core/io/project_format.h"

#include "core/io/json_patch.h"
#include "core/io/json_reader.h"
#include "core/io/project_reader.h"
#include "core/io/project_writer.h"
#include "core/util/text.h"

#include <QJsonDocument>
#include <QJsonParseError>

#include <algorithm>
#include <limits>

namespace paynter::io {

QString linearSolverName(LinearSolverKind kind)
{
    switch (kind) {
    case LinearSolverKind::Auto:
        return QStringLiteral("auto");
    case LinearSolverKind::Dense:
        return QStringLiteral("dense");
    case LinearSolverKind::Band:
        return QStringLiteral("band");
    }
    return {};
}

bool linearSolverFromName(const QString& name, LinearSolverKind& kind)
{
    for (auto candidate : { LinearSolverKind::Auto, LinearSolverKind::Dense, LinearSolverKind::Band })
        if (linearSolverName(candidate) == name.toLower()) {
            kind = candidate;
            return true;
        }
    return false;
}

namespace {

    using text::quoted;
    QString displayName(const QString& sourceName)
    {
        return sourceName.isEmpty() ? QStringLiteral("the project") : quoted(sourceName);
    }

    // QJsonParseError gives a byte offset; people look for lines and columns.
    QString describeOffset(const QByteArray& json, int offset)
    {
        int line = 1;
        int column = 1;
        for (int i = 0; i < offset && i < json.size(); ++i) {
            if (json[i] == '\n') {
                ++line;
                column = 1;
            } else {
                ++column;
            }
        }
        return QStringLiteral("line %1, column %2 (byte offset %3)").arg(line).arg(column).arg(offset);
    }

} // namespace

std::span<const Migration> migrations()
{
    // Version 1 is the first format; add {1, &upgrade1To2} here when version 2 arrives.
    return {};
}

Diagnostics migrate(QJsonObject& root, int fromVersion, std::span<const Migration> chain, int toVersion)
{
    Diagnostics report;
    const QString location = QStringLiteral("formatVersion");
    for (int version = fromVersion; version < toVersion; ++version) {
        const auto step = std::find_if(
            chain.begin(), chain.end(), [version](const Migration& m) { return m.fromVersion == version; });
        if (step == chain.end()) {
            report.error(location,
                QStringLiteral("cannot upgrade file format version %1: this Paynter has no migration from it")
                    .arg(version));
            return report;
        }
        for (const QString& change : step->upgrade(root))
            report.warning(location,
                QStringLiteral("upgraded from format version %1 to %2: %3")
                    .arg(version)
                    .arg(version + 1)
                    .arg(change));
        root[location] = version + 1;
    }
    return report;
}

Result<Project> readProject(const QByteArray& json, const QString& sourceName, Diagnostics* notes)
{
    return readProject(json, sourceName, notes, migrations(), kFormatVersion, nullptr);
}

Result<Project> readProject(const QByteArray& json, const QString& sourceName, Diagnostics* notes,
    std::span<const Migration> chain, int currentVersion, int* fileVersion)
{
    QJsonParseError parseError;
    const QJsonDocument document = QJsonDocument::fromJson(json, &parseError);
    if (parseError.error != QJsonParseError::NoError)
        return Result<Project>::failure(QString(),
            QStringLiteral("%1 is not valid JSON: %2 at %3")
                .arg(displayName(sourceName), parseError.errorString(),
                    describeOffset(json, parseError.offset)));
    if (!document.isObject())
        return Result<Project>::failure(QString(),
            QStringLiteral("%1 is not a Paynter project: expected a JSON object at the top level, found %2")
                .arg(displayName(sourceName),
                    document.isArray() ? QStringLiteral("an array") : QStringLiteral("nothing")));

    QJsonObject root = document.object();
    Diagnostics errors;
    JsonReader versionReader(errors, nullptr);
    qint64 version = 0;
    const QString versionKey = QStringLiteral("formatVersion");
    if (!root.contains(versionKey))
        return Result<Project>::failure(versionKey,
            QStringLiteral("missing; expected the file format version, an integer (this Paynter writes %1)")
                .arg(kFormatVersion));
    if (!versionReader.readInteger(
            root, QString(), versionKey, Presence::Required, 1, std::numeric_limits<int>::max(), version))
        return errors;
    if (fileVersion)
        *fileVersion = static_cast<int>(version);
    if (version > currentVersion)
        return Result<Project>::failure(versionKey,
            QStringLiteral("file format version %1 is newer than this Paynter supports (%2); open it with a "
                           "newer Paynter")
                .arg(version)
                .arg(currentVersion));
    if (version < currentVersion) {
        const Diagnostics report = migrate(root, static_cast<int>(version), chain, currentVersion);
        if (report.hasErrors())
            return report;
        if (notes)
            notes->append(report);
    }

    Project project = readProjectObject(root, errors, notes);
    if (errors.hasErrors())
        return errors;
    return project;
}

QByteArray writeProject(const Project& project)
{
    return formatJson(projectTree(project), 0) + '\n';
}

QByteArray writeProject(const Project& project, const ProjectText& previous)
{
    if (project == previous.project)
        return previous.bytes;
    if (auto patched = patchJsonText(previous.bytes, projectTree(previous.project), projectTree(project)))
        return std::move(*patched);
    return writeProject(project);
}

} // namespace paynter::io
