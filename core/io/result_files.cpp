#include "core/io/result_files.h"

#include "core/io/project_paths.h"

#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSaveFile>

#include <algorithm>

namespace paynter::io {

namespace {

    // Without a display unit a column is in SI, and its domain usually says which SI unit.
    QString header(const QString& name, const QString& unit)
    {
        return QStringLiteral("%1 [%2]").arg(name, unit.isEmpty() ? QStringLiteral("SI") : unit);
    }

    QString quoted(const QString& field)
    {
        if (!field.contains(QLatin1Char(',')) && !field.contains(QLatin1Char('"')))
            return field;
        QString escaped = field;
        escaped.replace(QLatin1Char('"'), QStringLiteral("\"\""));
        return QLatin1Char('"') + escaped + QLatin1Char('"');
    }

    Diagnostics writeAtomically(const QString& path, const QByteArray& bytes)
    {
        Diagnostics errors;
        QSaveFile file(path);
        if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size() || !file.commit())
            errors.error(path, QStringLiteral("cannot write: %1").arg(file.errorString()));
        return errors;
    }

} // namespace

QByteArray resultCsv(const ExperimentResult& result)
{
    QByteArray out;
    const bool labelled = !result.labels.isEmpty();
    QStringList fields;
    if (labelled)
        fields << quoted(result.labelName);
    fields << quoted(header(result.independentName, result.independentUnit));
    for (const auto& column : result.columns)
        fields << quoted(header(column.name, column.unit.isEmpty() ? column.siUnit : column.unit));
    for (const auto& text : result.textColumns)
        fields << quoted(text.first);
    out += fields.join(QLatin1Char(',')).toUtf8() + '\n';
    for (std::size_t row = 0; row < result.independent.size(); ++row) {
        if (labelled)
            out += quoted(result.labels.value(static_cast<qsizetype>(row))).toUtf8() + ',';
        out += QByteArray::number(result.independent[row], 'g', 15);
        for (const auto& column : result.columns) {
            out += ',';
            out += QByteArray::number(column.values[row], 'g', 15);
        }
        for (const auto& text : result.textColumns)
            out += ',' + quoted(text.second.value(static_cast<qsizetype>(row))).toUtf8();
        out += '\n';
    }
    return out;
}

QByteArray tableCsv(const ResultTable& table)
{
    QByteArray out;
    QStringList fields;
    std::size_t rows = 0;
    for (const auto& column : table.columns) {
        fields << quoted(header(column.name, column.unit.isEmpty() ? column.siUnit : column.unit));
        rows = std::max(rows, column.values.size());
    }
    out += fields.join(QLatin1Char(',')).toUtf8() + '\n';
    for (std::size_t row = 0; row < rows; ++row) {
        for (std::size_t c = 0; c < table.columns.size(); ++c) {
            if (c > 0)
                out += ',';
            const auto& values = table.columns[c].values;
            if (row < values.size())
                out += QByteArray::number(values[row], 'g', 15);
        }
        out += '\n';
    }
    return out;
}

QByteArray resultJson(const ExperimentResult& result)
{
    QJsonObject root;
    root.insert(QStringLiteral("experiment"), result.experiment);
    root.insert(QStringLiteral("kind"), result.kind);
    root.insert(QStringLiteral("metrics"), result.metrics);
    const auto& s = result.statistics;
    root.insert(QStringLiteral("solver"),
        QJsonObject { { QStringLiteral("method"), s.method }, { QStringLiteral("linearSolver"), s.linearSolver },
            { QStringLiteral("steps"), static_cast<qint64>(s.steps) },
            { QStringLiteral("rhsEvaluations"), static_cast<qint64>(s.rhsEvaluations) },
            { QStringLiteral("errorTestFailures"), static_cast<qint64>(s.errorTestFailures) },
            { QStringLiteral("convergenceFailures"), static_cast<qint64>(s.convergenceFailures) },
            { QStringLiteral("jacobianEvaluations"), static_cast<qint64>(s.jacobianEvaluations) } });
    QJsonArray outputs;
    for (const auto& column : result.columns)
        outputs.append(QJsonObject { { QStringLiteral("name"), column.name }, { QStringLiteral("unit"), column.unit } });
    root.insert(QStringLiteral("outputs"), outputs);
    if (!result.tables.empty()) {
        // The values live in NAME_<table>.csv; the JSON says which columns are there.
        QJsonObject tables;
        for (const auto& table : result.tables) {
            QJsonArray columns;
            for (const auto& column : table.columns)
                columns.append(QJsonObject { { QStringLiteral("name"), column.name }, { QStringLiteral("unit"), column.unit } });
            tables.insert(table.name,
                QJsonObject { { QStringLiteral("file"), result.experiment + QLatin1Char('_') + table.name + QStringLiteral(".csv") },
                    { QStringLiteral("columns"), columns } });
        }
        root.insert(QStringLiteral("tables"), tables);
    }
    if (!result.details.isEmpty())
        root.insert(QStringLiteral("details"), result.details);
    QJsonArray notes;
    for (const auto& d : result.notes)
        notes.append(d.toString());
    root.insert(QStringLiteral("notes"), notes);
    return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

Result<QStringList> writeResultFiles(const ExperimentResult& result, const QString& directory)
{
    if (!QDir().mkpath(directory))
        return Result<QStringList>::failure(directory, QStringLiteral("cannot create the output directory"));
    // The names come from the project, so they must not lead out of the directory.
    const QString where = QStringLiteral("experiment '%1'").arg(result.experiment);
    const auto csvPath = fileInDirectory(directory, result.experiment, QStringLiteral(".csv"), where);
    if (!csvPath)
        return csvPath.errors();
    const QString jsonPath = fileInDirectory(directory, result.experiment, QStringLiteral(".json"), where).value();
    Diagnostics errors = writeAtomically(csvPath.value(), resultCsv(result));
    errors.append(writeAtomically(jsonPath, resultJson(result)));
    QStringList written { csvPath.value(), jsonPath };
    for (const auto& table : result.tables) {
        const auto path = fileInDirectory(directory, result.experiment + QLatin1Char('_') + table.name, QStringLiteral(".csv"), where);
        if (!path)
            return path.errors();
        errors.append(writeAtomically(path.value(), tableCsv(table)));
        written << path.value();
    }
    if (errors.hasErrors())
        return Result<QStringList>(errors);
    return written;
}

} // namespace paynter::io
