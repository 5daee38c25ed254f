#include "core/analysis/shard.h"

#include "core/analysis/parallel_children.h"
#include "core/io/exact_number.h"
#include "core/io/metric_json.h"
#include "core/io/project_format.h"
#include "core/io/result_files.h"
#include "core/kinds/experiment_kinds.h"

#include <QCryptographicHash>
#include <QJsonArray>
#include <QJsonDocument>
#include <QRegularExpression>

namespace paynter::analysis {

namespace {

    const QString kFormat = QStringLiteral("paynter-shard");
    constexpr int kVersion = 1;

    QJsonArray numbers(const std::vector<double>& values)
    {
        QJsonArray array;
        for (double v : values)
            array.append(io::exactNumber(v));
        return array;
    }

    QString fingerprint(const Project& project, const QMap<QString, QString>& overrides)
    {
        QCryptographicHash hash(QCryptographicHash::Sha256);
        Project model = project;
        model.ui = {}; // the editor's view state does not change results
        hash.addData(io::writeProject(model));
        for (auto it = overrides.begin(); it != overrides.end(); ++it) {
            hash.addData(QByteArrayView("\n"));
            hash.addData(it.key().toUtf8());
            hash.addData(QByteArrayView("="));
            hash.addData(it.value().toUtf8());
        }
        return QString::fromLatin1(hash.result().toHex());
    }

    Result<const kinds::PointStudy*> pointStudy(const Experiment& experiment)
    {
        const kinds::ExperimentKind* kind = kinds::findExperimentKind(experiment.kind);
        if (kind && kind->shards.plan && kind->shards.aggregate)
            return &kind->shards;
        QStringList splittable;
        for (const kinds::ExperimentKind& k : kinds::experimentKinds())
            if (k.shards.plan)
                splittable << k.name;
        return Result<const kinds::PointStudy*>::failure(Subject::experiment(experiment.name),
            QStringLiteral("a '%1' experiment cannot be split into shards (only %2)")
                .arg(experiment.kind, splittable.join(QStringLiteral(" and "))));
    }

    Result<PointPlan> plan(const Project& project, const Experiment& experiment,
        const QMap<QString, QString>& overrides, const QString& sourceDirectory = {})
    {
        auto study = pointStudy(experiment);
        if (!study)
            return Result<PointPlan>(study.errors());
        return study.value()->plan(project, experiment, overrides, sourceDirectory);
    }

    ExperimentResult aggregate(const PointPlan& plan, const Experiment& experiment,
        const std::vector<int>& indices, const std::vector<PointResult>& points)
    {
        return kinds::findExperimentKind(experiment.kind)
            ->shards.aggregate(plan, experiment, indices, points);
    }

    QJsonObject statisticsJson(const solve::SolverStatistics& s)
    {
        return { { QStringLiteral("method"), s.method }, { QStringLiteral("linearSolver"), s.linearSolver },
            { QStringLiteral("steps"), static_cast<qint64>(s.steps) },
            { QStringLiteral("rhsEvaluations"), static_cast<qint64>(s.rhsEvaluations) },
            { QStringLiteral("errorTestFailures"), static_cast<qint64>(s.errorTestFailures) },
            { QStringLiteral("convergenceFailures"), static_cast<qint64>(s.convergenceFailures) },
            { QStringLiteral("jacobianEvaluations"), static_cast<qint64>(s.jacobianEvaluations) },
            { QStringLiteral("reason"), s.reason } };
    }

    solve::SolverStatistics statisticsFrom(const QJsonObject& o)
    {
        solve::SolverStatistics s;
        s.method = o.value(QStringLiteral("method")).toString();
        s.linearSolver = o.value(QStringLiteral("linearSolver")).toString();
        s.steps = static_cast<long>(o.value(QStringLiteral("steps")).toInteger());
        s.rhsEvaluations = static_cast<long>(o.value(QStringLiteral("rhsEvaluations")).toInteger());
        s.errorTestFailures = static_cast<long>(o.value(QStringLiteral("errorTestFailures")).toInteger());
        s.convergenceFailures = static_cast<long>(o.value(QStringLiteral("convergenceFailures")).toInteger());
        s.jacobianEvaluations = static_cast<long>(o.value(QStringLiteral("jacobianEvaluations")).toInteger());
        s.reason = o.value(QStringLiteral("reason")).toString();
        return s;
    }

    QJsonObject pointJson(int index, const PointResult& p)
    {
        QJsonArray metrics;
        for (const Metric& m : p.metrics)
            metrics.append(io::shardMetricJson(m));
        QJsonArray notes;
        for (const auto& d : p.notes)
            notes.append(QJsonObject {
                { QStringLiteral("severity"),
                    d.severity == Severity::Error ? QStringLiteral("error") : QStringLiteral("warning") },
                { QStringLiteral("location"), d.location }, { QStringLiteral("message"), d.message } });
        QJsonObject o { { QStringLiteral("index"), index }, { QStringLiteral("metrics"), metrics },
            { QStringLiteral("statistics"), statisticsJson(p.statistics) },
            { QStringLiteral("notes"), notes } };
        if (!p.times.empty() || !p.series.empty()) {
            o.insert(QStringLiteral("times"), numbers(p.times));
            o.insert(QStringLiteral("series"), numbers(p.series));
            o.insert(QStringLiteral("seriesUnit"), p.seriesUnit);
        }
        return o;
    }

    std::optional<std::vector<double>> numbersFrom(const QJsonValue& value)
    {
        std::vector<double> out;
        for (const QJsonValue& v : value.toArray()) {
            const auto number = io::readExactNumber(v);
            if (!number)
                return std::nullopt;
            out.push_back(*number);
        }
        return out;
    }

    std::optional<PointResult> pointFrom(const QJsonObject& o)
    {
        PointResult p;
        for (const QJsonValue& m : o.value(QStringLiteral("metrics")).toArray()) {
            auto metric = io::shardMetricFrom(m);
            if (!metric)
                return std::nullopt;
            p.metrics.set(std::move(*metric));
        }
        auto times = numbersFrom(o.value(QStringLiteral("times")));
        auto series = numbersFrom(o.value(QStringLiteral("series")));
        if (!times || !series || times->size() != series->size())
            return std::nullopt;
        p.times = std::move(*times);
        p.series = std::move(*series);
        p.seriesUnit = o.value(QStringLiteral("seriesUnit")).toString();
        p.statistics = statisticsFrom(o.value(QStringLiteral("statistics")).toObject());
        for (const QJsonValue& n : o.value(QStringLiteral("notes")).toArray()) {
            const QJsonObject note = n.toObject();
            p.notes.add({ note.value(QStringLiteral("severity")).toString() == QLatin1String("error")
                    ? Severity::Error
                    : Severity::Warning,
                note.value(QStringLiteral("location")).toString(),
                note.value(QStringLiteral("message")).toString() });
        }
        return p;
    }

} // namespace

Result<ShardSpec> parseShard(const QString& text)
{
    static const QRegularExpression pattern(QStringLiteral("^\\s*(\\d{1,9})\\s*/\\s*(\\d{1,9})\\s*$"));
    const auto match = pattern.match(text);
    ShardSpec shard;
    if (match.hasMatch()) {
        shard.index = match.captured(1).toInt();
        shard.count = match.captured(2).toInt();
        if (shard.count >= 1 && shard.index >= 1 && shard.index <= shard.count)
            return shard;
    }
    return Result<ShardSpec>::failure(QStringLiteral("--shard"),
        QStringLiteral("expected K/N with 1 <= K <= N (e.g. 3/8), got '%1'").arg(text));
}

std::vector<int> shardIndices(int points, const ShardSpec& shard)
{
    const auto n = static_cast<qint64>(points);
    const auto first = static_cast<int>(n * (shard.index - 1) / shard.count);
    const auto end = static_cast<int>(n * shard.index / shard.count);
    std::vector<int> indices;
    for (int i = first; i < end; ++i)
        indices.push_back(i);
    return indices;
}

QString shardBaseName(const QString& experiment, const ShardSpec& shard)
{
    return QStringLiteral("%1.shard-%2-of-%3").arg(experiment).arg(shard.index).arg(shard.count);
}

bool isShardable(const QString& kind)
{
    return kind == QLatin1String("parameter_sweep") || kind == QLatin1String("monte_carlo");
}

Result<ShardOutput> runShard(const Project& project, const Experiment& experiment,
    const QMap<QString, QString>& overrides, const ShardSpec& shard, const std::atomic<bool>* cancel,
    const QString& sourceDirectory)
{
    auto planned = plan(project, experiment, overrides, sourceDirectory);
    if (!planned)
        return Result<ShardOutput>(planned.errors());
    const std::vector<int> indices = shardIndices(planned->size(), shard);
    auto points = planned->run(project, indices, cancel, sourceDirectory);
    if (!points)
        return Result<ShardOutput>(points.errors());
    ShardOutput output;
    output.baseName = shardBaseName(experiment.name, shard);
    ExperimentResult partial = aggregate(planned.value(), experiment, indices, points.value());
    partial.experiment = output.baseName;
    output.csv = io::resultCsv(partial);
    QJsonArray results;
    for (std::size_t k = 0; k < indices.size(); ++k)
        results.append(pointJson(indices[k], points.value()[k]));
    QJsonObject set;
    for (auto it = overrides.begin(); it != overrides.end(); ++it)
        set.insert(it.key(), it.value());
    const QJsonObject root { { QStringLiteral("format"), kFormat }, { QStringLiteral("version"), kVersion },
        { QStringLiteral("experiment"), experiment.name }, { QStringLiteral("kind"), experiment.kind },
        { QStringLiteral("shard"), shard.index }, { QStringLiteral("shards"), shard.count },
        { QStringLiteral("points"), planned->size() },
        { QStringLiteral("fingerprint"), fingerprint(project, overrides) },
        { QStringLiteral("overrides"), set }, { QStringLiteral("results"), results } };
    output.json = QJsonDocument(root).toJson(QJsonDocument::Compact);
    return output;
}

Result<ExperimentResult> mergeShards(const Project& project, const Experiment& experiment,
    const std::vector<std::pair<QString, QByteArray>>& files, const QString& sourceDirectory)
{
    const Subject where = Subject::experiment(experiment.name);
    if (files.empty())
        return Result<ExperimentResult>::failure(where, QStringLiteral("no shard files to merge"));
    Diagnostics errors;
    std::optional<QMap<QString, QString>> overrides;
    int shards = 0, total = -1;
    QString print;
    std::vector<std::optional<PointResult>> slots;
    std::vector<QString> from;
    std::vector<bool> seenShard;
    for (const auto& [name, bytes] : files) {
        QJsonParseError parseError;
        const QJsonDocument document = QJsonDocument::fromJson(bytes, &parseError);
        const QJsonObject root = document.object();
        if (parseError.error != QJsonParseError::NoError
            || root.value(QStringLiteral("format")).toString() != kFormat) {
            errors.error(name, QStringLiteral("not a Paynter shard file"));
            continue;
        }
        if (root.value(QStringLiteral("version")).toInt() != kVersion) {
            errors.error(name,
                QStringLiteral("shard file version %1; this Paynter reads version %2")
                    .arg(root.value(QStringLiteral("version")).toInt())
                    .arg(kVersion));
            continue;
        }
        if (root.value(QStringLiteral("experiment")).toString() != experiment.name
            || root.value(QStringLiteral("kind")).toString() != experiment.kind) {
            errors.error(name,
                QStringLiteral("is a shard of experiment '%1' (%2), not of '%3' (%4)")
                    .arg(root.value(QStringLiteral("experiment")).toString(),
                        root.value(QStringLiteral("kind")).toString(), experiment.name, experiment.kind));
            continue;
        }
        const int shard = root.value(QStringLiteral("shard")).toInt();
        const int count = root.value(QStringLiteral("shards")).toInt();
        const int points = root.value(QStringLiteral("points")).toInt(-1);
        if (shards == 0) {
            shards = count;
            total = points;
            print = root.value(QStringLiteral("fingerprint")).toString();
            seenShard.assign(static_cast<std::size_t>(std::max(0, count)), false);
            slots.resize(static_cast<std::size_t>(std::max(0, points)));
            from.resize(slots.size());
            QMap<QString, QString> set;
            const QJsonObject o = root.value(QStringLiteral("overrides")).toObject();
            for (auto it = o.begin(); it != o.end(); ++it)
                set.insert(it.key(), it.value().toString());
            overrides = set;
        } else if (count != shards || points != total
            || root.value(QStringLiteral("fingerprint")).toString() != print) {
            errors.error(name,
                QStringLiteral("belongs to another split or another version of the project than %1")
                    .arg(files.front().first));
            continue;
        }
        if (shard < 1 || shard > shards) {
            errors.error(name, QStringLiteral("shard %1 of %2 is out of range").arg(shard).arg(shards));
            continue;
        }
        if (seenShard[static_cast<std::size_t>(shard - 1)]) {
            errors.error(name, QStringLiteral("shard %1 of %2 is given twice").arg(shard).arg(shards));
            continue;
        }
        seenShard[static_cast<std::size_t>(shard - 1)] = true;
        for (const QJsonValue& value : root.value(QStringLiteral("results")).toArray()) {
            const QJsonObject o = value.toObject();
            const int index = o.value(QStringLiteral("index")).toInt(-1);
            auto point = pointFrom(o);
            if (index < 0 || index >= total || !point) {
                errors.error(name, QStringLiteral("a malformed result (index %1)").arg(index));
                continue;
            }
            auto& slot = slots[static_cast<std::size_t>(index)];
            if (slot) {
                errors.error(name,
                    QStringLiteral("point %1 is also in %2")
                        .arg(index + 1)
                        .arg(from[static_cast<std::size_t>(index)]));
                continue;
            }
            slot = std::move(*point);
            from[static_cast<std::size_t>(index)] = name;
        }
    }
    if (errors.hasErrors())
        return Result<ExperimentResult>(errors);
    QStringList missingShards;
    for (std::size_t k = 0; k < seenShard.size(); ++k)
        if (!seenShard[k])
            missingShards << QString::number(k + 1);
    if (!missingShards.isEmpty())
        return Result<ExperimentResult>::failure(where,
            QStringLiteral("missing shard(s) %1 of %2")
                .arg(missingShards.join(QStringLiteral(", ")))
                .arg(shards));
    if (fingerprint(project, *overrides) != print)
        return Result<ExperimentResult>::failure(where,
            QStringLiteral("the shards were computed from another version of the project (or other --set "
                           "values); run them again"));
    auto planned = plan(project, experiment, *overrides, sourceDirectory);
    if (!planned)
        return Result<ExperimentResult>(planned.errors());
    if (planned->size() != total)
        return Result<ExperimentResult>::failure(where,
            QStringLiteral("the shards hold %1 points, the experiment has %2")
                .arg(total)
                .arg(planned->size()));
    std::vector<PointResult> points;
    points.reserve(slots.size());
    for (std::size_t i = 0; i < slots.size(); ++i) {
        if (!slots[i])
            return Result<ExperimentResult>::failure(
                where, QStringLiteral("point %1 is in no shard").arg(i + 1));
        points.push_back(std::move(*slots[i]));
    }
    return aggregate(planned.value(), experiment, planned->allIndices(), points);
}

} // namespace paynter::analysis
