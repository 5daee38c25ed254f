#include "core/analysis/parameter_sweep.h"
#include "core/analysis/analysis_settings.h"

#include "core/analysis/live_points.h"
#include "core/analysis/parallel_for.h"
#include "core/io/json_reader.h"

#include <QJsonArray>

#include <algorithm>
#include <cmath>

namespace paynter::analysis {

namespace {

    constexpr qint64 kMaxPointsPerAxis = 100000;
    constexpr std::size_t kMaxPoints = 1000000; // a grid beyond this is a typo, not a study

    std::optional<SweepAxis> readAxis(io::JsonReader& reader, const QJsonValue& value, const QString& path)
    {
        const auto object = reader.asObject(value, path);
        if (!object)
            return std::nullopt;
        reader.checkKeys(*object, path,
            kinds::settingKeys(kinds::recordFields(parameterSweepSettings(), QStringLiteral("parameters"))));
        SweepAxis axis;
        bool ok = reader.readString(*object, path, QStringLiteral("name"), io::Presence::Required, axis.name);
        if (ok && axis.name.isEmpty()) {
            reader.error(
                io::memberPath(path, QStringLiteral("name")), QStringLiteral("expected a parameter name"));
            ok = false;
        }
        const bool hasValues = object->contains(QStringLiteral("values"));
        const bool hasRange = object->contains(QStringLiteral("from"))
            || object->contains(QStringLiteral("to")) || object->contains(QStringLiteral("points"));
        if (hasValues == hasRange) {
            reader.error(path,
                QStringLiteral("expected either \"values\" (a list of numbers) or a range \"from\", \"to\", "
                               "\"points\" (and optional \"spacing\")"));
            return std::nullopt;
        }
        if (hasValues) {
            const QString valuesPath = io::memberPath(path, QStringLiteral("values"));
            const auto array = reader.asArray(object->value(QStringLiteral("values")), valuesPath);
            if (!array)
                return std::nullopt;
            if (array->isEmpty() || array->size() > kMaxPointsPerAxis) {
                reader.error(valuesPath,
                    QStringLiteral("expected 1 to %1 numbers, found %2")
                        .arg(kMaxPointsPerAxis)
                        .arg(array->size()));
                return std::nullopt;
            }
            for (qsizetype i = 0; i < array->size(); ++i) {
                const auto number = reader.asNumber(array->at(i), io::itemPath(valuesPath, i));
                if (!number)
                    ok = false;
                else
                    axis.values.push_back(*number);
            }
            return ok ? std::optional(axis) : std::nullopt;
        }
        double from = 0.0, to = 0.0;
        qint64 points = 0;
        QString spacing = QStringLiteral("linear");
        ok = reader.readNumber(*object, path, QStringLiteral("from"), io::Presence::Required, from) && ok;
        ok = reader.readNumber(*object, path, QStringLiteral("to"), io::Presence::Required, to) && ok;
        ok = reader.readInteger(*object, path, QStringLiteral("points"), io::Presence::Required, 1,
                 kMaxPointsPerAxis, points)
            && ok;
        ok = reader.readString(*object, path, QStringLiteral("spacing"), io::Presence::Optional, spacing)
            && ok;
        if (!ok)
            return std::nullopt;
        const bool log = spacing == QLatin1String("log");
        axis.spacing = spacing;
        if (!log && spacing != QLatin1String("linear")) {
            reader.error(io::memberPath(path, QStringLiteral("spacing")),
                QStringLiteral("expected \"linear\" or \"log\", found \"%1\"").arg(spacing));
            return std::nullopt;
        }
        if (log && !(from > 0.0 && to > 0.0)) {
            reader.error(path,
                QStringLiteral("a log range needs from > 0 and to > 0 (found %1 and %2)").arg(from).arg(to));
            return std::nullopt;
        }
        for (qint64 i = 0; i < points; ++i) {
            const double s = points == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(points - 1);
            axis.values.push_back(log ? from * std::pow(to / from, s) : from + (to - from) * s);
        }
        axis.values.back() = points == 1 ? from : to; // exact end points despite rounding
        return axis;
    }

} // namespace

std::vector<kinds::SettingField> parameterSweepSettings()
{
    using kinds::SettingType;
    return {
        childExperimentSetting(),
        { .key = "parameters", .type = SettingType::Records,
            .help = "one or two parameters to vary, each by a list of values or a range; with two, the first varies slowest",
            .required = true,
            .items = {
                { .key = "name", .type = SettingType::Text, .help = "the parameter (global k, element spring.C, submodel pzt.K_p)",
                    .required = true },
                { .key = "values", .type = SettingType::NumberList, .help = "the values, in the parameter's unit", .defaultText = "the range" },
                { .key = "from", .type = SettingType::Number, .help = "first value of the range, in the parameter's unit" },
                { .key = "to", .type = SettingType::Number, .help = "last value of the range (included exactly)" },
                { .key = "points", .type = SettingType::Integer, .help = "number of values of the range", .minimum = 1,
                    .maximum = kMaxPointsPerAxis },
                { .key = "spacing", .type = SettingType::Choice, .help = "linear or logarithmic range (log needs from, to > 0)",
                    .defaultText = "linear", .choices = { "linear", "log" } },
            } },
        threadsSetting(),
    };
}

Result<SweepSettings> readSweepSettings(const Experiment& experiment, Diagnostics& notes)
{
    const Subject where = Subject::experiment(experiment.name);
    Diagnostics errors, warnings;
    io::JsonReader reader(errors, &warnings);
    const QJsonObject& analysis = experiment.analysis;
    reader.checkKeys(analysis, kAnalysisKey, kinds::settingKeys(parameterSweepSettings()));
    SweepSettings settings;
    reader.readString(
        analysis, kAnalysisKey, QStringLiteral("experiment"), io::Presence::Required, settings.experiment);
    qint64 threads = 0;
    reader.readInteger(
        analysis, kAnalysisKey, QStringLiteral("threads"), io::Presence::Optional, 0, 4096, threads);
    const QString parametersPath = io::memberPath(kAnalysisKey, QStringLiteral("parameters"));
    if (const auto value = reader.lookup(analysis, kAnalysisKey, QStringLiteral("parameters"),
            io::Presence::Required, QStringLiteral("a list of one or two parameters to vary"))) {
        if (const auto array = reader.asArray(*value, parametersPath)) {
            if (array->isEmpty() || array->size() > 2)
                reader.error(parametersPath,
                    QStringLiteral("expected one or two parameters, found %1").arg(array->size()));
            else
                for (qsizetype i = 0; i < array->size(); ++i)
                    if (auto axis = readAxis(reader, array->at(i), io::itemPath(parametersPath, i)))
                        settings.axes.push_back(std::move(*axis));
            if (settings.axes.size() == 2 && settings.axes[0].name == settings.axes[1].name)
                reader.error(parametersPath,
                    QStringLiteral("parameter '%1' is listed twice").arg(settings.axes[0].name));
            if (settings.axes.size() == 2
                && settings.axes[0].values.size() * settings.axes[1].values.size() > kMaxPoints)
                reader.error(
                    parametersPath, QStringLiteral("the grid has more than %1 points").arg(kMaxPoints));
        }
    }
    notes.append(located(where, warnings));
    if (errors.hasErrors())
        return Result<SweepSettings>(located(where, errors));
    return settings;
}

Result<PointPlan> planParameterSweep(const Project& project, const Experiment& experiment,
    const QMap<QString, QString>& overrides, const QString& sourceDirectory)
{
    PointPlan plan;
    plan.where = Subject::experiment(experiment.name);
    auto settings = readSweepSettings(experiment, plan.notes);
    if (!settings)
        return Result<PointPlan>(settings.errors());
    auto child = findChild(
        project, experiment, settings->experiment, plan.where.at(QStringLiteral("analysis.experiment")));
    if (!child)
        return Result<PointPlan>(child.errors());
    plan.child = child.value();
    plan.base = parentOverrides(experiment, overrides);
    auto model = CompiledModel::build(
        project, parentOverrides(*plan.child, plan.base), plan.child->model, sourceDirectory);
    if (!model)
        return Result<PointPlan>(located(plan.where, model.errors()));
    Diagnostics errors;
    QJsonArray described;
    for (std::size_t j = 0; j < settings->axes.size(); ++j) {
        const auto& axis = settings->axes[j];
        auto entry = lookupParameter(model->system.parameters, axis.name,
            plan.where.at(QStringLiteral("analysis.parameters[%1].name").arg(j)));
        if (!entry) {
            errors.append(entry.errors());
            continue;
        }
        plan.parameters.emplace_back(axis.name, entry->unit);
        described.append(QJsonObject { { QStringLiteral("name"), axis.name },
            { QStringLiteral("unit"), entry->unit }, { QStringLiteral("spacing"), axis.spacing } });
    }
    plan.details.insert(QStringLiteral("parameters"), described);
    if (errors.hasErrors())
        return Result<PointPlan>(errors);
    const auto& first = settings->axes.front().values;
    for (double a : first) {
        if (settings->axes.size() == 1) {
            plan.values.push_back({ a });
            continue;
        }
        for (double b : settings->axes[1].values)
            plan.values.push_back({ a, b });
    }
    QString note;
    plan.threads = workerCount(experiment.analysis, &note);
    if (!note.isEmpty())
        plan.notes.warning(plan.where, note);
    return plan;
}

ExperimentResult aggregateParameterSweep(const PointPlan& plan, const Experiment& experiment,
    const std::vector<int>& indices, const std::vector<PointResult>& points)
{
    ExperimentResult result;
    result.experiment = experiment.name;
    result.kind = experiment.kind;
    fillPointTable(plan, indices, points, QString(), result);
    for (const Metric& child : metricsOfAnyPoint(points)) {
        const QString& name = child.name;
        double low = std::numeric_limits<double>::infinity(), high = -low;
        for (const auto& p : points) {
            const double v = metricValue(p, name);
            if (std::isfinite(v)) {
                low = std::min(low, v);
                high = std::max(high, v);
            }
        }
        // Over no finite value the bounds stay infinite, which result files write as null.
        result.metrics.set({ .name = name + QStringLiteral(".min"),
            .value = low,
            .unit = child.unit,
            .displayUnit = child.displayUnit });
        result.metrics.set({ .name = name + QStringLiteral(".max"),
            .value = high,
            .unit = child.unit,
            .displayUnit = child.displayUnit });
    }
    result.details = plan.details;
    result.details.insert(QStringLiteral("child"), plan.child->name);
    result.details.insert(QStringLiteral("table"), tableJson(result));
    result.statistics = sumStatistics(points);
    result.notes = plan.notes;
    result.notes.append(collectNotes(points));
    return result;
}

Result<ExperimentResult> runParameterSweep(const Project& project, const Experiment& experiment,
    const QMap<QString, QString>& overrides, const std::atomic<bool>* cancel, const QString& sourceDirectory,
    LiveResult* live, WorkerPool* pool)
{
    auto plan = planParameterSweep(project, experiment, overrides, sourceDirectory);
    if (!plan)
        return Result<ExperimentResult>(plan.errors());
    const std::vector<int> all = plan->allIndices();
    auto assemble = [&](const std::vector<int>& indices, const std::vector<PointResult>& points) {
        return aggregateParameterSweep(plan.value(), experiment, indices, points);
    };
    LivePoints<PointResult> feed(live, assemble({}, {}), plan->size(), assemble);
    auto points = plan->run(project, all, cancel, sourceDirectory, feed.sink(), pool);
    feed.flush();
    if (!points)
        return Result<ExperimentResult>(points.errors());
    return aggregateParameterSweep(plan.value(), experiment, all, points.value());
}

} // namespace paynter::analysis
