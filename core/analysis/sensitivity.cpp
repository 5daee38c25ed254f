#include "core/analysis/sensitivity.h"

#include "core/analysis/parallel_for.h"
#include "core/expression/expr.h"
#include "core/io/json_reader.h"

#include <QJsonArray>

#include <algorithm>
#include <cmath>
#include <limits>

namespace paynter::analysis {

namespace {

    const QString kRoot = QStringLiteral("analysis");
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

    std::optional<QStringList> readNames(io::JsonReader& reader, const QJsonObject& object, const QString& key)
    {
        const QString path = io::memberPath(kRoot, key);
        const auto value = reader.lookup(object, kRoot, key, io::Presence::Optional, {});
        if (!value)
            return QStringList();
        const auto array = reader.asArray(*value, path);
        if (!array)
            return std::nullopt;
        QStringList names;
        bool ok = true;
        for (qsizetype i = 0; i < array->size(); ++i) {
            const auto name = reader.asString(array->at(i), io::itemPath(path, i));
            if (!name)
                ok = false;
            else if (names.contains(*name)) {
                reader.error(io::itemPath(path, i), QStringLiteral("'%1' is listed twice").arg(*name));
                ok = false;
            } else
                names << *name;
        }
        if (ok && names.isEmpty())
            reader.error(path, QStringLiteral("expected at least one name (or leave it out for all)"));
        return ok ? std::optional(names) : std::nullopt;
    }

    struct Row {
        QString parameter;
        double nominalSi = 0.0;
        std::vector<double> s; // per metric
        double key = -1.0;     // ranking key
    };

} // namespace

Result<SensitivitySettings> readSensitivitySettings(const Experiment& experiment, Diagnostics& notes)
{
    const QString where = QStringLiteral("experiment '%1'").arg(experiment.name);
    Diagnostics errors, warnings;
    io::JsonReader reader(errors, &warnings);
    const QJsonObject& analysis = experiment.analysis;
    reader.checkKeys(analysis, kRoot, { "experiment", "parameters", "metrics", "step", "rankBy", "threads" });
    SensitivitySettings settings;
    reader.readString(analysis, kRoot, QStringLiteral("experiment"), io::Presence::Required, settings.experiment);
    if (reader.readNumber(analysis, kRoot, QStringLiteral("step"), io::Presence::Optional, settings.step)
        && !(settings.step > 0.0 && settings.step <= 0.1))
        reader.error(io::memberPath(kRoot, QStringLiteral("step")),
            QStringLiteral("expected a relative step above 0 and at most 0.1, found %1").arg(settings.step));
    reader.readString(analysis, kRoot, QStringLiteral("rankBy"), io::Presence::Optional, settings.rankBy);
    qint64 threads = 0;
    reader.readInteger(analysis, kRoot, QStringLiteral("threads"), io::Presence::Optional, 0, 4096, threads);
    if (auto names = readNames(reader, analysis, QStringLiteral("parameters")))
        settings.parameters = *names;
    if (auto names = readNames(reader, analysis, QStringLiteral("metrics")))
        settings.metrics = *names;
    notes.append(located(where, warnings));
    if (errors.hasErrors())
        return Result<SensitivitySettings>(located(where, errors));
    return settings;
}

Result<ExperimentResult> runSensitivity(const Project& project, const Experiment& experiment,
    const QMap<QString, QString>& overrides, const std::atomic<bool>* cancel, const QString& sourceDirectory)
{
    const QString where = QStringLiteral("experiment '%1'").arg(experiment.name);
    Diagnostics notes;
    auto settings = readSensitivitySettings(experiment, notes);
    if (!settings)
        return Result<ExperimentResult>(settings.errors());
    auto child = findChild(project, experiment, settings->experiment, where + QStringLiteral(": analysis.experiment"));
    if (!child)
        return Result<ExperimentResult>(child.errors());
    const QMap<QString, QString> base = parentOverrides(experiment, overrides);
    auto model = CompiledModel::build(project, parentOverrides(*child.value(), base), child.value()->model, sourceDirectory);
    if (!model)
        return Result<ExperimentResult>(located(where, model.errors()));
    const auto& table = model->system.parameters;

    // The parameters and their nominal values (in their units).
    struct Chosen {
        QString name;
        double nominal;
        double nominalSi;
    };
    std::vector<Chosen> chosen;
    QJsonArray skipped;
    Diagnostics errors;
    if (settings->parameters.isEmpty()) {
        for (int i = 0; i < table.size(); ++i) {
            if (!expr::isConstant(table.resolvedExpression(i)))
                continue; // a formula of other parameters: its inputs are varied instead
            if (table.value(i) == 0.0) {
                skipped.append(table.parameter(i).name);
                continue;
            }
            chosen.push_back({ table.parameter(i).name, table.value(i) / table.scale(i), table.value(i) });
        }
    } else {
        for (qsizetype j = 0; j < settings->parameters.size(); ++j) {
            const QString location = where + QStringLiteral(": analysis.parameters[%1]").arg(j);
            auto entry = lookupParameter(table, settings->parameters[j], location);
            if (!entry) {
                errors.append(entry.errors());
                continue;
            }
            if (entry->nominal == 0.0) {
                errors.error(location, QStringLiteral("parameter '%1' is 0; its normalised sensitivity d ln M / d ln p is not defined")
                                           .arg(settings->parameters[j]));
                continue;
            }
            const int index = table.indexOf(settings->parameters[j]);
            chosen.push_back({ settings->parameters[j], entry->nominal, table.value(index) });
        }
    }
    if (errors.hasErrors())
        return Result<ExperimentResult>(errors);
    if (chosen.empty())
        return Result<ExperimentResult>::failure(where, QStringLiteral("no parameter to vary (every independent parameter is 0)"));

    // Run 0 is the nominal point; runs 2j+1 and 2j+2 move parameter j up and down.
    const double h = settings->step;
    ChildRuns runs;
    runs.project = &project;
    runs.child = child.value();
    runs.overrides.push_back(base);
    for (const auto& c : chosen)
        for (double sign : { 1.0, -1.0 }) {
            QMap<QString, QString> o = base;
            o.insert(c.name, exactText(c.nominal * (1.0 + sign * h)));
            runs.overrides.push_back(o);
        }
    QString threadNote;
    runs.threads = workerCount(experiment.analysis, &threadNote);
    if (!threadNote.isEmpty())
        notes.warning(where, threadNote);
    runs.cancel = cancel;
    runs.sourceDirectory = sourceDirectory;
    auto points = runChildPoints(runs, where, [&](int i) {
        if (i == 0)
            return QStringLiteral("nominal run");
        const auto& c = chosen[static_cast<std::size_t>((i - 1) / 2)];
        return QStringLiteral("%1 * (1 %2 %3)").arg(c.name, i % 2 ? QStringLiteral("+") : QStringLiteral("-")).arg(h);
    });
    if (!points)
        return Result<ExperimentResult>(points.errors());
    const auto& p = points.value();

    // The metrics of the nominal run (or the chosen subset).
    std::vector<std::pair<QString, QString>> metrics;
    for (const auto& m : p.front().metrics)
        if (settings->metrics.isEmpty() || settings->metrics.contains(m.name))
            metrics.emplace_back(m.name, m.unit);
    for (qsizetype j = 0; j < settings->metrics.size(); ++j)
        if (std::none_of(metrics.begin(), metrics.end(), [&](const auto& m) { return m.first == settings->metrics[j]; }))
            errors.error(where + QStringLiteral(": analysis.metrics[%1]").arg(j),
                QStringLiteral("experiment '%1' has no metric '%2'").arg(child.value()->name, settings->metrics[j]));
    if (metrics.empty() && !errors.hasErrors())
        errors.error(where, QStringLiteral("experiment '%1' computes no metrics; give it some").arg(child.value()->name));
    int rankColumn = -1;
    for (std::size_t m = 0; m < metrics.size(); ++m)
        if (metrics[m].first == settings->rankBy)
            rankColumn = static_cast<int>(m);
    if (!settings->rankBy.isEmpty() && rankColumn < 0)
        errors.error(where + QStringLiteral(": analysis.rankBy"), QStringLiteral("no metric '%1' among the sensitivities").arg(settings->rankBy));
    if (errors.hasErrors())
        return Result<ExperimentResult>(errors);

    std::vector<Row> rows;
    for (std::size_t j = 0; j < chosen.size(); ++j) {
        Row row { chosen[j].name, chosen[j].nominalSi, {}, -1.0 };
        for (const auto& [name, unit] : metrics) {
            const double m0 = metricValue(p[0], name);
            const double up = metricValue(p[2 * j + 1], name);
            const double down = metricValue(p[2 * j + 2], name);
            double s = (up - down) / (2.0 * h * m0);
            if (!(m0 != 0.0) || !std::isfinite(s)) {
                s = kNaN;
                notes.warning(where, QStringLiteral("the sensitivity of '%1' to '%2' is not defined (metric %3 at the nominal point)")
                                         .arg(name, chosen[j].name).arg(m0));
            }
            row.s.push_back(s);
        }
        for (std::size_t m = 0; m < row.s.size(); ++m)
            if ((rankColumn < 0 || static_cast<int>(m) == rankColumn) && std::isfinite(row.s[m]))
                row.key = std::max(row.key, std::abs(row.s[m]));
        rows.push_back(std::move(row));
    }
    auto byKey = [](const Row& a, const Row& b) { return a.key != b.key ? a.key > b.key : a.parameter < b.parameter; };
    std::sort(rows.begin(), rows.end(), byKey);

    ExperimentResult result;
    result.experiment = experiment.name;
    result.kind = experiment.kind;
    result.labelName = QStringLiteral("parameter");
    result.independentName = QStringLiteral("rank");
    result.independentUnit = QString();
    result.columns.push_back({ QStringLiteral("nominal"), QString(), 1.0, {} });
    for (const auto& m : metrics)
        result.columns.push_back({ QStringLiteral("S_") + m.first, QString(), 1.0, {} });
    for (std::size_t r = 0; r < rows.size(); ++r) {
        result.labels << rows[r].parameter;
        result.independent.push_back(static_cast<double>(r + 1));
        result.columns[0].values.push_back(rows[r].nominalSi);
        for (std::size_t m = 0; m < metrics.size(); ++m) {
            result.columns[m + 1].values.push_back(rows[r].s[m]);
            result.metrics.insert(QStringLiteral("S.%1.%2").arg(metrics[m].first, rows[r].parameter),
                QJsonObject { { QStringLiteral("value"), jsonNumber(rows[r].s[m]) }, { QStringLiteral("unit"), QStringLiteral("1") } });
        }
    }
    QJsonObject rankings, nominal;
    for (std::size_t m = 0; m < metrics.size(); ++m) {
        std::vector<const Row*> order;
        for (const auto& row : rows)
            order.push_back(&row);
        auto key = [m](const Row* r) { return std::isfinite(r->s[m]) ? std::abs(r->s[m]) : -1.0; };
        std::stable_sort(order.begin(), order.end(), [&](const Row* a, const Row* b) {
            return key(a) != key(b) ? key(a) > key(b) : a->parameter < b->parameter;
        });
        QJsonArray list;
        for (const Row* r : order)
            list.append(QJsonObject { { QStringLiteral("parameter"), r->parameter }, { QStringLiteral("sensitivity"), jsonNumber(r->s[m]) } });
        rankings.insert(metrics[m].first, list);
        nominal.insert(metrics[m].first,
            QJsonObject { { QStringLiteral("value"), jsonNumber(metricValue(p[0], metrics[m].first)) }, { QStringLiteral("unit"), metrics[m].second } });
    }
    result.details = QJsonObject { { QStringLiteral("child"), child.value()->name }, { QStringLiteral("method"), QStringLiteral("central finite differences") },
        { QStringLiteral("step"), h }, { QStringLiteral("nominal"), nominal }, { QStringLiteral("rankings"), rankings },
        { QStringLiteral("skipped"), skipped } };
    result.statistics = sumStatistics(p);
    result.notes = notes;
    result.notes.append(collectNotes(p));
    return result;
}

} // namespace paynter::analysis
