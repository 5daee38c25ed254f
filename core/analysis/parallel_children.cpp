#include "core/analysis/parallel_children.h"

#include "core/analysis/parallel_for.h"
#include "core/experiment/repeated_transient.h"
#include "core/kinds/run_experiment.h"

#include <QJsonArray>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

namespace paynter::analysis {

kinds::SettingField childExperimentSetting(const QString& help)
{
    return { .key = "experiment", .type = kinds::SettingType::Experiment, .help = help, .required = true };
}

kinds::SettingField threadsSetting()
{
    return { .key = "threads",
        .type = kinds::SettingType::Integer,
        .help = "worker threads (PAYNTER_THREADS in the environment comes first)",
        .defaultText = "0 (all cores)",
        .minimum = 0,
        .maximum = 4096 };
}

QStringList childExperimentNames(const Experiment& experiment)
{
    QStringList names;
    const QJsonValue direct = experiment.analysis.value(QStringLiteral("experiment"));
    if (direct.isString())
        names << direct.toString();
    const QJsonValue axes = experiment.analysis.value(QStringLiteral("axes"));
    if (axes.isArray())
        for (const QJsonValue& axis : axes.toArray()) {
            const QJsonValue name = axis.toObject().value(QStringLiteral("experiment"));
            if (name.isString())
                names << name.toString();
        }
    return names;
}

namespace {

    // Depth-first search for a path of children from `from` back to `target`.
    bool leadsTo(const Project& project, const QString& from, const QString& target, QStringList& path,
        std::set<QString>& visited)
    {
        path << from;
        if (from == target)
            return true;
        if (visited.insert(from).second)
            if (const Experiment* e = project.experiment(from))
                for (const QString& child : childExperimentNames(*e))
                    if (leadsTo(project, child, target, path, visited))
                        return true;
        path.removeLast();
        return false;
    }

} // namespace

Result<const Experiment*> findChild(
    const Project& project, const Experiment& parent, const QString& name, const Subject& location)
{
    const Experiment* child = project.experiment(name);
    if (!child) {
        QStringList names;
        for (const auto& e : project.experiments)
            if (e.name != parent.name)
                names << e.name;
        return Result<const Experiment*>::failure(location,
            QStringLiteral("no experiment '%1' (have: %2)").arg(name, names.join(QStringLiteral(", "))));
    }
    QStringList path { parent.name };
    std::set<QString> visited;
    if (leadsTo(project, name, parent.name, path, visited))
        return Result<const Experiment*>::failure(location,
            QStringLiteral("experiment '%1' leads back to '%2' (%3); an analysis cannot run itself")
                .arg(name, parent.name, path.join(QStringLiteral(" -> "))));
    return child;
}

QMap<QString, QString> parentOverrides(const Experiment& parent, const QMap<QString, QString>& overrides)
{
    QMap<QString, QString> combined = parent.parameters;
    for (auto it = overrides.begin(); it != overrides.end(); ++it)
        combined.insert(it.key(), it.value());
    return combined;
}

Result<StudyChild> studyChild(const Project& project, const Experiment& study, const QString& childName,
    const QMap<QString, QString>& overrides, const std::atomic<bool>* cancel, const QString& sourceDirectory,
    WorkerPool* pool, Diagnostics& notes)
{
    const Subject where = Subject::experiment(study.name);
    auto child = findChild(project, study, childName, where.at(QStringLiteral("analysis.experiment")));
    if (!child)
        return Result<StudyChild>(child.errors());
    StudyChild found;
    found.child = child.value();
    found.base = parentOverrides(study, overrides);
    found.runs.project = &project;
    found.runs.child = child.value();
    QString threadNote;
    found.runs.threads = workerCount(study.analysis, &threadNote);
    if (!threadNote.isEmpty())
        notes.warning(where, threadNote);
    found.runs.pool = pool;
    found.runs.cancel = cancel;
    found.runs.sourceDirectory = sourceDirectory;
    return found;
}

QString exactText(double value)
{
    // 17 significant digits always read back as the same double.
    return QString::number(value, 'g', 17);
}

namespace {

    PointResult keep(const ExperimentResult& result, int seriesColumn)
    {
        PointResult point;
        point.metrics = result.metrics;
        if (seriesColumn >= 0) {
            point.times = result.independent;
            point.timesName = result.independentName;
            point.timesUnit = result.independentUnit;
            point.series = result.columns[static_cast<std::size_t>(seriesColumn)].values;
            point.seriesUnit = result.columns[static_cast<std::size_t>(seriesColumn)].unit;
        }
        point.statistics = result.statistics;
        point.notes = result.notes;
        return point;
    }

} // namespace

Result<std::vector<PointResult>> runChildPoints(
    const ChildRuns& runs, const Subject& where, const std::function<QString(int)>& describePoint)
{
    const int count = static_cast<int>(runs.overrides.size());
    std::vector<std::optional<PointResult>> slots(static_cast<std::size_t>(count));
    std::vector<Diagnostics> failures(static_cast<std::size_t>(count));
    // Compiled once when the points differ only in parameter values (a transient child).
    const std::optional<RepeatedTransient> repeated = count == 0
        ? std::nullopt
        : RepeatedTransient::prepare(
            *runs.project, *runs.child, runs.overrides.front(), runs.sourceDirectory);
    std::optional<WorkerPool> own; // when this is the outermost study of the run
    WorkerPool& pool = runs.pool ? *runs.pool : own.emplace(runs.threads);
    auto task = [&](int i) {
        const auto index = static_cast<std::size_t>(i);
        std::optional<Result<ExperimentResult>> reused;
        if (repeated)
            reused = repeated->run(runs.overrides[index], runs.cancel);
        auto result = reused ? std::move(*reused)
                             : runExperiment(kinds::RunContext { .project = *runs.project,
                                                 .overrides = runs.overrides[index],
                                                 .cancel = runs.cancel,
                                                 .sourceDirectory = runs.sourceDirectory,
                                                 .pool = &pool },
                                 *runs.child);
        if (!result) {
            failures[index] = result.errors();
            return;
        }
        int column = -1;
        if (!runs.seriesOutput.isEmpty()) {
            for (std::size_t c = 0; c < result->columns.size(); ++c)
                if (result->columns[c].name == runs.seriesOutput)
                    column = static_cast<int>(c);
            if (column < 0) {
                failures[index].error(Subject::experiment(runs.child->name),
                    QStringLiteral("records no output '%1'").arg(runs.seriesOutput));
                return;
            }
        }
        slots[index] = keep(result.value(), column);
        if (runs.onPoint)
            runs.onPoint(i, *slots[index]);
    };
    const bool complete = pool.parallelFor(count, task, runs.cancel);

    Diagnostics errors;
    constexpr int kReported = 10; // a systematic failure would otherwise repeat at every point
    int failed = 0;
    for (int i = 0; i < count; ++i) {
        const auto& f = failures[static_cast<std::size_t>(i)];
        if (!f.hasErrors())
            continue;
        if (++failed <= kReported)
            for (const auto& d : f)
                errors.error(where, QStringLiteral("%1: %2").arg(describePoint(i), d.toString()));
    }
    if (failed > kReported)
        errors.error(where, QStringLiteral("%1 more points failed").arg(failed - kReported));
    if (!complete && !errors.hasErrors())
        errors.error(where, QStringLiteral("cancelled"));
    if (errors.hasErrors())
        return Result<std::vector<PointResult>>(errors);

    std::vector<PointResult> points;
    points.reserve(slots.size());
    for (auto& slot : slots)
        points.push_back(std::move(*slot));
    if (!runs.seriesOutput.isEmpty())
        for (std::size_t i = 1; i < points.size(); ++i)
            if (points[i].times != points[0].times)
                return Result<std::vector<PointResult>>::failure(where,
                    QStringLiteral("%1: output '%2' has other times than at the first point")
                        .arg(describePoint(static_cast<int>(i)), runs.seriesOutput));
    return points;
}

QMap<QString, QString> PointPlan::overrides(int point) const
{
    QMap<QString, QString> combined = base;
    const auto& row = values[static_cast<std::size_t>(point)];
    for (std::size_t j = 0; j < parameters.size(); ++j)
        combined.insert(parameters[j].first, exactText(row[j]));
    return combined;
}

QString PointPlan::describe(int point) const
{
    QStringList parts;
    const auto& row = values[static_cast<std::size_t>(point)];
    for (std::size_t j = 0; j < parameters.size(); ++j)
        parts << QStringLiteral("%1 = %2%3")
                     .arg(parameters[j].first, QString::number(row[j], 'g', 10),
                         parameters[j].second.isEmpty() ? QString()
                                                        : QLatin1Char(' ') + parameters[j].second);
    return QStringLiteral("point %1 (%2)").arg(point + 1).arg(parts.join(QStringLiteral(", ")));
}

std::vector<int> PointPlan::allIndices() const
{
    std::vector<int> all(static_cast<std::size_t>(size()));
    for (int i = 0; i < size(); ++i)
        all[static_cast<std::size_t>(i)] = i;
    return all;
}

Result<std::vector<PointResult>> PointPlan::run(const Project& project, const std::vector<int>& indices,
    const std::atomic<bool>* cancel, const QString& sourceDirectory,
    const std::function<void(int, const PointResult&)>& onPoint, WorkerPool* pool) const
{
    const std::vector<int>& chosen = indices;
    ChildRuns runs;
    runs.project = &project;
    runs.child = child;
    for (int i : chosen)
        runs.overrides.push_back(overrides(i));
    runs.seriesOutput = seriesOutput;
    runs.threads = threads;
    runs.pool = pool;
    runs.cancel = cancel;
    runs.sourceDirectory = sourceDirectory;
    runs.onPoint = onPoint;
    return runChildPoints(runs, where, [&](int k) { return describe(chosen[static_cast<std::size_t>(k)]); });
}

Result<TableEntry> lookupParameter(
    const params::ParameterTable& table, const QString& name, const Subject& location)
{
    const int index = table.indexOf(name);
    if (index < 0) {
        QStringList names;
        for (int i = 0; i < table.size(); ++i)
            names << table.parameter(i).name;
        return Result<TableEntry>::failure(location,
            QStringLiteral("no parameter '%1' (have: %2)").arg(name, names.join(QStringLiteral(", "))));
    }
    return TableEntry { table.parameter(index).unit, table.value(index) / table.scale(index),
        table.parameter(index) };
}

void fillPointTable(const PointPlan& plan, const std::vector<int>& indices,
    const std::vector<PointResult>& points, const QString& indexName, ExperimentResult& result)
{
    std::size_t firstColumn = 0;
    result.independent.clear();
    result.columns.clear();
    if (!indexName.isEmpty()) {
        result.independentName = indexName;
        result.independentUnit = QString();
        for (int i : indices)
            result.independent.push_back(i + 1);
    } else {
        result.independentName = plan.parameters.front().first;
        result.independentUnit = plan.parameters.front().second;
        for (int i : indices)
            result.independent.push_back(plan.values[static_cast<std::size_t>(i)].front());
        firstColumn = 1;
    }
    for (std::size_t j = firstColumn; j < plan.parameters.size(); ++j) {
        OutputColumn column;
        column.name = plan.parameters[j].first;
        column.unit = plan.parameters[j].second;
        for (int i : indices)
            column.values.push_back(plan.values[static_cast<std::size_t>(i)][j]);
        result.columns.push_back(std::move(column));
    }
    for (const Metric& metric : metricsOfAnyPoint(points)) {
        OutputColumn column;
        column.name = metric.name;
        column.unit = metric.unit;
        for (const auto& p : points)
            column.values.push_back(metricValue(p, metric.name));
        result.columns.push_back(std::move(column));
    }
}

QJsonValue jsonNumber(double value)
{
    return std::isfinite(value) ? QJsonValue(value) : QJsonValue(QJsonValue::Null);
}

QJsonObject tableJson(const ExperimentResult& result)
{
    QJsonArray columns { QJsonObject { { QStringLiteral("name"), result.independentName },
        { QStringLiteral("unit"), result.independentUnit } } };
    for (const auto& c : result.columns)
        columns.append(
            QJsonObject { { QStringLiteral("name"), c.name }, { QStringLiteral("unit"), c.unit } });
    QJsonArray rows;
    for (std::size_t r = 0; r < result.independent.size(); ++r) {
        QJsonArray row { jsonNumber(result.independent[r]) };
        for (const auto& c : result.columns)
            row.append(jsonNumber(c.values[r]));
        rows.append(row);
    }
    return { { QStringLiteral("columns"), columns }, { QStringLiteral("rows"), rows } };
}

solve::SolverStatistics sumStatistics(const std::vector<PointResult>& points)
{
    solve::SolverStatistics sum;
    for (const auto& p : points) {
        const auto& s = p.statistics;
        sum.steps += s.steps;
        sum.rhsEvaluations += s.rhsEvaluations;
        sum.errorTestFailures += s.errorTestFailures;
        sum.convergenceFailures += s.convergenceFailures;
        sum.jacobianEvaluations += s.jacobianEvaluations;
        if (sum.method.isEmpty()) {
            sum.method = s.method;
            sum.linearSolver = s.linearSolver;
            sum.reason = s.reason;
        }
    }
    return sum;
}

Diagnostics collectNotes(const std::vector<PointResult>& points)
{
    Diagnostics notes;
    std::set<QString> seen;
    for (const auto& p : points)
        for (const auto& note : p.notes)
            if (seen.insert(note.toString()).second)
                notes.add(note);
    return notes;
}

std::vector<Metric> metricsOfAnyPoint(const std::vector<PointResult>& points)
{
    Metrics seen;
    for (const auto& p : points)
        for (const Metric& m : p.metrics)
            if (!seen.contains(m.name))
                seen.set(m);
    return { seen.begin(), seen.end() };
}

double metricValue(const PointResult& point, const QString& name)
{
    return point.metrics.value(name).value_or(std::numeric_limits<double>::quiet_NaN());
}

Diagnostics located(const Subject& where, const Diagnostics& diagnostics)
{
    Diagnostics out;
    for (const auto& d : diagnostics) {
        Diagnostic placed = d;
        placed.location = d.location.isEmpty() ? where.text() : where.at(d.location).text();
        if (d.subject.kind == Subject::Kind::None) // a path in the experiment's settings
            placed.subject = d.location.isEmpty() ? where : where.at(d.location);
        out.add(std::move(placed));
    }
    return out;
}

} // namespace paynter::analysis
