#include "core/analysis/monte_carlo.h"
#include "core/analysis/analysis_settings.h"

#include "core/analysis/live_points.h"
#include "core/analysis/parallel_for.h"
#include "core/io/json_reader.h"
#include "core/io/parameter_csv.h"

#include <QJsonArray>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace paynter::analysis {

namespace {

    constexpr qint64 kMaxSamples = 10000000;
    constexpr qint64 kMaxSeed = qint64(1) << 53; // JSON numbers are exact up to here

    std::uint64_t splitmix64(std::uint64_t x)
    {
        x += 0x9E3779B97F4A7C15ull;
        x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
        x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
        return x ^ (x >> 31);
    }

    double unitUniform(std::mt19937_64& engine)
    {
        return static_cast<double>(engine() >> 11) * 0x1.0p-53;
    }

    std::optional<VariedParameter> readVaried(io::JsonReader& reader, const QJsonValue& value,
        const QString& path, const params::ParameterTable* table)
    {
        const auto object = reader.asObject(value, path);
        if (!object)
            return std::nullopt;
        reader.checkKeys(*object, path,
            kinds::settingKeys(kinds::recordFields(monteCarloSettings(), QStringLiteral("parameters"))));
        VariedParameter varied;
        if (!reader.readString(*object, path, QStringLiteral("name"), io::Presence::Required, varied.name))
            return std::nullopt;
        // Defaults from the table, so a listed parameter may keep its tolerance there.
        const int index = table ? table->indexOf(varied.name) : -1;
        if (index >= 0) {
            const auto& p = table->parameter(index);
            varied.tolerance = p.tolerance;
            varied.relative = p.toleranceIsRelative;
            varied.distribution = p.distribution;
        }
        bool ok = true;
        const QString tolerancePath = io::memberPath(path, QStringLiteral("tolerance"));
        if (const auto t
            = reader.lookup(*object, path, QStringLiteral("tolerance"), io::Presence::Optional, {})) {
            QString error;
            if (t->isDouble() && std::isfinite(t->toDouble()) && t->toDouble() >= 0.0) {
                varied.tolerance = t->toDouble();
                varied.relative = false;
            } else if (!t->isString()) {
                reader.error(tolerancePath,
                    QStringLiteral("expected a tolerance such as \"20%\" or 0.5, found %1")
                        .arg(io::describeJsonType(*t)));
                ok = false;
            } else if (const auto parsed = io::parseTolerance(t->toString(), &error)) {
                varied.tolerance = parsed->tolerance;
                varied.relative = parsed->relative;
            } else {
                reader.error(tolerancePath, error);
                ok = false;
            }
        }
        QString distribution;
        if (reader.readString(
                *object, path, QStringLiteral("distribution"), io::Presence::Optional, distribution)
            && !distribution.isEmpty() && !io::distributionFromName(distribution, varied.distribution)) {
            reader.error(io::memberPath(path, QStringLiteral("distribution")),
                QStringLiteral("unknown distribution \"%1\"; expected uniform or normal").arg(distribution));
            ok = false;
        }
        if (ok && index >= 0 && !(varied.tolerance > 0.0)) {
            reader.error(tolerancePath,
                QStringLiteral("parameter '%1' has no tolerance in the table; give one here (\"20%\" or an "
                               "absolute value)")
                    .arg(varied.name));
            ok = false;
        }
        return ok ? std::optional(varied) : std::nullopt;
    }

    Result<MonteCarloSettings> readSettings(
        const Experiment& experiment, Diagnostics& notes, const params::ParameterTable* table)
    {
        const Subject where = Subject::experiment(experiment.name);
        Diagnostics errors, warnings;
        io::JsonReader reader(errors, &warnings);
        const QJsonObject& analysis = experiment.analysis;
        reader.checkKeys(analysis, kAnalysisKey, kinds::settingKeys(monteCarloSettings()));
        MonteCarloSettings settings;
        reader.readString(analysis, kAnalysisKey, QStringLiteral("experiment"), io::Presence::Required,
            settings.experiment);
        qint64 samples = settings.samples, seed = static_cast<qint64>(settings.seed), threads = 0;
        if (reader.readInteger(analysis, kAnalysisKey, QStringLiteral("samples"), io::Presence::Optional, 1,
                kMaxSamples, samples))
            settings.samples = static_cast<int>(samples);
        if (reader.readInteger(
                analysis, kAnalysisKey, QStringLiteral("seed"), io::Presence::Optional, 0, kMaxSeed, seed))
            settings.seed = static_cast<std::uint64_t>(seed);
        reader.readInteger(
            analysis, kAnalysisKey, QStringLiteral("threads"), io::Presence::Optional, 0, 4096, threads);
        reader.readString(
            analysis, kAnalysisKey, QStringLiteral("output"), io::Presence::Optional, settings.output);
        const QString parametersPath = io::memberPath(kAnalysisKey, QStringLiteral("parameters"));
        if (const auto value = reader.lookup(
                analysis, kAnalysisKey, QStringLiteral("parameters"), io::Presence::Optional, {})) {
            if (const auto array = reader.asArray(*value, parametersPath)) {
                if (array->isEmpty())
                    reader.error(parametersPath,
                        QStringLiteral("expected at least one parameter (or leave it out to vary every "
                                       "parameter with a tolerance)"));
                for (qsizetype i = 0; i < array->size(); ++i)
                    if (auto varied
                        = readVaried(reader, array->at(i), io::itemPath(parametersPath, i), table)) {
                        for (const auto& earlier : settings.parameters)
                            if (earlier.name == varied->name)
                                reader.error(io::itemPath(parametersPath, i),
                                    QStringLiteral("parameter '%1' is listed twice").arg(varied->name));
                        settings.parameters.push_back(std::move(*varied));
                    }
            }
        }
        notes.append(located(where, warnings));
        if (errors.hasErrors())
            return Result<MonteCarloSettings>(located(where, errors));
        return settings;
    }

    // A statistic of a child's metric: in its unit, shown in its display unit.
    Metric statistic(const Metric& of, const char* suffix, double value)
    {
        return { .name = of.name + QLatin1String(suffix),
            .value = value,
            .unit = of.unit,
            .displayUnit = of.displayUnit };
    }

    struct Summary {
        double mean = std::numeric_limits<double>::quiet_NaN();
        double std = std::numeric_limits<double>::quiet_NaN();
        double min = std::numeric_limits<double>::quiet_NaN();
        double max = std::numeric_limits<double>::quiet_NaN();
        double p5 = std::numeric_limits<double>::quiet_NaN();
        double p25 = std::numeric_limits<double>::quiet_NaN();
        double p50 = std::numeric_limits<double>::quiet_NaN();
        double p75 = std::numeric_limits<double>::quiet_NaN();
        double p95 = std::numeric_limits<double>::quiet_NaN();
        std::size_t count = 0;
    };

    Summary summarise(std::vector<double> values)
    {
        std::erase_if(values, [](double v) { return !std::isfinite(v); });
        Summary s;
        s.count = values.size();
        if (values.empty())
            return s;
        // Two passes (mean, then squared deviations): no cancellation for large means.
        double sum = 0.0;
        for (double v : values)
            sum += v;
        s.mean = sum / static_cast<double>(values.size());
        double squares = 0.0;
        for (double v : values)
            squares += (v - s.mean) * (v - s.mean);
        s.std = values.size() > 1 ? std::sqrt(squares / static_cast<double>(values.size() - 1)) : 0.0;
        std::sort(values.begin(), values.end());
        s.min = values.front();
        s.max = values.back();
        s.p5 = percentile(values, 0.05);
        s.p25 = percentile(values, 0.25);
        s.p50 = percentile(values, 0.50);
        s.p75 = percentile(values, 0.75);
        s.p95 = percentile(values, 0.95);
        return s;
    }

} // namespace

std::uint64_t sampleSeed(std::uint64_t seed, std::uint64_t index)
{
    return splitmix64(splitmix64(seed) + index);
}

std::vector<double> drawSample(std::uint64_t seed, std::uint64_t index,
    const std::vector<VariedParameter>& varied, const std::vector<double>& nominal)
{
    std::mt19937_64 engine(sampleSeed(seed, index));
    std::vector<double> values;
    values.reserve(varied.size());
    for (std::size_t j = 0; j < varied.size(); ++j) {
        const double width
            = varied[j].relative ? varied[j].tolerance * std::abs(nominal[j]) : varied[j].tolerance;
        if (varied[j].distribution == params::Distribution::Uniform) {
            values.push_back(nominal[j] + width * (2.0 * unitUniform(engine) - 1.0));
        } else {
            const double u1 = unitUniform(engine);
            const double u2 = unitUniform(engine);
            values.push_back(nominal[j]
                + width * std::sqrt(-2.0 * std::log(1.0 - u1)) * std::cos(2.0 * std::numbers::pi * u2));
        }
    }
    return values;
}

double percentile(const std::vector<double>& sorted, double p)
{
    if (sorted.empty())
        return std::numeric_limits<double>::quiet_NaN();
    const double h = static_cast<double>(sorted.size() - 1) * p;
    const auto low = static_cast<std::size_t>(std::floor(h));
    if (low + 1 >= sorted.size())
        return sorted.back();
    return sorted[low] + (h - static_cast<double>(low)) * (sorted[low + 1] - sorted[low]);
}

std::vector<kinds::SettingField> monteCarloSettings()
{
    using kinds::SettingType;
    return {
        childExperimentSetting(),
        { .key = "samples", .type = SettingType::Integer, .help = "number of samples", .defaultText = "100", .minimum = 1 },
        { .key = "seed", .type = SettingType::Integer, .help = "the same seed gives the same samples everywhere", .defaultText = "1",
            .minimum = 0, .maximum = 9007199254740992.0 },
        { .key = "parameters", .type = SettingType::Records, .help = "the parameters to sample",
            .defaultText = "every parameter of the table with a tolerance",
            .items = {
                { .key = "name", .type = SettingType::Text, .help = "the parameter", .required = true },
                { .key = "tolerance", .type = SettingType::Text,
                    .help = "\"20%\" (relative) or a number (absolute, in the parameter's unit)", .defaultText = "the table's" },
                { .key = "distribution", .type = SettingType::Choice,
                    .help = "uniform: nominal +- tolerance; normal: the tolerance is one standard deviation",
                    .defaultText = "the table's, else uniform", .choices = { "uniform", "normal" } },
            } },
        { .key = "output", .type = SettingType::Output, .help = "a time output of the child for percentile bands", .defaultText = "none" },
        threadsSetting(),
    };
}

Result<MonteCarloSettings> readMonteCarloSettings(const Experiment& experiment, Diagnostics& notes)
{
    return readSettings(experiment, notes, nullptr);
}

Result<PointPlan> planMonteCarlo(const Project& project, const Experiment& experiment,
    const QMap<QString, QString>& overrides, const QString& sourceDirectory)
{
    PointPlan plan;
    plan.where = Subject::experiment(experiment.name);
    // The child's experiment name is needed before the table it sees can be built.
    Diagnostics ignored;
    auto early = readSettings(experiment, ignored, nullptr);
    if (!early)
        return Result<PointPlan>(early.errors());
    auto child = findChild(
        project, experiment, early->experiment, plan.where.at(QStringLiteral("analysis.experiment")));
    if (!child)
        return Result<PointPlan>(child.errors());
    plan.child = child.value();
    plan.base = parentOverrides(experiment, overrides);
    auto model = CompiledModel::build(
        project, parentOverrides(*plan.child, plan.base), plan.child->model, sourceDirectory);
    if (!model)
        return Result<PointPlan>(located(plan.where, model.errors()));
    const auto& table = model->system.parameters;
    auto settings = readSettings(experiment, plan.notes, &table);
    if (!settings)
        return Result<PointPlan>(settings.errors());
    std::vector<VariedParameter> varied = settings->parameters;
    if (varied.empty()) {
        for (int i = 0; i < table.size(); ++i)
            if (table.parameter(i).tolerance > 0.0)
                varied.push_back({ table.parameter(i).name, table.parameter(i).tolerance,
                    table.parameter(i).toleranceIsRelative, table.parameter(i).distribution });
        if (varied.empty())
            return Result<PointPlan>::failure(plan.where.at(QStringLiteral("analysis.parameters")),
                QStringLiteral("no parameter of the table has a tolerance; list the parameters to vary with "
                               "their tolerances"));
    }
    Diagnostics errors;
    std::vector<double> nominal;
    QJsonArray described;
    for (std::size_t j = 0; j < varied.size(); ++j) {
        auto entry = lookupParameter(
            table, varied[j].name, plan.where.at(QStringLiteral("analysis.parameters[%1].name").arg(j)));
        if (!entry) {
            errors.append(entry.errors());
            continue;
        }
        plan.parameters.emplace_back(varied[j].name, entry->unit);
        nominal.push_back(entry->nominal);
        described.append(QJsonObject { { QStringLiteral("name"), varied[j].name },
            { QStringLiteral("unit"), entry->unit }, { QStringLiteral("nominal"), entry->nominal },
            { QStringLiteral("tolerance"), varied[j].tolerance },
            { QStringLiteral("relative"), varied[j].relative },
            { QStringLiteral("distribution"), io::distributionName(varied[j].distribution) } });
    }
    plan.details.insert(QStringLiteral("seed"), static_cast<qint64>(settings->seed));
    plan.details.insert(QStringLiteral("parameters"), described);
    if (!settings->output.isEmpty() && !project.output(settings->output))
        errors.error(plan.where.at(QStringLiteral("analysis.output")),
            QStringLiteral("no output '%1'").arg(settings->output));
    else if (!settings->output.isEmpty() && !plan.child->outputs.isEmpty()
        && !plan.child->outputs.contains(settings->output))
        errors.error(plan.where.at(QStringLiteral("analysis.output")),
            QStringLiteral("experiment '%1' does not record output '%2'")
                .arg(plan.child->name, settings->output));
    if (errors.hasErrors())
        return Result<PointPlan>(errors);
    plan.seriesOutput = settings->output;
    plan.values.reserve(static_cast<std::size_t>(settings->samples));
    for (int i = 0; i < settings->samples; ++i)
        plan.values.push_back(drawSample(settings->seed, static_cast<std::uint64_t>(i), varied, nominal));
    QString note;
    plan.threads = workerCount(experiment.analysis, &note);
    if (!note.isEmpty())
        plan.notes.warning(plan.where, note);
    return plan;
}

ExperimentResult aggregateMonteCarlo(const PointPlan& plan, const Experiment& experiment,
    const std::vector<int>& indices, const std::vector<PointResult>& points)
{
    ExperimentResult result;
    result.experiment = experiment.name;
    result.kind = experiment.kind;
    fillPointTable(plan, indices, points, QStringLiteral("sample"), result);
    QJsonObject counts;
    for (const Metric& child : metricsOfAnyPoint(points)) {
        const QString& name = child.name;
        std::vector<double> values;
        values.reserve(points.size());
        for (const auto& p : points)
            values.push_back(metricValue(p, name));
        const Summary s = summarise(std::move(values));
        result.metrics.set(statistic(child, ".mean", s.mean));
        result.metrics.set(statistic(child, ".std", s.std));
        result.metrics.set(statistic(child, ".min", s.min));
        result.metrics.set(statistic(child, ".max", s.max));
        result.metrics.set(statistic(child, ".p5", s.p5));
        result.metrics.set(statistic(child, ".p50", s.p50));
        result.metrics.set(statistic(child, ".p95", s.p95));
        counts.insert(name, static_cast<qint64>(s.count));
        if (s.count < points.size())
            result.notes.warning(plan.where,
                QStringLiteral("metric '%1' has no value in %2 of %3 samples; its statistics leave them out")
                    .arg(name)
                    .arg(points.size() - s.count)
                    .arg(points.size()));
    }
    if (!plan.seriesOutput.isEmpty() && !points.empty()) {
        const auto& times = points.front().times;
        const QString& unit = points.front().seriesUnit;
        ResultTable bands;
        bands.name = QStringLiteral("bands");
        bands.columns.push_back({ QStringLiteral("time"), QStringLiteral("s"), 1.0, times });
        const QString& output = plan.seriesOutput;
        OutputColumn p5 { output + QStringLiteral(" p5"), unit, 1.0, {} };
        OutputColumn p50 { output + QStringLiteral(" p50"), unit, 1.0, {} };
        OutputColumn p95 { output + QStringLiteral(" p95"), unit, 1.0, {} };
        OutputColumn mean { output + QStringLiteral(" mean"), unit, 1.0, {} };
        // After the mean, so that the first columns keep their places in older scripts.
        OutputColumn p25 { output + QStringLiteral(" p25"), unit, 1.0, {} };
        OutputColumn p75 { output + QStringLiteral(" p75"), unit, 1.0, {} };
        std::vector<double> across(points.size());
        for (std::size_t t = 0; t < times.size(); ++t) {
            for (std::size_t i = 0; i < points.size(); ++i)
                across[i] = points[i].series[t];
            const Summary s = summarise(across);
            p5.values.push_back(s.p5);
            p50.values.push_back(s.p50);
            p95.values.push_back(s.p95);
            mean.values.push_back(s.mean);
            p25.values.push_back(s.p25);
            p75.values.push_back(s.p75);
        }
        bands.columns.push_back(std::move(p5));
        bands.columns.push_back(std::move(p50));
        bands.columns.push_back(std::move(p95));
        bands.columns.push_back(std::move(mean));
        bands.columns.push_back(std::move(p25));
        bands.columns.push_back(std::move(p75));
        result.tables.push_back(std::move(bands));
    }
    QJsonObject details = plan.details;
    details.insert(QStringLiteral("child"), plan.child->name);
    details.insert(QStringLiteral("samples"), static_cast<qint64>(points.size()));
    details.insert(QStringLiteral("counts"), counts);
    details.insert(QStringLiteral("table"), tableJson(result));
    result.details = details;
    result.statistics = sumStatistics(points);
    Diagnostics notes = plan.notes;
    notes.append(result.notes);
    notes.append(collectNotes(points));
    result.notes = notes;
    return result;
}

Result<ExperimentResult> runMonteCarlo(const Project& project, const Experiment& experiment,
    const QMap<QString, QString>& overrides, const std::atomic<bool>* cancel, const QString& sourceDirectory,
    LiveResult* live, WorkerPool* pool)
{
    auto plan = planMonteCarlo(project, experiment, overrides, sourceDirectory);
    if (!plan)
        return Result<ExperimentResult>(plan.errors());
    const std::vector<int> all = plan->allIndices();
    // The bands need every sample on the same time base; the run refuses one that is not,
    // at the end, so the live view leaves such a sample out until then.
    auto assemble = [&](const std::vector<int>& indices, const std::vector<PointResult>& points) {
        std::vector<int> sameIndices;
        std::vector<PointResult> same;
        for (std::size_t i = 0; i < points.size(); ++i)
            if (points[i].times == points.front().times
                && points[i].series.size() == points.front().times.size()) {
                sameIndices.push_back(indices[i]);
                same.push_back(points[i]);
            }
        return aggregateMonteCarlo(plan.value(), experiment, sameIndices, same);
    };
    LivePoints<PointResult> feed(live, assemble({}, {}), plan->size(), assemble);
    auto points = plan->run(project, all, cancel, sourceDirectory, feed.sink(), pool);
    feed.flush();
    if (!points)
        return Result<ExperimentResult>(points.errors());
    return aggregateMonteCarlo(plan.value(), experiment, all, points.value());
}

} // namespace paynter::analysis
