#include "core/analysis/sensitivity.h"
#include "core/analysis/analysis_settings.h"
#include "core/util/numbers.h"

#include "core/analysis/exact_sensitivity.h"
#include "core/analysis/live_points.h"
#include "core/analysis/parallel_for.h"
#include "core/expression/expr.h"
#include "core/io/json_reader.h"

#include <QJsonArray>

#include <algorithm>
#include <cmath>
#include <limits>

namespace paynter::analysis {

namespace {

    const QString kCvodes = QStringLiteral("cvodes");
    const QString kFiniteDifference = QStringLiteral("finite-difference");

    std::optional<QStringList> readNames(
        io::JsonReader& reader, const QJsonObject& object, const QString& key)
    {
        const QString path = io::memberPath(kAnalysisKey, key);
        const auto value = reader.lookup(object, kAnalysisKey, key, io::Presence::Optional, {});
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

    struct Chosen {
        QString name;
        double nominal = 0.0; // in its unit
        double nominalSi = 0.0;
        int index = -1; // in the child's parameter table
    };

    struct Row {
        QString parameter;
        double nominalSi = 0.0;
        std::vector<double> s; // per metric
        std::vector<double> fd; // per metric: the finite difference (NaN when not run)
        std::vector<bool> exact; // per metric: s is from CVODES
        double key = -1.0; // ranking key
    };

    // S from a derivative or a difference quotient, NaN (with a warning) where M(p) = 0.
    double normalised(double dm, double p, double m0, const QString& metric, const QString& parameter,
        const QString& where, Diagnostics& notes)
    {
        const double s = dm * p / m0;
        if (m0 != 0.0 && std::isfinite(s))
            return s;
        notes.warning(where,
            QStringLiteral("the sensitivity of '%1' to '%2' is not defined (metric %3 at the nominal point)")
                .arg(metric, parameter)
                .arg(m0));
        return kNotANumber;
    }

    QString methodText(SensitivityMethod method)
    {
        switch (method) {
        case SensitivityMethod::Cvodes:
            return kCvodes;
        case SensitivityMethod::FiniteDifference:
            return kFiniteDifference;
        default:
            return QStringLiteral("auto");
        }
    }

    // The parameters to vary with their nominal values: the named ones, or every constant,
    // non-zero one of the table (the zero ones listed in `skipped`).
    Result<std::vector<Chosen>> chooseParameters(const params::ParameterTable& table,
        const SensitivitySettings& settings, const Subject& where, QJsonArray& skipped)
    {
        std::vector<Chosen> chosen;
        Diagnostics errors;
        if (settings.parameters.isEmpty()) {
            for (int i = 0; i < table.size(); ++i) {
                if (!expr::isConstant(table.resolvedExpression(i)))
                    continue; // a formula of other parameters: its inputs are varied instead
                if (table.value(i) == 0.0) {
                    skipped.append(table.parameter(i).name);
                    continue;
                }
                chosen.push_back(
                    { table.parameter(i).name, table.value(i) / table.scale(i), table.value(i), i });
            }
        } else {
            for (qsizetype j = 0; j < settings.parameters.size(); ++j) {
                const Subject location = where.at(QStringLiteral("analysis.parameters[%1]").arg(j));
                auto entry = lookupParameter(table, settings.parameters[j], location);
                if (!entry) {
                    errors.append(entry.errors());
                    continue;
                }
                if (entry->nominal == 0.0) {
                    errors.error(location,
                        QStringLiteral(
                            "parameter '%1' is 0; its normalised sensitivity d ln M / d ln p is not defined")
                            .arg(settings.parameters[j]));
                    continue;
                }
                const int index = table.indexOf(settings.parameters[j]);
                chosen.push_back({ settings.parameters[j], entry->nominal, table.value(index), index });
            }
        }
        if (errors.hasErrors())
            return errors;
        if (chosen.empty())
            return Result<std::vector<Chosen>>::failure(
                where, QStringLiteral("no parameter to vary (every independent parameter is 0)"));
        return chosen;
    }

    // The metrics to differentiate (name, unit) among the nominal run's, and the column that
    // ranks the table (-1: the largest |S|); errors name the settings that ask for others.
    struct ChosenMetrics {
        std::vector<std::pair<QString, QString>> metrics;
        int rankColumn = -1;
    };
    Result<ChosenMetrics> chooseMetrics(const PointResult& nominal, const SensitivitySettings& settings,
        const QString& childName, const Subject& where)
    {
        ChosenMetrics chosen;
        Diagnostics errors;
        auto& metrics = chosen.metrics;
        for (const auto& m : nominal.metrics)
            if (settings.metrics.isEmpty() || settings.metrics.contains(m.name))
                metrics.emplace_back(m.name, m.unit);
        for (qsizetype j = 0; j < settings.metrics.size(); ++j)
            if (std::none_of(metrics.begin(), metrics.end(),
                    [&](const auto& m) { return m.first == settings.metrics[j]; }))
                errors.error(where.at(QStringLiteral("analysis.metrics[%1]").arg(j)),
                    QStringLiteral("experiment '%1' has no metric '%2'").arg(childName, settings.metrics[j]));
        if (metrics.empty() && !errors.hasErrors())
            errors.error(
                where, QStringLiteral("experiment '%1' computes no metrics; give it some").arg(childName));
        for (std::size_t m = 0; m < metrics.size(); ++m)
            if (metrics[m].first == settings.rankBy)
                chosen.rankColumn = static_cast<int>(m);
        if (!settings.rankBy.isEmpty() && chosen.rankColumn < 0)
            errors.error(where.at(QStringLiteral("analysis.rankBy")),
                QStringLiteral("no metric '%1' among the sensitivities").arg(settings.rankBy));
        if (errors.hasErrors())
            return errors;
        return chosen;
    }

} // namespace

std::vector<kinds::SettingField> sensitivitySettings()
{
    using kinds::SettingType;
    return {
        childExperimentSetting(),
        { .key = "parameters",
            .type = SettingType::TextList,
            .help = "names of the parameters to vary",
            .defaultText = "every numeric, non-zero parameter" },
        { .key = "metrics",
            .type = SettingType::TextList,
            .help = "names of the metrics to differentiate",
            .defaultText = "all of the child's" },
        { .key = "method",
            .type = SettingType::Choice,
            .help = "cvodes: exact forward sensitivities; finite-difference: central differences; auto: "
                    "cvodes wherever it is defined",
            .defaultText = "auto",
            .choices = { "auto", "cvodes", "finite-difference" } },
        { .key = "check",
            .type = SettingType::Boolean,
            .help = "also run the finite differences and compare",
            .defaultText = "false" },
        { .key = "step",
            .type = SettingType::Number,
            .help = "relative step h of the finite differences",
            .defaultText = "1e-4",
            .minimum = 0.0,
            .maximum = 0.1 },
        { .key = "rankBy",
            .type = SettingType::Text,
            .help = "the metric whose |S| orders the table",
            .defaultText = "the largest |S| over the metrics" },
        threadsSetting(),
    };
}

Result<SensitivitySettings> readSensitivitySettings(const Experiment& experiment, Diagnostics& notes)
{
    const Subject where = Subject::experiment(experiment.name);
    Diagnostics errors, warnings;
    io::JsonReader reader(errors, &warnings);
    const QJsonObject& analysis = experiment.analysis;
    reader.checkKeys(analysis, kAnalysisKey, kinds::settingKeys(sensitivitySettings()));
    SensitivitySettings settings;
    reader.readString(
        analysis, kAnalysisKey, QStringLiteral("experiment"), io::Presence::Required, settings.experiment);
    if (reader.readNumber(
            analysis, kAnalysisKey, QStringLiteral("step"), io::Presence::Optional, settings.step)
        && !(settings.step > 0.0 && settings.step <= 0.1))
        reader.error(io::memberPath(kAnalysisKey, QStringLiteral("step")),
            QStringLiteral("expected a relative step above 0 and at most 0.1, found %1").arg(settings.step));
    reader.readString(
        analysis, kAnalysisKey, QStringLiteral("rankBy"), io::Presence::Optional, settings.rankBy);
    qint64 threads = 0;
    reader.readInteger(
        analysis, kAnalysisKey, QStringLiteral("threads"), io::Presence::Optional, 0, 4096, threads);
    QString method = QStringLiteral("auto");
    if (reader.readString(analysis, kAnalysisKey, QStringLiteral("method"), io::Presence::Optional, method)) {
        if (method == QLatin1String("auto"))
            settings.method = SensitivityMethod::Auto;
        else if (method == kCvodes)
            settings.method = SensitivityMethod::Cvodes;
        else if (method == kFiniteDifference)
            settings.method = SensitivityMethod::FiniteDifference;
        else
            reader.error(io::memberPath(kAnalysisKey, QStringLiteral("method")),
                QStringLiteral("expected \"auto\", \"cvodes\" or \"finite-difference\", found \"%1\"")
                    .arg(method));
    }
    if (const auto check
        = reader.lookup(analysis, kAnalysisKey, QStringLiteral("check"), io::Presence::Optional, {})) {
        if (check->isBool())
            settings.check = check->toBool();
        else
            reader.error(io::memberPath(kAnalysisKey, QStringLiteral("check")),
                QStringLiteral("expected true or false"));
    }
    if (auto names = readNames(reader, analysis, QStringLiteral("parameters")))
        settings.parameters = *names;
    if (auto names = readNames(reader, analysis, QStringLiteral("metrics")))
        settings.metrics = *names;
    notes.append(located(where, warnings));
    if (errors.hasErrors())
        return Result<SensitivitySettings>(located(where, errors));
    return settings;
}

// NOLINTNEXTLINE(readability-function-size): too long, to be split into named steps
Result<ExperimentResult> runSensitivity(const Project& project, const Experiment& experiment,
    const QMap<QString, QString>& overrides, const std::atomic<bool>* cancel, const QString& sourceDirectory,
    LiveResult* live)
{
    const Subject where = Subject::experiment(experiment.name);
    Diagnostics notes;
    auto settings = readSensitivitySettings(experiment, notes);
    if (!settings)
        return Result<ExperimentResult>(settings.errors());
    auto child = findChild(
        project, experiment, settings->experiment, where.at(QStringLiteral("analysis.experiment")));
    if (!child)
        return Result<ExperimentResult>(child.errors());
    const QMap<QString, QString> base = parentOverrides(experiment, overrides);
    auto model = CompiledModel::build(
        project, parentOverrides(*child.value(), base), child.value()->model, sourceDirectory);
    if (!model)
        return Result<ExperimentResult>(located(where, model.errors()));

    QJsonArray skipped;
    auto chosenParameters = chooseParameters(model->system.parameters, *settings, where, skipped);
    if (!chosenParameters)
        return Result<ExperimentResult>(chosenParameters.errors());
    const std::vector<Chosen> chosen = std::move(chosenParameters.value());
    Diagnostics errors;

    ChildRuns runs;
    runs.project = &project;
    runs.child = child.value();
    QString threadNote;
    runs.threads = workerCount(experiment.analysis, &threadNote);
    if (!threadNote.isEmpty())
        notes.warning(where, threadNote);
    runs.cancel = cancel;
    runs.sourceDirectory = sourceDirectory;

    // The nominal run first: its metrics say what there is to differentiate.
    runs.overrides = { base };
    auto nominalRun = runChildPoints(runs, where.text(), [](int) { return QStringLiteral("nominal run"); });
    if (!nominalRun)
        return Result<ExperimentResult>(nominalRun.errors());
    std::vector<PointResult> points = std::move(nominalRun.value());
    const PointResult& nominal = points.front();

    auto chosenMetrics = chooseMetrics(nominal, *settings, child.value()->name, where);
    if (!chosenMetrics)
        return Result<ExperimentResult>(chosenMetrics.errors());
    const std::vector<std::pair<QString, QString>> metrics = std::move(chosenMetrics->metrics);
    const int rankColumn = chosenMetrics->rankColumn;

    const std::size_t metricCount = metrics.size(), parameterCount = chosen.size();
    std::vector<std::vector<double>> exactS(metricCount, std::vector<double>(parameterCount, kNotANumber));
    std::vector<std::vector<bool>> isExact(metricCount, std::vector<bool>(parameterCount, false));
    std::vector<std::vector<QString>> reasons(metricCount, std::vector<QString>(parameterCount));
    std::vector<double> m0(metricCount);
    for (std::size_t m = 0; m < metricCount; ++m)
        m0[m] = metricValue(nominal, metrics[m].first);
    const Subject methodLocation = where.at(QStringLiteral("analysis.method"));
    const bool strict = settings->method == SensitivityMethod::Cvodes;
    QJsonObject cvodesDetails;
    long extraSteps = 0, extraRhs = 0;

    if (settings->method != SensitivityMethod::FiniteDifference) {
        std::vector<int> indices;
        std::vector<QString> names;
        for (const auto& c : chosen)
            indices.push_back(c.index);
        for (const auto& m : metrics)
            names.push_back(m.first);
        ExactPlan plan = planExact(model.value(), *child.value(), indices, names);
        if (!plan.stateSwitch.isEmpty() && plan.obstacle.isEmpty()) {
            const QString message
                = QStringLiteral("the equations of element '%1' switch on a model variable; the sensitivity "
                                 "equations do not see the jumps at state-dependent switching times")
                      .arg(plan.stateSwitch);
            if (strict)
                notes.warning(methodLocation, message + QStringLiteral(" (compare with \"check\": true)"));
            else
                plan.obstacle = message;
        }
        bool anyExact = false;
        for (std::size_t m = 0; m < metricCount; ++m)
            for (std::size_t j = 0; j < parameterCount; ++j) {
                if (plan.exact(m, j)) {
                    anyExact = true;
                    continue;
                }
                reasons[m][j] = !plan.obstacle.isEmpty() ? plan.obstacle
                    : !plan.metricObstacle[m].isEmpty()
                    ? QStringLiteral("metric '%1': %2").arg(metrics[m].first, plan.metricObstacle[m])
                    : QStringLiteral("parameter '%1': %2").arg(chosen[j].name, plan.parameterObstacle[j]);
                if (strict)
                    errors.error(methodLocation,
                        QStringLiteral("CVODES cannot give the sensitivity of '%1' to '%2': %3")
                            .arg(metrics[m].first, chosen[j].name, reasons[m][j]));
            }
        if (errors.hasErrors())
            return Result<ExperimentResult>(errors);
        if (anyExact) {
            auto exact = runExact(model.value(), *child.value(), plan, cancel, where.text());
            if (!exact && (strict || (cancel && cancel->load())))
                return Result<ExperimentResult>(exact.errors());
            if (!exact) {
                notes.warning(methodLocation,
                    QStringLiteral("CVODES with sensitivities failed, so finite differences were used: %1")
                        .arg(exact.errors().items().front().message));
                for (auto& row : reasons)
                    for (auto& reason : row)
                        if (reason.isEmpty())
                            reason = QStringLiteral("CVODES with sensitivities failed");
            } else {
                for (std::size_t m = 0; m < metricCount; ++m)
                    for (std::size_t j = 0; j < parameterCount; ++j) {
                        const auto& d = exact->derivatives[m][j];
                        if (!plan.exact(m, j))
                            continue;
                        if (!d) {
                            reasons[m][j] = QStringLiteral("metric '%1': %2")
                                                .arg(metrics[m].first, exact->reasons[m][j]);
                            if (strict)
                                errors.error(methodLocation,
                                    QStringLiteral("CVODES cannot give the sensitivity of '%1' to '%2': %3")
                                        .arg(metrics[m].first, chosen[j].name, reasons[m][j]));
                            continue;
                        }
                        isExact[m][j] = true;
                        exactS[m][j] = normalised(*d, chosen[j].nominalSi, m0[m], metrics[m].first,
                            chosen[j].name, where.text(), notes);
                    }
                if (errors.hasErrors())
                    return Result<ExperimentResult>(errors);
                const auto& st = exact->statistics;
                cvodesDetails = QJsonObject { { QStringLiteral("solver"), st.method },
                    { QStringLiteral("linearSolver"), st.linearSolver },
                    { QStringLiteral("steps"), static_cast<double>(st.steps) },
                    { QStringLiteral("rhsEvaluations"), static_cast<double>(st.rhsEvaluations) },
                    { QStringLiteral("sensitivityRhsEvaluations"),
                        static_cast<double>(exact->sensitivityRhsEvaluations) } };
                extraSteps = st.steps;
                extraRhs = st.rhsEvaluations;
            }
        }
    }

    // Finite differences where CVODES gave nothing, or everywhere to check it: runs 2k and
    // 2k+1 of the batch move parameter differenced[k] up and down.
    const double h = settings->step;
    std::vector<std::size_t> differenced;
    for (std::size_t j = 0; j < parameterCount; ++j) {
        bool need = settings->check || settings->method == SensitivityMethod::FiniteDifference;
        for (std::size_t m = 0; m < metricCount && !need; ++m)
            need = !isExact[m][j];
        if (need)
            differenced.push_back(j);
    }
    // The finite differences of the pairs finished among `moved` (runs 2k and 2k+1 move
    // parameter differenced[k]); undefined ones are reported into `into`.
    const auto differences = [&](const std::vector<int>& indices, const std::vector<PointResult>& moved,
                                 Diagnostics& into) {
        std::vector<std::vector<double>> fd(metricCount, std::vector<double>(parameterCount, kNotANumber));
        std::map<int, const PointResult*> byIndex;
        for (std::size_t i = 0; i < indices.size() && i < moved.size(); ++i)
            byIndex[indices[i]] = &moved[i];
        for (std::size_t k = 0; k < differenced.size(); ++k) {
            const auto up = byIndex.find(static_cast<int>(2 * k));
            const auto down = byIndex.find(static_cast<int>(2 * k + 1));
            if (up == byIndex.end() || down == byIndex.end())
                continue;
            const std::size_t j = differenced[k];
            for (std::size_t m = 0; m < metricCount; ++m) {
                const double a = metricValue(*up->second, metrics[m].first);
                const double b = metricValue(*down->second, metrics[m].first);
                Diagnostics quiet; // an undefined S is reported once, for the value that is used
                fd[m][j] = normalised((a - b) / (2.0 * h * chosen[j].nominalSi), chosen[j].nominalSi, m0[m],
                    metrics[m].first, chosen[j].name, where.text(), isExact[m][j] ? quiet : into);
            }
        }
        return fd;
    };
    // The ranked table from the sensitivities known (a live view: the pairs finished so far).
    const auto assemble = [&](const std::vector<std::vector<double>>& fdS,
                              const std::vector<PointResult>& allPoints, Diagnostics notes) {
        std::vector<Row> rows;
        for (std::size_t j = 0; j < parameterCount; ++j) {
            Row row { chosen[j].name, chosen[j].nominalSi, {}, {}, {}, -1.0 };
            for (std::size_t m = 0; m < metricCount; ++m) {
                row.s.push_back(isExact[m][j] ? exactS[m][j] : fdS[m][j]);
                row.fd.push_back(fdS[m][j]);
                row.exact.push_back(isExact[m][j]);
            }
            for (std::size_t m = 0; m < row.s.size(); ++m)
                if ((rankColumn < 0 || static_cast<int>(m) == rankColumn) && std::isfinite(row.s[m]))
                    row.key = std::max(row.key, std::abs(row.s[m]));
            rows.push_back(std::move(row));
        }
        auto byKey = [](const Row& a, const Row& b) {
            return a.key != b.key ? a.key > b.key : a.parameter < b.parameter;
        };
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
        if (settings->check)
            for (const auto& m : metrics)
                result.columns.push_back({ QStringLiteral("fd_") + m.first, QString(), 1.0, {} });
        for (const auto& m : metrics)
            result.textColumns.emplace_back(QStringLiteral("method_") + m.first, QStringList());
        for (std::size_t r = 0; r < rows.size(); ++r) {
            result.labels << rows[r].parameter;
            result.independent.push_back(static_cast<double>(r + 1));
            result.columns[0].values.push_back(rows[r].nominalSi);
            for (std::size_t m = 0; m < metricCount; ++m) {
                result.columns[m + 1].values.push_back(rows[r].s[m]);
                if (settings->check)
                    result.columns[m + 1 + metricCount].values.push_back(rows[r].fd[m]);
                result.textColumns[m].second << (rows[r].exact[m] ? kCvodes : kFiniteDifference);
                result.metrics.set(
                    { .name = QStringLiteral("S.%1.%2").arg(metrics[m].first, rows[r].parameter),
                        .value = rows[r].s[m],
                        .unit = QStringLiteral("1") });
            }
        }

        QJsonObject rankings, nominalJson, methods, checkJson;
        QJsonArray fallbacks;
        double maxRelDiff = -1.0;
        int exactCount = 0;
        for (std::size_t m = 0; m < metricCount; ++m) {
            const QString& name = metrics[m].first;
            std::vector<const Row*> order;
            for (const auto& row : rows)
                order.push_back(&row);
            auto key = [m](const Row* r) { return std::isfinite(r->s[m]) ? std::abs(r->s[m]) : -1.0; };
            std::stable_sort(order.begin(), order.end(), [&](const Row* a, const Row* b) {
                return key(a) != key(b) ? key(a) > key(b) : a->parameter < b->parameter;
            });
            QJsonArray list;
            for (const Row* r : order)
                list.append(QJsonObject { { QStringLiteral("parameter"), r->parameter },
                    { QStringLiteral("sensitivity"), jsonNumber(r->s[m]) } });
            rankings.insert(name, list);
            nominalJson.insert(name,
                QJsonObject { { QStringLiteral("value"), jsonNumber(m0[m]) },
                    { QStringLiteral("unit"), metrics[m].second } });
            const auto exactHere = static_cast<int>(std::count(isExact[m].begin(), isExact[m].end(), true));
            exactCount += exactHere;
            methods.insert(name,
                exactHere == static_cast<int>(parameterCount) ? kCvodes
                    : exactHere == 0                          ? kFiniteDifference
                                                              : QStringLiteral("mixed"));
            for (std::size_t j = 0; j < parameterCount; ++j)
                if (!isExact[m][j] && settings->method != SensitivityMethod::FiniteDifference)
                    fallbacks.append(QJsonObject { { QStringLiteral("metric"), name },
                        { QStringLiteral("parameter"), chosen[j].name },
                        { QStringLiteral("reason"), reasons[m][j] } });
            if (!settings->check)
                continue;
            // The chart's scale: a sensitivity 1e-9 next to one of 1 needs no relative accuracy.
            double scale = 0.0, diff = 0.0;
            QJsonObject fd;
            for (std::size_t j = 0; j < parameterCount; ++j) {
                fd.insert(chosen[j].name, jsonNumber(fdS[m][j]));
                if (!isExact[m][j] || !std::isfinite(exactS[m][j]) || !std::isfinite(fdS[m][j]))
                    continue;
                scale = std::max({ scale, std::abs(exactS[m][j]), std::abs(fdS[m][j]) });
                diff = std::max(diff, std::abs(exactS[m][j] - fdS[m][j]));
            }
            const double relative
                = scale > 0.0 ? diff / scale : (diff == 0.0 && exactHere > 0 ? 0.0 : kNotANumber);
            if (std::isfinite(relative))
                maxRelDiff = std::max(maxRelDiff, relative);
            checkJson.insert(name,
                QJsonObject { { QStringLiteral("maxRelDiff"), jsonNumber(relative) },
                    { QStringLiteral("finiteDifference"), fd } });
        }
        if (settings->check) {
            const double value = maxRelDiff >= 0.0 ? maxRelDiff : kNotANumber;
            if (!(maxRelDiff >= 0.0))
                notes.warning(where, QStringLiteral("check: no sensitivity was computed by both methods"));
            result.metrics.set({ .name = QStringLiteral("check.max_rel_diff"),
                .value = value,
                .unit = QStringLiteral("1") });
        }
        const int total = static_cast<int>(metricCount * parameterCount);
        result.details = QJsonObject { { QStringLiteral("child"), child.value()->name },
            { QStringLiteral("requestedMethod"), methodText(settings->method) },
            { QStringLiteral("method"),
                exactCount == total   ? kCvodes
                    : exactCount == 0 ? kFiniteDifference
                                      : QStringLiteral("mixed") },
            { QStringLiteral("methods"), methods }, { QStringLiteral("nominal"), nominalJson },
            { QStringLiteral("rankings"), rankings }, { QStringLiteral("skipped"), skipped } };
        if (!differenced.empty())
            result.details.insert(QStringLiteral("step"), h);
        if (!fallbacks.isEmpty())
            result.details.insert(QStringLiteral("fallbacks"), fallbacks);
        if (!cvodesDetails.isEmpty())
            result.details.insert(QStringLiteral("cvodes"), cvodesDetails);
        if (settings->check)
            result.details.insert(QStringLiteral("check"), checkJson);
        result.statistics = sumStatistics(allPoints);
        result.statistics.steps += extraSteps;
        result.statistics.rhsEvaluations += extraRhs;
        result.notes = notes;
        result.notes.append(collectNotes(allPoints));
        return result;
    };

    std::vector<std::vector<double>> fdS(metricCount, std::vector<double>(parameterCount, kNotANumber));
    if (!differenced.empty()) {
        runs.overrides.clear();
        for (std::size_t j : differenced)
            for (double sign : { 1.0, -1.0 }) {
                QMap<QString, QString> o = base;
                o.insert(chosen[j].name, exactText(chosen[j].nominal * (1.0 + sign * h)));
                runs.overrides.push_back(o);
            }
        const auto partial = [&](const std::vector<int>& indices, const std::vector<PointResult>& moved) {
            Diagnostics partialNotes = notes;
            const auto fd = differences(indices, moved, partialNotes);
            std::vector<PointResult> all = points;
            all.insert(all.end(), moved.begin(), moved.end());
            return assemble(fd, all, partialNotes);
        };
        LivePoints<PointResult> feed(live, partial({}, {}), static_cast<int>(runs.overrides.size()), partial);
        runs.onPoint = feed.sink();
        auto moved = runChildPoints(runs, where.text(), [&](int i) {
            const auto& c = chosen[differenced[static_cast<std::size_t>(i / 2)]];
            return QStringLiteral("%1 * (1 %2 %3)")
                .arg(c.name, i % 2 ? QStringLiteral("-") : QStringLiteral("+"))
                .arg(h);
        });
        feed.flush();
        if (!moved)
            return Result<ExperimentResult>(moved.errors());
        std::vector<int> all(moved->size());
        for (std::size_t i = 0; i < all.size(); ++i)
            all[i] = static_cast<int>(i);
        fdS = differences(all, moved.value(), notes);
        points.insert(points.end(), moved.value().begin(), moved.value().end());
    }
    return assemble(fdS, points, notes);
}

} // namespace paynter::analysis
