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
        const Subject& where, Diagnostics& notes)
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
        case SensitivityMethod::Auto:
            return QStringLiteral("auto");
        }
        return {};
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

namespace {

    using SensitivityMatrix = std::vector<std::vector<double>>; // [metric][parameter]

    // What a sensitivity study has decided: the parameters and metrics, the metrics' nominal
    // values, the exact sensitivities CVODES gave (and why not where it gave none), and the
    // parameters to difference.
    struct SensitivityStudy {
        const Experiment& experiment;
        const SensitivitySettings& settings;
        const Experiment& child;
        const Subject& where;
        std::vector<Chosen> chosen {};
        std::vector<std::pair<QString, QString>> metrics {}; // name, unit
        int rankColumn = -1;
        QJsonArray skipped {}; // zero parameters left out
        std::vector<double> m0 {}; // per metric: its nominal value
        SensitivityMatrix exactS {};
        std::vector<std::vector<bool>> isExact {};
        std::vector<std::vector<QString>> reasons {}; // why not exact
        QJsonObject cvodesDetails {};
        long extraSteps = 0, extraRhs = 0; // of the CVODES run
        std::vector<std::size_t> differenced {}; // parameters with finite differences
        double h = 0.0; // their relative step

        std::size_t metricCount() const { return metrics.size(); }
        std::size_t parameterCount() const { return chosen.size(); }
    };

    // Which sensitivities CVODES can give, with the reasons for the others (errors for them
    // when the method is "cvodes").
    ExactPlan planExactSensitivities(
        SensitivityStudy& study, const CompiledModel& model, Diagnostics& notes, Diagnostics& errors)
    {
        const Subject methodLocation = study.where.at(QStringLiteral("analysis.method"));
        const bool strict = study.settings.method == SensitivityMethod::Cvodes;
        std::vector<int> indices;
        std::vector<QString> names;
        for (const auto& c : study.chosen)
            indices.push_back(c.index);
        for (const auto& m : study.metrics)
            names.push_back(m.first);
        ExactPlan plan = planExact(model, study.child, indices, names);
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
        for (std::size_t m = 0; m < study.metricCount(); ++m)
            for (std::size_t j = 0; j < study.parameterCount(); ++j) {
                if (plan.exact(m, j))
                    continue;
                study.reasons[m][j] = !plan.obstacle.isEmpty() ? plan.obstacle
                    : !plan.metricObstacle[m].isEmpty()
                    ? QStringLiteral("metric '%1': %2").arg(study.metrics[m].first, plan.metricObstacle[m])
                    : QStringLiteral("parameter '%1': %2")
                          .arg(study.chosen[j].name, plan.parameterObstacle[j]);
                if (strict)
                    errors.error(methodLocation,
                        QStringLiteral("CVODES cannot give the sensitivity of '%1' to '%2': %3")
                            .arg(study.metrics[m].first, study.chosen[j].name, study.reasons[m][j]));
            }
        return plan;
    }

    bool anyExactSensitivity(const SensitivityStudy& study, const ExactPlan& plan)
    {
        for (std::size_t m = 0; m < study.metricCount(); ++m)
            for (std::size_t j = 0; j < study.parameterCount(); ++j)
                if (plan.exact(m, j))
                    return true;
        return false;
    }

    // The normalised sensitivities of a CVODES run, and its statistics for the details.
    void takeExactSensitivities(SensitivityStudy& study, const ExactPlan& plan,
        const ExactSensitivities& exact, Diagnostics& notes, Diagnostics& errors)
    {
        const Subject methodLocation = study.where.at(QStringLiteral("analysis.method"));
        const bool strict = study.settings.method == SensitivityMethod::Cvodes;
        for (std::size_t m = 0; m < study.metricCount(); ++m)
            for (std::size_t j = 0; j < study.parameterCount(); ++j) {
                const auto& d = exact.derivatives[m][j];
                if (!plan.exact(m, j))
                    continue;
                if (!d) {
                    study.reasons[m][j]
                        = QStringLiteral("metric '%1': %2").arg(study.metrics[m].first, exact.reasons[m][j]);
                    if (strict)
                        errors.error(methodLocation,
                            QStringLiteral("CVODES cannot give the sensitivity of '%1' to '%2': %3")
                                .arg(study.metrics[m].first, study.chosen[j].name, study.reasons[m][j]));
                    continue;
                }
                study.isExact[m][j] = true;
                study.exactS[m][j] = normalised(*d, study.chosen[j].nominalSi, study.m0[m],
                    study.metrics[m].first, study.chosen[j].name, study.where, notes);
            }
        if (errors.hasErrors())
            return;
        const auto& st = exact.statistics;
        study.cvodesDetails = QJsonObject { { QStringLiteral("solver"), st.method },
            { QStringLiteral("linearSolver"), st.linearSolver },
            { QStringLiteral("steps"), static_cast<double>(st.steps) },
            { QStringLiteral("rhsEvaluations"), static_cast<double>(st.rhsEvaluations) },
            { QStringLiteral("sensitivityRhsEvaluations"),
                static_cast<double>(exact.sensitivityRhsEvaluations) } };
        study.extraSteps = st.steps;
        study.extraRhs = st.rhsEvaluations;
    }

    // The sensitivities CVODES gives (unless the method is "finite-difference"); errors where
    // the method "cvodes" cannot give one, or the run failed for a stop or with that method.
    Diagnostics exactSensitivities(
        SensitivityStudy& study, CompiledModel& model, const std::atomic<bool>* cancel, Diagnostics& notes)
    {
        Diagnostics errors;
        if (study.settings.method == SensitivityMethod::FiniteDifference)
            return errors;
        const ExactPlan plan = planExactSensitivities(study, model, notes, errors);
        if (errors.hasErrors() || !anyExactSensitivity(study, plan))
            return errors;
        const bool strict = study.settings.method == SensitivityMethod::Cvodes;
        auto exact = runExact(model, study.child, plan, cancel, study.where);
        if (!exact && (strict || (cancel && cancel->load())))
            return exact.errors();
        if (!exact) {
            notes.warning(study.where.at(QStringLiteral("analysis.method")),
                QStringLiteral("CVODES with sensitivities failed, so finite differences were used: %1")
                    .arg(exact.errors().items().front().message));
            for (auto& row : study.reasons)
                for (auto& reason : row)
                    if (reason.isEmpty())
                        reason = QStringLiteral("CVODES with sensitivities failed");
            return errors;
        }
        takeExactSensitivities(study, plan, exact.value(), notes, errors);
        return errors;
    }

    // The parameters to difference: those of a sensitivity CVODES did not give, or all of them
    // (to check it, or by the method "finite-difference").
    std::vector<std::size_t> parametersToDifference(const SensitivityStudy& study)
    {
        std::vector<std::size_t> differenced;
        for (std::size_t j = 0; j < study.parameterCount(); ++j) {
            bool need = study.settings.check || study.settings.method == SensitivityMethod::FiniteDifference;
            for (std::size_t m = 0; m < study.metricCount() && !need; ++m)
                need = !study.isExact[m][j];
            if (need)
                differenced.push_back(j);
        }
        return differenced;
    }

    // The finite differences of the pairs finished among `moved` (runs 2k and 2k+1 move
    // parameter differenced[k]); undefined ones are reported into `into`.
    SensitivityMatrix finiteDifferences(const SensitivityStudy& study, const std::vector<int>& indices,
        const std::vector<PointResult>& moved, Diagnostics& into)
    {
        SensitivityMatrix fd(study.metricCount(), std::vector<double>(study.parameterCount(), kNotANumber));
        std::map<int, const PointResult*> byIndex;
        for (std::size_t i = 0; i < indices.size() && i < moved.size(); ++i)
            byIndex[indices[i]] = &moved[i];
        for (std::size_t k = 0; k < study.differenced.size(); ++k) {
            const auto up = byIndex.find(static_cast<int>(2 * k));
            const auto down = byIndex.find(static_cast<int>(2 * k + 1));
            if (up == byIndex.end() || down == byIndex.end())
                continue;
            const std::size_t j = study.differenced[k];
            const Chosen& p = study.chosen[j];
            for (std::size_t m = 0; m < study.metricCount(); ++m) {
                const double a = metricValue(*up->second, study.metrics[m].first);
                const double b = metricValue(*down->second, study.metrics[m].first);
                Diagnostics quiet; // an undefined S is reported once, for the value that is used
                fd[m][j] = normalised((a - b) / (2.0 * study.h * p.nominalSi), p.nominalSi, study.m0[m],
                    study.metrics[m].first, p.name, study.where, study.isExact[m][j] ? quiet : into);
            }
        }
        return fd;
    }

    // One row per parameter, its sensitivities (exact where known, else the differences),
    // ranked by the largest |S| (of the rankBy metric when given), ties by name.
    std::vector<Row> rankedSensitivityRows(const SensitivityStudy& study, const SensitivityMatrix& fdS)
    {
        std::vector<Row> rows;
        for (std::size_t j = 0; j < study.parameterCount(); ++j) {
            Row row { study.chosen[j].name, study.chosen[j].nominalSi, {}, {}, {}, -1.0 };
            for (std::size_t m = 0; m < study.metricCount(); ++m) {
                row.s.push_back(study.isExact[m][j] ? study.exactS[m][j] : fdS[m][j]);
                row.fd.push_back(fdS[m][j]);
                row.exact.push_back(study.isExact[m][j]);
            }
            for (std::size_t m = 0; m < row.s.size(); ++m)
                if ((study.rankColumn < 0 || static_cast<int>(m) == study.rankColumn)
                    && std::isfinite(row.s[m]))
                    row.key = std::max(row.key, std::abs(row.s[m]));
            rows.push_back(std::move(row));
        }
        auto byKey = [](const Row& a, const Row& b) {
            return a.key != b.key ? a.key > b.key : a.parameter < b.parameter;
        };
        std::sort(rows.begin(), rows.end(), byKey);
        return rows;
    }

    // The ranked table: nominal values, S per metric (and the differences when checking), the
    // method of each; a metric S.<metric>.<parameter> per sensitivity.
    void fillSensitivityTable(
        const SensitivityStudy& study, const std::vector<Row>& rows, ExperimentResult& result)
    {
        const std::size_t metricCount = study.metricCount();
        const bool check = study.settings.check;
        result.labelName = QStringLiteral("parameter");
        result.independentName = QStringLiteral("rank");
        result.independentUnit = QString();
        result.columns.push_back({ QStringLiteral("nominal"), QString(), 1.0, {} });
        for (const auto& m : study.metrics)
            result.columns.push_back({ QStringLiteral("S_") + m.first, QString(), 1.0, {} });
        if (check)
            for (const auto& m : study.metrics)
                result.columns.push_back({ QStringLiteral("fd_") + m.first, QString(), 1.0, {} });
        for (const auto& m : study.metrics)
            result.textColumns.emplace_back(QStringLiteral("method_") + m.first, QStringList());
        for (std::size_t r = 0; r < rows.size(); ++r) {
            result.labels << rows[r].parameter;
            result.independent.push_back(static_cast<double>(r + 1));
            result.columns[0].values.push_back(rows[r].nominalSi);
            for (std::size_t m = 0; m < metricCount; ++m) {
                result.columns[m + 1].values.push_back(rows[r].s[m]);
                if (check)
                    result.columns[m + 1 + metricCount].values.push_back(rows[r].fd[m]);
                result.textColumns[m].second << (rows[r].exact[m] ? kCvodes : kFiniteDifference);
                result.metrics.set(
                    { .name = QStringLiteral("S.%1.%2").arg(study.metrics[m].first, rows[r].parameter),
                        .value = rows[r].s[m],
                        .unit = QStringLiteral("1") });
            }
        }
    }

    // The details: rankings, nominal values and methods per metric, the fallbacks from CVODES,
    // the comparison of both methods when checking (and its metric check.max_rel_diff).
    void describeSensitivities(const SensitivityStudy& study, const std::vector<Row>& rows,
        const SensitivityMatrix& fdS, ExperimentResult& result, Diagnostics& notes)
    {
        const std::size_t metricCount = study.metricCount(), parameterCount = study.parameterCount();
        const SensitivitySettings& settings = study.settings;
        QJsonObject rankings, nominalJson, methods, checkJson;
        QJsonArray fallbacks;
        double maxRelDiff = -1.0;
        int exactCount = 0;
        for (std::size_t m = 0; m < metricCount; ++m) {
            const QString& name = study.metrics[m].first;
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
                QJsonObject { { QStringLiteral("value"), jsonNumber(study.m0[m]) },
                    { QStringLiteral("unit"), study.metrics[m].second } });
            const auto& isExact = study.isExact[m];
            const auto exactHere = static_cast<int>(std::count(isExact.begin(), isExact.end(), true));
            exactCount += exactHere;
            methods.insert(name,
                exactHere == static_cast<int>(parameterCount) ? kCvodes
                    : exactHere == 0                          ? kFiniteDifference
                                                              : QStringLiteral("mixed"));
            for (std::size_t j = 0; j < parameterCount; ++j)
                if (!isExact[j] && settings.method != SensitivityMethod::FiniteDifference)
                    fallbacks.append(QJsonObject { { QStringLiteral("metric"), name },
                        { QStringLiteral("parameter"), study.chosen[j].name },
                        { QStringLiteral("reason"), study.reasons[m][j] } });
            if (!settings.check)
                continue;
            // The chart's scale: a sensitivity 1e-9 next to one of 1 needs no relative accuracy.
            double scale = 0.0, diff = 0.0;
            QJsonObject fd;
            for (std::size_t j = 0; j < parameterCount; ++j) {
                fd.insert(study.chosen[j].name, jsonNumber(fdS[m][j]));
                if (!isExact[j] || !std::isfinite(study.exactS[m][j]) || !std::isfinite(fdS[m][j]))
                    continue;
                scale = std::max({ scale, std::abs(study.exactS[m][j]), std::abs(fdS[m][j]) });
                diff = std::max(diff, std::abs(study.exactS[m][j] - fdS[m][j]));
            }
            const double relative
                = scale > 0.0 ? diff / scale : (diff == 0.0 && exactHere > 0 ? 0.0 : kNotANumber);
            if (std::isfinite(relative))
                maxRelDiff = std::max(maxRelDiff, relative);
            checkJson.insert(name,
                QJsonObject { { QStringLiteral("maxRelDiff"), jsonNumber(relative) },
                    { QStringLiteral("finiteDifference"), fd } });
        }
        if (settings.check) {
            const double value = maxRelDiff >= 0.0 ? maxRelDiff : kNotANumber;
            if (!(maxRelDiff >= 0.0))
                notes.warning(
                    study.where, QStringLiteral("check: no sensitivity was computed by both methods"));
            result.metrics.set({ .name = QStringLiteral("check.max_rel_diff"),
                .value = value,
                .unit = QStringLiteral("1") });
        }
        const int total = static_cast<int>(metricCount * parameterCount);
        result.details = QJsonObject { { QStringLiteral("child"), study.child.name },
            { QStringLiteral("requestedMethod"), methodText(settings.method) },
            { QStringLiteral("method"),
                exactCount == total   ? kCvodes
                    : exactCount == 0 ? kFiniteDifference
                                      : QStringLiteral("mixed") },
            { QStringLiteral("methods"), methods }, { QStringLiteral("nominal"), nominalJson },
            { QStringLiteral("rankings"), rankings }, { QStringLiteral("skipped"), study.skipped } };
        if (!study.differenced.empty())
            result.details.insert(QStringLiteral("step"), study.h);
        if (!fallbacks.isEmpty())
            result.details.insert(QStringLiteral("fallbacks"), fallbacks);
        if (!study.cvodesDetails.isEmpty())
            result.details.insert(QStringLiteral("cvodes"), study.cvodesDetails);
        if (settings.check)
            result.details.insert(QStringLiteral("check"), checkJson);
    }

    // The ranked table from the sensitivities known (a live view: the pairs finished so far).
    ExperimentResult assembleSensitivities(const SensitivityStudy& study, const SensitivityMatrix& fdS,
        const std::vector<PointResult>& allPoints, Diagnostics notes)
    {
        const std::vector<Row> rows = rankedSensitivityRows(study, fdS);
        ExperimentResult result;
        result.experiment = study.experiment.name;
        result.kind = study.experiment.kind;
        fillSensitivityTable(study, rows, result);
        describeSensitivities(study, rows, fdS, result, notes);
        result.statistics = sumStatistics(allPoints);
        result.statistics.steps += study.extraSteps;
        result.statistics.rhsEvaluations += study.extraRhs;
        result.notes = notes;
        result.notes.append(collectNotes(allPoints));
        return result;
    }

    // Runs 2k and 2k+1 move parameter differenced[k] up and down (feeding the live view); their
    // differences; the runs are appended to `points`.
    Result<SensitivityMatrix> runFiniteDifferences(const SensitivityStudy& study, ChildRuns& runs,
        const QMap<QString, QString>& base, std::vector<PointResult>& points, LiveResult* live,
        Diagnostics& notes)
    {
        runs.overrides.clear();
        for (std::size_t j : study.differenced)
            for (double sign : { 1.0, -1.0 }) {
                QMap<QString, QString> o = base;
                o.insert(study.chosen[j].name, exactText(study.chosen[j].nominal * (1.0 + sign * study.h)));
                runs.overrides.push_back(o);
            }
        const auto partial = [&](const std::vector<int>& indices, const std::vector<PointResult>& moved) {
            Diagnostics partialNotes = notes;
            const auto fd = finiteDifferences(study, indices, moved, partialNotes);
            std::vector<PointResult> all = points;
            all.insert(all.end(), moved.begin(), moved.end());
            return assembleSensitivities(study, fd, all, partialNotes);
        };
        LivePoints<PointResult> feed(live, partial({}, {}), static_cast<int>(runs.overrides.size()), partial);
        runs.onPoint = feed.sink();
        auto moved = runChildPoints(runs, study.where, [&](int i) {
            const auto& c = study.chosen[study.differenced[static_cast<std::size_t>(i / 2)]];
            return QStringLiteral("%1 * (1 %2 %3)")
                .arg(c.name, i % 2 ? QStringLiteral("-") : QStringLiteral("+"))
                .arg(study.h);
        });
        feed.flush();
        if (!moved)
            return Result<SensitivityMatrix>(moved.errors());
        std::vector<int> all(moved->size());
        for (std::size_t i = 0; i < all.size(); ++i)
            all[i] = static_cast<int>(i);
        SensitivityMatrix fdS = finiteDifferences(study, all, moved.value(), notes);
        points.insert(points.end(), moved.value().begin(), moved.value().end());
        return fdS;
    }

} // namespace

Result<ExperimentResult> runSensitivity(const Project& project, const Experiment& experiment,
    const QMap<QString, QString>& overrides, const std::atomic<bool>* cancel, const QString& sourceDirectory,
    LiveResult* live, WorkerPool* pool)
{
    const Subject where = Subject::experiment(experiment.name);
    Diagnostics notes;
    auto settings = readSensitivitySettings(experiment, notes);
    if (!settings)
        return Result<ExperimentResult>(settings.errors());
    auto child = studyChild(
        project, experiment, settings->experiment, overrides, cancel, sourceDirectory, pool, notes);
    if (!child)
        return Result<ExperimentResult>(child.errors());
    const QMap<QString, QString>& base = child->base;
    auto model = CompiledModel::build(
        project, parentOverrides(*child->child, base), child->child->model, sourceDirectory);
    if (!model)
        return Result<ExperimentResult>(located(where, model.errors()));

    SensitivityStudy study {
        .experiment = experiment, .settings = settings.value(), .child = *child->child, .where = where
    };
    auto chosenParameters = chooseParameters(model->system.parameters, *settings, where, study.skipped);
    if (!chosenParameters)
        return Result<ExperimentResult>(chosenParameters.errors());
    study.chosen = std::move(chosenParameters.value());

    ChildRuns& runs = child->runs;

    // The nominal run first: its metrics say what there is to differentiate.
    runs.overrides = { base };
    auto nominalRun = runChildPoints(runs, where, [](int) { return QStringLiteral("nominal run"); });
    if (!nominalRun)
        return Result<ExperimentResult>(nominalRun.errors());
    std::vector<PointResult> points = std::move(nominalRun.value());
    const PointResult& nominal = points.front();

    auto chosenMetrics = chooseMetrics(nominal, *settings, child->child->name, where);
    if (!chosenMetrics)
        return Result<ExperimentResult>(chosenMetrics.errors());
    study.metrics = std::move(chosenMetrics->metrics);
    study.rankColumn = chosenMetrics->rankColumn;

    const std::size_t metricCount = study.metricCount(), parameterCount = study.parameterCount();
    study.exactS.assign(metricCount, std::vector<double>(parameterCount, kNotANumber));
    study.isExact.assign(metricCount, std::vector<bool>(parameterCount, false));
    study.reasons.assign(metricCount, std::vector<QString>(parameterCount));
    study.m0.resize(metricCount);
    for (std::size_t m = 0; m < metricCount; ++m)
        study.m0[m] = metricValue(nominal, study.metrics[m].first);
    if (Diagnostics errors = exactSensitivities(study, model.value(), cancel, notes); errors.hasErrors())
        return Result<ExperimentResult>(errors);

    // Finite differences where CVODES gave nothing, or everywhere to check it.
    study.h = settings->step;
    study.differenced = parametersToDifference(study);
    SensitivityMatrix fdS(metricCount, std::vector<double>(parameterCount, kNotANumber));
    if (!study.differenced.empty()) {
        auto differences = runFiniteDifferences(study, runs, base, points, live, notes);
        if (!differences)
            return Result<ExperimentResult>(differences.errors());
        fdS = std::move(differences.value());
    }
    return assembleSensitivities(study, fdS, points, notes);
}

} // namespace paynter::analysis
