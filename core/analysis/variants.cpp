#include "core/analysis/variants.h"
#include "core/analysis/analysis_settings.h"

#include "core/analysis/live_points.h"
#include "core/analysis/parallel_for.h"
#include "core/io/json_reader.h"

#include <QJsonArray>
#include <QRegularExpression>

namespace paynter::analysis {

namespace {

    constexpr qsizetype kMaxVariants = 100;

} // namespace

std::vector<kinds::SettingField> variantsSettings()
{
    using kinds::SettingType;
    return {
        childExperimentSetting(),
        { .key = "variants", .type = SettingType::Records, .help = "1 to 100 named sets of parameter values", .required = true,
            .items = {
                { .key = "name", .type = SettingType::Text, .help = "letters, digits, _ and -; unique", .required = true },
                { .key = "description", .type = SettingType::Text, .help = "what the variant is" },
                { .key = "parameters", .type = SettingType::Assignments, .help = "values: name = expression", .defaultText = "none" },
            } },
        { .key = "output", .type = SettingType::Text, .help = "a column of the child's result to overlay", .defaultText = "none" },
        threadsSetting(),
    };
}

Result<VariantSettings> readVariantSettings(const Experiment& experiment, Diagnostics& notes)
{
    const Subject where = Subject::experiment(experiment.name);
    Diagnostics errors, warnings;
    io::JsonReader reader(errors, &warnings);
    const QJsonObject& analysis = experiment.analysis;
    reader.checkKeys(analysis, kAnalysisKey, kinds::settingKeys(variantsSettings()));
    VariantSettings settings;
    reader.readString(
        analysis, kAnalysisKey, QStringLiteral("experiment"), io::Presence::Required, settings.experiment);
    reader.readString(
        analysis, kAnalysisKey, QStringLiteral("output"), io::Presence::Optional, settings.output);
    qint64 threads = 0;
    reader.readInteger(
        analysis, kAnalysisKey, QStringLiteral("threads"), io::Presence::Optional, 0, 4096, threads);
    const QString listPath = io::memberPath(kAnalysisKey, QStringLiteral("variants"));
    static const QRegularExpression identifier(QStringLiteral("^[A-Za-z_][A-Za-z0-9_-]*$"));
    if (const auto value
        = reader.lookup(analysis, kAnalysisKey, QStringLiteral("variants"), io::Presence::Required,
            QStringLiteral("a list of variants, each { \"name\", \"description\", \"parameters\" }"))) {
        if (const auto array = reader.asArray(*value, listPath)) {
            if (array->isEmpty() || array->size() > kMaxVariants)
                reader.error(listPath,
                    QStringLiteral("expected 1 to %1 variants, found %2")
                        .arg(kMaxVariants)
                        .arg(array->size()));
            for (qsizetype i = 0; i < array->size() && i < kMaxVariants; ++i) {
                const QString path = io::itemPath(listPath, i);
                const auto object = reader.asObject(array->at(i), path);
                if (!object)
                    continue;
                reader.checkKeys(*object, path,
                    kinds::settingKeys(kinds::recordFields(variantsSettings(), QStringLiteral("variants"))));
                Variant variant;
                bool ok = reader.readString(
                    *object, path, QStringLiteral("name"), io::Presence::Required, variant.name);
                reader.readString(*object, path, QStringLiteral("description"), io::Presence::Optional,
                    variant.description);
                variant.parameters = reader.readExpressionMap(*object, path, QStringLiteral("parameters"));
                if (ok && !identifier.match(variant.name).hasMatch()) {
                    reader.error(io::memberPath(path, QStringLiteral("name")),
                        QStringLiteral("expected a name of letters, digits, _ and - such as \"paper\" or "
                                       "\"cp-parallel\", found \"%1\"")
                            .arg(variant.name));
                    ok = false;
                }
                for (const auto& earlier : settings.variants)
                    if (ok && earlier.name == variant.name) {
                        reader.error(io::memberPath(path, QStringLiteral("name")),
                            QStringLiteral("variant '%1' is listed twice").arg(variant.name));
                        ok = false;
                    }
                if (ok)
                    settings.variants.push_back(std::move(variant));
            }
        }
    }
    notes.append(located(where, warnings));
    if (errors.hasErrors())
        return Result<VariantSettings>(located(where, errors));
    return settings;
}

namespace {

    // The result from the variants with the given indices (a whole run: all, in order).
    ExperimentResult assembleVariants(const Experiment& experiment, const VariantSettings& settings,
        const QString& childKind, const Diagnostics& notes, const std::vector<int>& indices,
        const std::vector<PointResult>& points)
    {
        ExperimentResult result;
        result.experiment = experiment.name;
        result.kind = experiment.kind;
        QJsonArray described;
        for (std::size_t k = 0; k < indices.size(); ++k) {
            const Variant& variant = settings.variants[static_cast<std::size_t>(indices[k])];
            const PointResult& point = points[k];
            for (Metric m : point.metrics) {
                m.name = variant.name + QLatin1Char('.') + m.name;
                result.metrics.set(std::move(m));
            }
            QJsonObject parameters;
            for (auto it = variant.parameters.begin(); it != variant.parameters.end(); ++it)
                parameters.insert(it.key(), it.value());
            described.append(QJsonObject { { QStringLiteral("name"), variant.name },
                { QStringLiteral("description"), variant.description },
                { QStringLiteral("parameters"), parameters } });
            if (!settings.output.isEmpty()) {
                if (k == 0) {
                    result.independentName = point.timesName;
                    result.independentUnit = point.timesUnit;
                    result.independent = point.times;
                }
                result.columns.push_back({ QStringLiteral("%1 (%2)").arg(settings.output, variant.name),
                    point.seriesUnit, 1.0, point.series });
            }
        }
        if (settings.output.isEmpty()) {
            // No output to overlay: one row per variant with its metrics.
            result.independentName = QStringLiteral("variant");
            result.independentUnit = QString();
            result.labelName = QStringLiteral("name");
            for (int i : indices) {
                result.independent.push_back(static_cast<double>(i + 1));
                result.labels << settings.variants[static_cast<std::size_t>(i)].name;
            }
            for (const Metric& metric : metricsOfAnyPoint(points)) {
                OutputColumn column { metric.name, metric.unit, 1.0, {} };
                for (const PointResult& p : points)
                    column.values.push_back(metricValue(p, metric.name));
                result.columns.push_back(std::move(column));
            }
        }
        result.details.insert(QStringLiteral("experiment"), settings.experiment);
        result.details.insert(QStringLiteral("childKind"), childKind);
        result.details.insert(QStringLiteral("output"), settings.output);
        result.details.insert(QStringLiteral("variants"), described);
        result.statistics = sumStatistics(points);
        result.notes = notes;
        result.notes.append(collectNotes(points));
        return result;
    }

} // namespace

Result<ExperimentResult> runVariants(const Project& project, const Experiment& experiment,
    const QMap<QString, QString>& overrides, const std::atomic<bool>* cancel, const QString& sourceDirectory,
    LiveResult* live, WorkerPool* pool)
{
    const Subject where = Subject::experiment(experiment.name);
    Diagnostics notes;
    auto read = readVariantSettings(experiment, notes);
    if (!read)
        return Result<ExperimentResult>(read.errors());
    const VariantSettings& settings = read.value();
    auto child = studyChild(
        project, experiment, settings.experiment, overrides, cancel, sourceDirectory, pool, notes);
    if (!child)
        return Result<ExperimentResult>(child.errors());

    ChildRuns& runs = child->runs;
    for (const Variant& variant : settings.variants) {
        QMap<QString, QString> combined = child->base;
        for (auto it = variant.parameters.begin(); it != variant.parameters.end(); ++it)
            combined.insert(it.key(), it.value());
        runs.overrides.push_back(std::move(combined));
    }
    runs.seriesOutput = settings.output;
    const auto assemble = [&](const std::vector<int>& indices, const std::vector<PointResult>& done) {
        return assembleVariants(experiment, settings, child->child->kind, notes, indices, done);
    };
    LivePoints<PointResult> feed(
        live, assemble({}, {}), static_cast<int>(settings.variants.size()), assemble);
    runs.onPoint = feed.sink();
    auto points = runChildPoints(runs, where, [&](int i) {
        return QStringLiteral("variant '%1'").arg(settings.variants[static_cast<std::size_t>(i)].name);
    });
    feed.flush();
    if (!points)
        return Result<ExperimentResult>(points.errors());
    std::vector<int> all(settings.variants.size());
    for (std::size_t i = 0; i < all.size(); ++i)
        all[i] = static_cast<int>(i);
    return assemble(all, points.value());
}

} // namespace paynter::analysis
