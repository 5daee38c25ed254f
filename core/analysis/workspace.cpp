#include "core/analysis/workspace.h"
#include "core/analysis/analysis_settings.h"

#include "core/analysis/live_points.h"
#include "core/analysis/parallel_for.h"
#include "core/io/json_reader.h"
#include "core/kinds/run_experiment.h"
#include "core/units/unit.h"

#include <QJsonArray>
#include <QRegularExpression>

#include <cmath>

namespace paynter::analysis {

namespace {

    constexpr qsizetype kMaxAxes = 10; // 1024 corners

} // namespace

std::vector<kinds::SettingField> workspaceSettings()
{
    using kinds::SettingType;
    return {
        { .key = "axes", .type = SettingType::Records, .help = "1 to 10 directions, each with the experiment that moves along it",
            .required = true,
            .items = {
                { .key = "axis", .type = SettingType::Text, .help = "a name: x, z, rz", .required = true },
                { .key = "experiment", .type = SettingType::Experiment, .help = "the child that moves along the axis", .required = true },
                { .key = "metric", .type = SettingType::Text, .help = "the child's metric holding the stroke", .defaultText = "stroke" },
                { .key = "symmetric", .type = SettingType::Boolean,
                    .help = "the stroke is reached in both senses: the interval is [-s, s]", .defaultText = "false" },
                { .key = "unit", .type = SettingType::Text, .help = "display unit of the corners", .defaultText = "the metric's SI unit" },
            } },
        threadsSetting(),
    };
}

Result<std::vector<WorkspaceAxis>> readWorkspaceSettings(const Experiment& experiment, Diagnostics& notes)
{
    const Subject where = Subject::experiment(experiment.name);
    Diagnostics errors, warnings;
    io::JsonReader reader(errors, &warnings);
    const QJsonObject& analysis = experiment.analysis;
    reader.checkKeys(analysis, kAnalysisKey, kinds::settingKeys(workspaceSettings()));
    qint64 threads = 0;
    reader.readInteger(
        analysis, kAnalysisKey, QStringLiteral("threads"), io::Presence::Optional, 0, 4096, threads);
    std::vector<WorkspaceAxis> axes;
    const QString axesPath = io::memberPath(kAnalysisKey, QStringLiteral("axes"));
    static const QRegularExpression identifier(QStringLiteral("^[A-Za-z_][A-Za-z0-9_]*$"));
    if (const auto value
        = reader.lookup(analysis, kAnalysisKey, QStringLiteral("axes"), io::Presence::Required,
            QStringLiteral("a list of axes, each { \"axis\", \"experiment\", \"metric\", \"symmetric\" }"))) {
        if (const auto array = reader.asArray(*value, axesPath)) {
            if (array->isEmpty() || array->size() > kMaxAxes)
                reader.error(axesPath,
                    QStringLiteral("expected 1 to %1 axes, found %2").arg(kMaxAxes).arg(array->size()));
            for (qsizetype i = 0; i < array->size() && i < kMaxAxes; ++i) {
                const QString path = io::itemPath(axesPath, i);
                const auto object = reader.asObject(array->at(i), path);
                if (!object)
                    continue;
                reader.checkKeys(*object, path,
                    kinds::settingKeys(kinds::recordFields(workspaceSettings(), QStringLiteral("axes"))));
                WorkspaceAxis axis;
                axis.metric = QStringLiteral("stroke");
                bool ok = reader.readString(
                    *object, path, QStringLiteral("axis"), io::Presence::Required, axis.axis);
                ok = reader.readString(
                         *object, path, QStringLiteral("experiment"), io::Presence::Required, axis.experiment)
                    && ok;
                ok = reader.readString(
                         *object, path, QStringLiteral("metric"), io::Presence::Optional, axis.metric)
                    && ok;
                ok = reader.readString(
                         *object, path, QStringLiteral("unit"), io::Presence::Optional, axis.unit)
                    && ok;
                if (const auto s
                    = reader.lookup(*object, path, QStringLiteral("symmetric"), io::Presence::Optional, {})) {
                    if (s->isBool())
                        axis.symmetric = s->toBool();
                    else {
                        reader.error(io::memberPath(path, QStringLiteral("symmetric")),
                            QStringLiteral("expected true or false, found %1").arg(io::describeJsonType(*s)));
                        ok = false;
                    }
                }
                if (ok && !identifier.match(axis.axis).hasMatch()) {
                    reader.error(io::memberPath(path, QStringLiteral("axis")),
                        QStringLiteral(
                            "expected a name of letters, digits and _ such as \"x\" or \"rz\", found \"%1\"")
                            .arg(axis.axis));
                    ok = false;
                }
                for (const auto& earlier : axes)
                    if (ok && earlier.axis == axis.axis) {
                        reader.error(io::memberPath(path, QStringLiteral("axis")),
                            QStringLiteral("axis '%1' is listed twice").arg(axis.axis));
                        ok = false;
                    }
                if (ok && !axis.unit.isEmpty())
                    if (auto unit = units::parse(axis.unit); !unit) {
                        reader.error(io::memberPath(path, QStringLiteral("unit")), unit.errorText());
                        ok = false;
                    }
                if (ok)
                    axes.push_back(std::move(axis));
            }
        }
    }
    notes.append(located(where, warnings));
    if (errors.hasErrors())
        return Result<std::vector<WorkspaceAxis>>(located(where, errors));
    return axes;
}

namespace {

    // The workspace of the axes with the given indices, from their children's results (a
    // whole run: every axis, in order; while it runs, the axes finished so far).
    Result<ExperimentResult> assembleWorkspace(const Experiment& experiment,
        const std::vector<WorkspaceAxis>& axes, const Diagnostics& notes, const std::vector<int>& indices,
        const std::vector<ExperimentResult>& results)
    {
        const Subject where = Subject::experiment(experiment.name);
        Diagnostics errors;
        ExperimentResult result;
        result.experiment = experiment.name;
        result.kind = experiment.kind;
        struct Interval {
            double low, high, scale;
            QString unit;
        };
        std::vector<Interval> intervals;
        std::vector<PointResult> kept; // statistics and notes of the children
        QJsonArray described;
        for (std::size_t k = 0; k < indices.size(); ++k) {
            const auto i = static_cast<std::size_t>(indices[k]);
            const auto& axis = axes[i];
            const ExperimentResult& measured = results[k];
            const Metric* metric = measured.metrics.find(axis.metric);
            if (!metric || !std::isfinite(metric->value)) {
                QStringList names = measured.metrics.names();
                errors.error(where.at(QStringLiteral("analysis.axes[%1].metric").arg(i)),
                    !metric ? QStringLiteral("experiment '%1' has no metric '%2' (has: %3)")
                                  .arg(axis.experiment, axis.metric, names.join(QStringLiteral(", ")))
                            : QStringLiteral("metric '%1' of experiment '%2' has no finite value")
                                  .arg(axis.metric, axis.experiment));
                continue;
            }
            const double stroke = metric->value;
            const QString siUnit = metric->unit;
            Interval interval { axis.symmetric ? -std::abs(stroke) : std::min(0.0, stroke),
                axis.symmetric ? std::abs(stroke) : std::max(0.0, stroke), 1.0,
                axis.unit.isEmpty() ? siUnit : axis.unit };
            if (!axis.unit.isEmpty()) {
                const auto display = units::parse(axis.unit);
                const auto si = units::parse(siUnit);
                if (si && display->dimension != si->dimension) {
                    errors.error(where.at(QStringLiteral("analysis.axes[%1].unit").arg(i)),
                        QStringLiteral("'%1' is not a unit of metric '%2' (%3)")
                            .arg(axis.unit, axis.metric, siUnit));
                    continue;
                }
                interval.scale = display->scale;
            }
            const double range = interval.high - interval.low;
            result.metrics.set({ .name = QStringLiteral("range_") + axis.axis,
                .value = range,
                .unit = siUnit,
                .displayUnit = axis.unit.isEmpty() ? metric->displayUnit : axis.unit });
            described.append(QJsonObject { { QStringLiteral("axis"), axis.axis },
                { QStringLiteral("experiment"), axis.experiment }, { QStringLiteral("metric"), axis.metric },
                { QStringLiteral("stroke"), stroke }, { QStringLiteral("symmetric"), axis.symmetric },
                { QStringLiteral("low"), interval.low }, { QStringLiteral("high"), interval.high },
                { QStringLiteral("unit"), siUnit } });
            intervals.push_back(interval);
            PointResult child;
            child.statistics = measured.statistics;
            child.notes = measured.notes;
            kept.push_back(std::move(child));
        }
        if (errors.hasErrors())
            return Result<ExperimentResult>(errors);

        // Corners: bit j of the corner number (most significant first) picks low or high of axis j.
        const std::size_t n = intervals.size();
        if (n == 0)
            return result;
        const std::size_t corners = std::size_t(1) << n;
        result.independentName = axes[static_cast<std::size_t>(indices[0])].axis;
        result.independentUnit = intervals[0].unit;
        for (std::size_t j = 1; j < n; ++j)
            result.columns.push_back(
                { axes[static_cast<std::size_t>(indices[j])].axis, intervals[j].unit, 1.0, {} });
        for (std::size_t c = 0; c < corners; ++c)
            for (std::size_t j = 0; j < n; ++j) {
                const bool high = (c >> (n - 1 - j)) & 1u;
                const double v = (high ? intervals[j].high : intervals[j].low) / intervals[j].scale;
                if (j == 0)
                    result.independent.push_back(v);
                else
                    result.columns[j - 1].values.push_back(v);
            }
        result.details.insert(QStringLiteral("axes"), described);
        result.statistics = sumStatistics(kept);
        result.notes = notes;
        result.notes.append(collectNotes(kept));
        return result;
    }

} // namespace

Result<ExperimentResult> runWorkspace(const Project& project, const Experiment& experiment,
    const QMap<QString, QString>& overrides, const std::atomic<bool>* cancel, const QString& sourceDirectory,
    LiveResult* live, WorkerPool* pool)
{
    const Subject where = Subject::experiment(experiment.name);
    Diagnostics notes;
    auto settings = readWorkspaceSettings(experiment, notes);
    if (!settings)
        return Result<ExperimentResult>(settings.errors());
    const auto& axes = settings.value();
    Diagnostics errors;
    std::vector<const Experiment*> children;
    for (std::size_t i = 0; i < axes.size(); ++i) {
        auto child = findChild(project, experiment, axes[i].experiment,
            where.at(QStringLiteral("analysis.axes[%1].experiment").arg(i)));
        if (!child)
            errors.append(child.errors());
        else
            children.push_back(child.value());
    }
    if (errors.hasErrors())
        return Result<ExperimentResult>(errors);

    // Each axis runs its own experiment; they are independent, so in parallel.
    const QMap<QString, QString> base = parentOverrides(experiment, overrides);
    std::vector<std::optional<ExperimentResult>> results(axes.size());
    std::vector<Diagnostics> failures(axes.size());
    QString threadNote;
    const int threads = workerCount(experiment.analysis, &threadNote);
    if (!threadNote.isEmpty())
        notes.warning(where, threadNote);
    std::optional<WorkerPool> ownPool; // when the workspace is the outermost study of the run
    WorkerPool& workers = pool ? *pool : ownPool.emplace(threads);
    std::vector<int> all(axes.size());
    for (std::size_t i = 0; i < all.size(); ++i)
        all[i] = static_cast<int>(i);
    const auto assemble = [&](const std::vector<int>& indices, const std::vector<ExperimentResult>& done) {
        auto box = assembleWorkspace(experiment, axes, notes, indices, done);
        if (box)
            return std::move(box.value());
        ExperimentResult empty; // the run reports the error at its end
        empty.experiment = experiment.name;
        empty.kind = experiment.kind;
        return empty;
    };
    LivePoints<ExperimentResult> feed(live, assemble({}, {}), static_cast<int>(axes.size()), assemble);
    const bool complete = workers.parallelFor(
        static_cast<int>(axes.size()),
        [&](int i) {
            const auto k = static_cast<std::size_t>(i);
            auto r = runExperiment(kinds::RunContext { .project = project,
                                       .overrides = base,
                                       .cancel = cancel,
                                       .sourceDirectory = sourceDirectory,
                                       .pool = &workers },
                *children[k]);
            if (r) {
                results[k] = std::move(r.value());
                feed.add(i, *results[k]);
            } else {
                failures[k] = r.errors();
            }
        },
        cancel);
    feed.flush();
    for (std::size_t i = 0; i < axes.size(); ++i)
        for (const auto& d : failures[i])
            errors.error(where, QStringLiteral("axis '%1': %2").arg(axes[i].axis, d.toString()));
    if (!complete && !errors.hasErrors())
        errors.error(where, QStringLiteral("cancelled"));
    if (errors.hasErrors())
        return Result<ExperimentResult>(errors);

    std::vector<ExperimentResult> measured;
    for (auto& r : results)
        measured.push_back(std::move(*r));
    return assembleWorkspace(experiment, axes, notes, all, measured);
}

} // namespace paynter::analysis
