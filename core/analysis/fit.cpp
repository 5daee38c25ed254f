#include "core/analysis/fit.h"
#include "core/analysis/analysis_settings.h"
#include "core/util/numbers.h"

#include "core/analysis/parallel_for.h"
#include "core/experiment/live_result.h"
#include "core/io/json_reader.h"
#include "core/io/measured_data.h"
#include "core/io/project_paths.h"
#include "core/kinds/run_experiment.h"
#include "core/units/unit.h"

#include <Eigen/Dense>

#include <QDir>
#include <QJsonArray>

#include <algorithm>
#include <cmath>

namespace paynter::analysis {

namespace {

    std::optional<FitParameter> readParameter(
        io::JsonReader& reader, const QJsonValue& value, const QString& path)
    {
        const auto object = reader.asObject(value, path);
        if (!object)
            return std::nullopt;
        reader.checkKeys(*object, path,
            kinds::settingKeys(kinds::recordFields(fitSettings(), QStringLiteral("parameters"))));
        FitParameter p;
        bool ok = reader.readString(*object, path, QStringLiteral("name"), io::Presence::Required, p.name);
        double initial = 0.0;
        if (object->contains(QStringLiteral("initial"))) {
            ok = reader.readNumber(*object, path, QStringLiteral("initial"), io::Presence::Optional, initial)
                && ok;
            p.initial = initial;
        }
        ok = reader.readNumber(*object, path, QStringLiteral("min"), io::Presence::Optional, p.min) && ok;
        ok = reader.readNumber(*object, path, QStringLiteral("max"), io::Presence::Optional, p.max) && ok;
        if (ok && !(p.min < p.max)) {
            reader.error(path, QStringLiteral("expected min < max, found %1 and %2").arg(p.min).arg(p.max));
            ok = false;
        }
        if (ok && p.initial && !(*p.initial >= p.min && *p.initial <= p.max)) {
            reader.error(io::memberPath(path, QStringLiteral("initial")),
                QStringLiteral("%1 is outside [%2, %3]").arg(*p.initial).arg(p.min).arg(p.max));
            ok = false;
        }
        return ok ? std::optional(p) : std::nullopt;
    }

    // The child run at many parameter sets, compared with the data.
    struct Model {
        const Project* project = nullptr;
        const Experiment* child = nullptr;
        QMap<QString, QString> base;
        QStringList names;
        QString output;
        std::vector<double> t, y;
        double dataScale = 0.0; // SI per data unit; 0 = the output's display unit
        int threads = 1;
        WorkerPool* pool = nullptr; // the run's, or the fit's own of `threads` threads
        const std::atomic<bool>* cancel = nullptr;
        QString sourceDirectory;
        Subject where {};
        std::vector<PointResult> runs; // statistics and notes of every run, in order

        struct Evaluation {
            Eigen::VectorXd fitted; // model at the data times, in the data unit
            Diagnostics errors;
            PointResult kept; // statistics and notes of the run
        };

        Evaluation evaluateOne(const Eigen::VectorXd& theta) const
        {
            Evaluation e;
            QMap<QString, QString> o = base;
            for (qsizetype j = 0; j < names.size(); ++j)
                o.insert(names[j], exactText(theta[j]));
            auto r = runExperiment(kinds::RunContext { .project = *project,
                                       .overrides = o,
                                       .cancel = cancel,
                                       .sourceDirectory = sourceDirectory,
                                       .pool = pool },
                *child);
            if (!r) {
                e.errors = r.errors();
                return e;
            }
            const OutputColumn* column = nullptr;
            for (const auto& c : r->columns)
                if (c.name == output)
                    column = &c;
            if (!column) {
                e.errors.error(
                    Subject::experiment(child->name), QStringLiteral("records no output '%1'").arg(output));
                return e;
            }
            const auto& times = r->independent;
            if (times.empty() || t.front() < times.front() || t.back() > times.back()) {
                e.errors.error(Subject::experiment(child->name),
                    QStringLiteral("runs from %1 s to %2 s; the measured data span %3 s to %4 s")
                        .arg(times.empty() ? kNotANumber : times.front())
                        .arg(times.empty() ? kNotANumber : times.back())
                        .arg(t.front())
                        .arg(t.back()));
                return e;
            }
            const double factor = dataScale > 0.0 ? column->scale / dataScale : 1.0;
            e.fitted.resize(static_cast<Eigen::Index>(t.size()));
            for (std::size_t i = 0; i < t.size(); ++i) {
                auto upper = std::upper_bound(times.begin(), times.end(), t[i]);
                std::size_t k = static_cast<std::size_t>(upper - times.begin());
                k = std::clamp<std::size_t>(k, 1, times.size() - 1);
                const double t0 = times[k - 1], t1 = times[k];
                const double w = t1 > t0 ? (t[i] - t0) / (t1 - t0) : 0.0;
                const double v = column->values[k - 1] + w * (column->values[k] - column->values[k - 1]);
                e.fitted[static_cast<Eigen::Index>(i)] = v * factor;
            }
            e.kept.statistics = r->statistics;
            e.kept.notes = r->notes;
            return e;
        }

        std::vector<Evaluation> evaluate(const std::vector<Eigen::VectorXd>& thetas)
        {
            // A run that a stop keeps from starting fails as cancelled, so none is read unset.
            std::vector<Evaluation> out(thetas.size());
            for (Evaluation& e : out)
                e.errors.error(where, QStringLiteral("cancelled"));
            pool->parallelFor(
                static_cast<int>(thetas.size()),
                [&](int i) {
                    out[static_cast<std::size_t>(i)] = evaluateOne(thetas[static_cast<std::size_t>(i)]);
                },
                cancel);
            for (const auto& e : out) // in order, so the notes do not depend on the threads
                runs.push_back(e.kept);
            return out;
        }

        Eigen::VectorXd residual(const Eigen::VectorXd& fitted) const
        {
            return fitted - Eigen::Map<const Eigen::VectorXd>(y.data(), static_cast<Eigen::Index>(y.size()));
        }
    };

    QString describe(const QStringList& names, const Eigen::VectorXd& theta)
    {
        QStringList parts;
        for (qsizetype j = 0; j < names.size(); ++j)
            parts << QStringLiteral("%1 = %2").arg(names[j]).arg(theta[j], 0, 'g', 10);
        return parts.join(QStringLiteral(", "));
    }

    // The residual RMS and the estimates after every iteration so far (0 = the initial
    // values), for the live view: the table "iterations" of a partial result.
    class IterationHistory {
    public:
        IterationHistory(
            const QStringList& names, const std::vector<TableEntry>& entries, const QString& dataUnit)
        {
            m_table.name = QStringLiteral("iterations");
            m_table.columns.push_back({ QStringLiteral("iteration"), QStringLiteral("1"), 1.0, {} });
            m_table.columns.push_back({ QStringLiteral("residual rms"), dataUnit, 1.0, {} });
            for (qsizetype j = 0; j < names.size(); ++j)
                m_table.columns.push_back({ names[j], entries[static_cast<std::size_t>(j)].unit, 1.0, {} });
        }

        void add(int iteration, double residualRms, const Eigen::VectorXd& theta)
        {
            m_table.columns[0].values.push_back(iteration);
            m_table.columns[1].values.push_back(residualRms);
            for (Eigen::Index j = 0; j < theta.size(); ++j)
                m_table.columns[static_cast<std::size_t>(2 + j)].values.push_back(theta[j]);
        }

        const ResultTable& table() const { return m_table; }

    private:
        ResultTable m_table;
    };

} // namespace

std::vector<kinds::SettingField> fitSettings()
{
    using kinds::SettingType;
    return {
        childExperimentSetting("the child experiment (a transient)"),
        { .key = "output", .type = SettingType::Output, .help = "the child's output compared with the data", .required = true },
        { .key = "data", .type = SettingType::Text, .help = "CSV file of measured time,value, relative to the project's folder",
            .required = true },
        { .key = "unit", .type = SettingType::Text, .help = "unit of the data's values", .defaultText = "the output's display unit" },
        { .key = "parameters", .type = SettingType::Records, .help = "the parameters to estimate, with bounds", .required = true,
            .items = {
                { .key = "name", .type = SettingType::Text, .help = "the parameter", .required = true },
                { .key = "initial", .type = SettingType::Number, .help = "initial value, in the parameter's unit", .defaultText = "the table's" },
                { .key = "min", .type = SettingType::Number, .help = "lower bound", .defaultText = "none" },
                { .key = "max", .type = SettingType::Number, .help = "upper bound", .defaultText = "none" },
            } },
        { .key = "maxIterations", .type = SettingType::Integer, .help = "iteration limit", .defaultText = "100", .minimum = 1 },
        { .key = "tolerance", .type = SettingType::Number, .help = "relative decrease of the sum of squares that stops the search",
            .defaultText = "1e-10", .minimum = 0.0 },
        { .key = "step", .type = SettingType::Number, .help = "relative finite-difference step", .defaultText = "1e-6", .minimum = 0.0 },
        threadsSetting(),
    };
}

Result<FitSettings> readFitSettings(const Experiment& experiment, Diagnostics& notes)
{
    const Subject where = Subject::experiment(experiment.name);
    Diagnostics errors, warnings;
    io::JsonReader reader(errors, &warnings);
    const QJsonObject& analysis = experiment.analysis;
    reader.checkKeys(analysis, kAnalysisKey, kinds::settingKeys(fitSettings()));
    FitSettings s;
    reader.readString(
        analysis, kAnalysisKey, QStringLiteral("experiment"), io::Presence::Required, s.experiment);
    reader.readString(analysis, kAnalysisKey, QStringLiteral("output"), io::Presence::Required, s.output);
    reader.readString(analysis, kAnalysisKey, QStringLiteral("data"), io::Presence::Required, s.data);
    if (reader.readString(analysis, kAnalysisKey, QStringLiteral("unit"), io::Presence::Optional, s.unit)
        && !s.unit.isEmpty())
        if (auto unit = units::parse(s.unit); !unit)
            reader.error(io::memberPath(kAnalysisKey, QStringLiteral("unit")), unit.errorText());
    qint64 iterations = s.maxIterations, threads = 0;
    if (reader.readInteger(analysis, kAnalysisKey, QStringLiteral("maxIterations"), io::Presence::Optional, 1,
            100000, iterations))
        s.maxIterations = static_cast<int>(iterations);
    reader.readInteger(
        analysis, kAnalysisKey, QStringLiteral("threads"), io::Presence::Optional, 0, 4096, threads);
    if (reader.readNumber(
            analysis, kAnalysisKey, QStringLiteral("tolerance"), io::Presence::Optional, s.tolerance)
        && !(s.tolerance > 0.0 && s.tolerance < 1.0))
        reader.error(io::memberPath(kAnalysisKey, QStringLiteral("tolerance")),
            QStringLiteral("expected a number between 0 and 1"));
    if (reader.readNumber(analysis, kAnalysisKey, QStringLiteral("step"), io::Presence::Optional, s.step)
        && !(s.step > 0.0 && s.step <= 0.1))
        reader.error(io::memberPath(kAnalysisKey, QStringLiteral("step")),
            QStringLiteral("expected a relative step above 0 and at most 0.1"));
    const QString parametersPath = io::memberPath(kAnalysisKey, QStringLiteral("parameters"));
    if (const auto value = reader.lookup(analysis, kAnalysisKey, QStringLiteral("parameters"),
            io::Presence::Required, QStringLiteral("a list of parameters to estimate"))) {
        if (const auto array = reader.asArray(*value, parametersPath)) {
            if (array->isEmpty())
                reader.error(parametersPath, QStringLiteral("expected at least one parameter"));
            for (qsizetype i = 0; i < array->size(); ++i)
                if (auto p = readParameter(reader, array->at(i), io::itemPath(parametersPath, i))) {
                    for (const auto& earlier : s.parameters)
                        if (earlier.name == p->name)
                            reader.error(io::itemPath(parametersPath, i),
                                QStringLiteral("parameter '%1' is listed twice").arg(p->name));
                    s.parameters.push_back(std::move(*p));
                }
        }
    }
    notes.append(located(where, warnings));
    if (errors.hasErrors())
        return Result<FitSettings>(located(where, errors));
    return s;
}

namespace {

    // The search's state: the parameters' bounds and scales, the estimate with its residuals
    // and Jacobian, and how the search went so far.
    struct FitSearch {
        Eigen::Index n = 0; // parameters
        Eigen::Index m = 0; // data points
        Eigen::VectorXd theta, low, high, scale;
        std::vector<TableEntry> entries; // of the parameters, in order
        Eigen::VectorXd r; // residuals at theta
        Eigen::MatrixXd J; // their Jacobian
        double cost = 0.0; // r's sum of squares
        double lambda = -1.0, nu = 2.0; // the damping and its growth
        int iterations = 0, rejected = 0;
        QString reason = QStringLiteral("reached maxIterations");
        bool converged = false;
        Eigen::VectorXd initialFitted, initialTheta;
    };

    // What the fit's result reports besides the search.
    struct FitReport {
        const Experiment& experiment;
        const QString& outputName;
        const QString& dataUnit;
        const QString& path; // the data file
        const params::ParameterTable& table;
        const Subject& where;
    };

    // The unit the data are in: the setting `unit` (of the output's dimension) or the output's
    // display unit; sets the model's data scale for the former.
    Result<QString> fitDataUnit(
        const FitSettings& settings, const OutputSpec& output, const Subject& where, Model& model)
    {
        if (settings.unit.isEmpty())
            return output.unit;
        const auto data = units::parse(settings.unit);
        if (!data)
            return Result<QString>::failure(where.at(QStringLiteral("analysis.unit")), data.errorText());
        const auto shown = units::parse(output.unit);
        if (!output.unit.isEmpty() && shown && data->dimension != shown->dimension)
            return Result<QString>::failure(where.at(QStringLiteral("analysis.unit")),
                QStringLiteral("'%1' is not a unit of output '%2' (shown in %3)")
                    .arg(settings.unit, output.name, output.unit));
        model.dataScale = data->scale;
        return settings.unit;
    }

    // Reads the measured data into the model; the data file's path.
    Result<QString> loadFitData(const Experiment& experiment, const FitSettings& settings,
        const QString& sourceDirectory, Model& model)
    {
        const Subject dataSetting = Subject::experiment(experiment.name, QStringLiteral("analysis.data"));
        const auto resolved = io::resolveProjectDataFile(sourceDirectory, settings.data, settings.data);
        if (!resolved)
            return Result<QString>(located(dataSetting, resolved.errors()));
        auto data = io::loadMeasuredData(resolved.value());
        if (!data)
            return Result<QString>(located(dataSetting, data.errors()));
        model.t = data->time;
        model.y = data->value;
        return resolved.value();
    }

    // The starting point: each parameter's table entry, initial value, bounds and scale (the
    // model learns their names); errors for an unknown parameter or an initial value outside
    // its bounds.
    Diagnostics startFitSearch(const params::ParameterTable& table, const FitSettings& settings,
        const Subject& where, Model& model, FitSearch& search)
    {
        const Eigen::Index n = search.n;
        search.theta.resize(n);
        search.low.resize(n);
        search.high.resize(n);
        search.scale.resize(n);
        Diagnostics errors;
        for (Eigen::Index j = 0; j < n; ++j) {
            const auto& p = settings.parameters[static_cast<std::size_t>(j)];
            auto entry = lookupParameter(
                table, p.name, where.at(QStringLiteral("analysis.parameters[%1].name").arg(j)));
            if (!entry) {
                errors.append(entry.errors());
                continue;
            }
            model.names << p.name;
            search.theta[j] = p.initial.value_or(entry->nominal);
            search.low[j] = p.min;
            search.high[j] = p.max;
            if (!(search.theta[j] >= search.low[j] && search.theta[j] <= search.high[j]))
                errors.error(where.at(QStringLiteral("analysis.parameters[%1]").arg(j)),
                    QStringLiteral("the initial value %1 (the table's) is outside [%2, %3]; give \"initial\"")
                        .arg(search.theta[j])
                        .arg(search.low[j])
                        .arg(search.high[j]));
            // Scale each parameter by its initial magnitude so that the damping acts alike on all.
            search.scale[j] = search.theta[j] != 0.0
                ? std::abs(search.theta[j])
                : (std::isfinite(search.high[j] - search.low[j]) ? search.high[j] - search.low[j] : 1.0);
            search.entries.push_back(entry.value());
        }
        return errors;
    }

    // Residuals and Jacobian at `at`: run 0 at `at`, then two runs per parameter.
    void lineariseFit(Model& model, const FitSettings& settings, const FitSearch& search,
        const Eigen::VectorXd& at, Eigen::VectorXd& r, Eigen::MatrixXd& J, Diagnostics& failure,
        const Subject& where)
    {
        const Eigen::Index n = search.n;
        std::vector<Eigen::VectorXd> thetas { at };
        std::vector<double> a(static_cast<std::size_t>(n)), b(static_cast<std::size_t>(n));
        for (Eigen::Index j = 0; j < n; ++j) {
            const double h = settings.step * std::max(std::abs(at[j]), search.scale[j]);
            a[static_cast<std::size_t>(j)] = std::max(at[j] - h, search.low[j]);
            b[static_cast<std::size_t>(j)] = std::min(at[j] + h, search.high[j]);
            Eigen::VectorXd down = at, up = at;
            down[j] = a[static_cast<std::size_t>(j)];
            up[j] = b[static_cast<std::size_t>(j)];
            thetas.push_back(down);
            thetas.push_back(up);
        }
        auto results = model.evaluate(thetas);
        for (std::size_t k = 0; k < results.size(); ++k)
            for (const auto& d : results[k].errors)
                failure.error(
                    where, QStringLiteral("at %1: %2").arg(describe(model.names, thetas[k]), d.toString()));
        if (failure.hasErrors())
            return;
        r = model.residual(results[0].fitted);
        J.resize(search.m, n);
        for (Eigen::Index j = 0; j < n; ++j) {
            const auto k = static_cast<std::size_t>(1 + 2 * j);
            J.col(j) = (results[k + 1].fitted - results[k].fitted)
                / (b[static_cast<std::size_t>(j)] - a[static_cast<std::size_t>(j)]);
        }
    }

    // Each estimate and its standard error as metrics and details; the correlation matrix.
    void reportFitEstimates(const FitReport& report, const Model& model, const FitSearch& search,
        const Eigen::MatrixXd& covariance, ExperimentResult& result, QJsonArray& estimates,
        QJsonArray& correlation, Diagnostics& sofar)
    {
        const Eigen::Index n = search.n;
        const Eigen::VectorXd& theta = search.theta;
        for (Eigen::Index j = 0; j < n; ++j) {
            const auto& p = search.entries[static_cast<std::size_t>(j)];
            const int index = report.table.indexOf(model.names[j]);
            const double toSi = report.table.scale(index);
            QString unitSi;
            if (const auto u = units::parse(p.unit); u && !p.unit.isEmpty())
                unitSi = units::resultText(u->dimension);
            const double se = std::sqrt(covariance(j, j));
            const bool atBound = theta[j] == search.low[j] || theta[j] == search.high[j];
            if (atBound)
                sofar.warning(report.where,
                    QStringLiteral(
                        "the estimate of '%1' is at its bound %2; its standard error treats it as free")
                        .arg(model.names[j])
                        .arg(theta[j]));
            // An estimate reads in its parameter's unit.
            result.metrics.set(
                { .name = model.names[j], .value = theta[j] * toSi, .unit = unitSi, .displayUnit = p.unit });
            result.metrics.set({ .name = model.names[j] + QStringLiteral(".stderr"),
                .value = se * toSi,
                .unit = unitSi,
                .displayUnit = p.unit });
            estimates.append(QJsonObject { { QStringLiteral("name"), model.names[j] },
                { QStringLiteral("unit"), p.unit }, { QStringLiteral("initial"), search.initialTheta[j] },
                { QStringLiteral("estimate"), theta[j] }, { QStringLiteral("stderr"), jsonNumber(se) },
                { QStringLiteral("min"), jsonNumber(search.low[j]) },
                { QStringLiteral("max"), jsonNumber(search.high[j]) },
                { QStringLiteral("atBound"), atBound } });
            QJsonArray row;
            for (Eigen::Index k = 0; k < n; ++k)
                row.append(jsonNumber(covariance(j, k) / std::sqrt(covariance(j, j) * covariance(k, k))));
            correlation.append(row);
        }
    }

    // The result at the current estimate (the final one once the search ends); `sofar` are
    // the notes up to now, to which it adds its own.
    ExperimentResult assembleFitResult(
        const FitReport& report, const Model& model, const FitSearch& search, Diagnostics sofar)
    {
        const Eigen::Index n = search.n, m = search.m;
        const QString& dataUnit = report.dataUnit;
        // Standard errors from s^2 (J^T J)^-1, computed in scaled parameters for conditioning.
        const double dof = static_cast<double>(m - n);
        const double s2 = search.cost / dof;
        const Eigen::MatrixXd Js = search.J * search.scale.asDiagonal();
        Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(Js);
        qr.setThreshold(1e-10);
        Eigen::MatrixXd covariance = Eigen::MatrixXd::Constant(n, n, kNotANumber);
        if (qr.rank() == n) {
            const Eigen::MatrixXd inverse = (Js.transpose() * Js).inverse();
            covariance = s2 * search.scale.asDiagonal() * inverse * search.scale.asDiagonal();
        } else {
            sofar.warning(report.where,
                QStringLiteral(
                    "the data do not determine all parameters (the Jacobian has rank %1 of %2); no "
                    "standard errors")
                    .arg(qr.rank())
                    .arg(n));
        }

        ExperimentResult result;
        result.experiment = report.experiment.name;
        result.kind = report.experiment.kind;
        result.independent = model.t;
        const Eigen::VectorXd fitted = search.r + Eigen::Map<const Eigen::VectorXd>(model.y.data(), m);
        OutputColumn measured { QStringLiteral("measured"), dataUnit, 1.0, model.y };
        OutputColumn curve { report.outputName + QStringLiteral(" fitted"), dataUnit, 1.0, {} };
        OutputColumn residual { QStringLiteral("residual"), dataUnit, 1.0, {} };
        OutputColumn initial { report.outputName + QStringLiteral(" initial"), dataUnit, 1.0, {} };
        for (Eigen::Index i = 0; i < m; ++i) {
            curve.values.push_back(fitted[i]);
            residual.values.push_back(search.r[i]);
            initial.values.push_back(search.initialFitted[i]);
        }
        result.columns = { measured, curve, residual, initial };

        const double rms = std::sqrt(search.cost / static_cast<double>(m));
        double dataToSi = 1.0;
        QString siUnit;
        if (const auto u = units::parse(dataUnit)) {
            dataToSi = u->scale;
            siUnit = dataUnit.isEmpty() ? QString() : units::resultText(u->dimension);
        }
        result.metrics.set({ .name = QStringLiteral("residual_rms"),
            .value = rms * dataToSi,
            .unit = siUnit,
            .displayUnit = dataUnit });
        result.metrics.set({ .name = QStringLiteral("iterations"),
            .value = static_cast<double>(search.iterations),
            .unit = QStringLiteral("1") });
        QJsonArray estimates;
        QJsonArray correlation;
        reportFitEstimates(report, model, search, covariance, result, estimates, correlation, sofar);
        result.details = QJsonObject { { QStringLiteral("child"), model.child->name },
            { QStringLiteral("data"), report.path }, { QStringLiteral("points"), static_cast<qint64>(m) },
            { QStringLiteral("estimates"), estimates }, { QStringLiteral("correlation"), correlation },
            { QStringLiteral("residualRms"), rms }, { QStringLiteral("unit"), dataUnit },
            { QStringLiteral("iterations"), search.iterations },
            { QStringLiteral("rejectedSteps"), search.rejected },
            { QStringLiteral("converged"), search.converged }, { QStringLiteral("reason"), search.reason },
            { QStringLiteral("method"),
                QStringLiteral("bounded Levenberg-Marquardt, central finite-difference Jacobian") } };
        result.statistics = sumStatistics(model.runs);
        result.notes = sofar;
        result.notes.append(collectNotes(model.runs));
        return result;
    }

    enum class FitIterationOutcome {
        Stepped, // a step was accepted, or the search converged while looking for one
        GradientVanished, // converged before looking for a step
        Cancelled,
        Failed, // the new estimate's linearisation failed (in `failure`)
    };

    // One Levenberg-Marquardt iteration: damped steps, more damped after each rejected one,
    // until one lowers the sum of squares or the search converges.
    FitIterationOutcome fitIteration(Model& model, const FitSettings& settings, FitSearch& search,
        const std::atomic<bool>* cancel, const Subject& where, Diagnostics& notes, Diagnostics& failure)
    {
        const Eigen::MatrixXd Js = search.J * search.scale.asDiagonal();
        const Eigen::MatrixXd A = Js.transpose() * Js;
        const Eigen::VectorXd g = Js.transpose() * search.r;
        if (g.lpNorm<Eigen::Infinity>() <= 1e-14 * std::max(search.cost, 1e-300)) {
            search.converged = true;
            search.reason = QStringLiteral("gradient vanished");
            return FitIterationOutcome::GradientVanished;
        }
        const double largest = std::max(A.diagonal().maxCoeff(), 1e-300);
        if (search.lambda < 0.0)
            search.lambda = 1e-3;
        Eigen::VectorXd diag = A.diagonal().cwiseMax(1e-12 * largest);
        bool accepted = false;
        while (!accepted) {
            const Eigen::MatrixXd damped = A + search.lambda * Eigen::MatrixXd(diag.asDiagonal());
            const Eigen::VectorXd dx = damped.ldlt().solve(-g);
            Eigen::VectorXd trial = search.theta + search.scale.cwiseProduct(dx);
            trial = trial.cwiseMax(search.low).cwiseMin(search.high);
            const Eigen::VectorXd step = (trial - search.theta).cwiseQuotient(search.scale);
            if (step.norm() <= settings.tolerance
                    * (search.theta.cwiseQuotient(search.scale).norm() + settings.tolerance)) {
                search.converged = true;
                search.reason = QStringLiteral("step below tolerance");
                break;
            }
            auto evaluated = model.evaluate({ trial });
            if (cancel && cancel->load())
                return FitIterationOutcome::Cancelled;
            double trialCost = std::numeric_limits<double>::infinity();
            if (evaluated[0].errors.hasErrors()) {
                notes.warning(where,
                    QStringLiteral("a trial step failed (%1) and was rejected: %2")
                        .arg(describe(model.names, trial), evaluated[0].errors.items().front().message));
            } else {
                trialCost = model.residual(evaluated[0].fitted).squaredNorm();
            }
            const double predicted = -(2.0 * g.dot(step) + step.dot(A * step));
            if (trialCost < search.cost) {
                const double rho = predicted > 0.0 ? (search.cost - trialCost) / predicted : 1.0;
                search.lambda *= std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * rho - 1.0, 3));
                search.nu = 2.0;
                const double decrease = search.cost - trialCost;
                search.theta = trial;
                lineariseFit(model, settings, search, search.theta, search.r, search.J, failure, where);
                if (failure.hasErrors())
                    return FitIterationOutcome::Failed;
                search.cost = search.r.squaredNorm();
                accepted = true;
                if (decrease <= settings.tolerance * search.cost) {
                    search.converged = true;
                    search.reason = QStringLiteral("sum of squares settled");
                }
            } else {
                ++search.rejected;
                search.lambda *= search.nu;
                search.nu *= 2.0;
                if (search.lambda > 1e16) {
                    search.converged = true;
                    search.reason = QStringLiteral("no step reduces the sum of squares further");
                    break;
                }
            }
        }
        return FitIterationOutcome::Stepped;
    }

} // namespace

Result<ExperimentResult> runFit(const Project& project, const Experiment& experiment,
    const QMap<QString, QString>& overrides, const std::atomic<bool>* cancel, const QString& sourceDirectory,
    LiveResult* live, WorkerPool* pool)
{
    const Subject where = Subject::experiment(experiment.name);
    Diagnostics notes;
    auto settings = readFitSettings(experiment, notes);
    if (!settings)
        return Result<ExperimentResult>(settings.errors());
    auto child = studyChild(
        project, experiment, settings->experiment, overrides, cancel, sourceDirectory, pool, notes);
    if (!child)
        return Result<ExperimentResult>(child.errors());

    Model model;
    model.project = &project;
    model.child = child->child;
    model.base = child->base;
    model.output = settings->output;
    model.cancel = cancel;
    model.sourceDirectory = sourceDirectory;
    model.where = where;
    model.threads = child->runs.threads;
    std::optional<WorkerPool> ownPool; // when the fit is the outermost study of the run
    model.pool = pool ? pool : &ownPool.emplace(model.threads);

    const OutputSpec* output = project.output(settings->output);
    if (!output)
        return Result<ExperimentResult>::failure(where.at(QStringLiteral("analysis.output")),
            QStringLiteral("no output '%1'").arg(settings->output));
    const auto dataUnit = fitDataUnit(settings.value(), *output, where, model);
    if (!dataUnit)
        return Result<ExperimentResult>(dataUnit.errors());
    const auto path = loadFitData(experiment, settings.value(), sourceDirectory, model);
    if (!path)
        return Result<ExperimentResult>(path.errors());
    if (live) {
        ExperimentResult shape;
        shape.experiment = experiment.name;
        shape.kind = experiment.kind;
        live->beginStudy(shape, settings->maxIterations, QStringLiteral("iterations"), true);
    }

    auto compiled = CompiledModel::build(project, parentOverrides(*model.child, model.base));
    if (!compiled)
        return Result<ExperimentResult>(located(where, compiled.errors()));
    const auto& table = compiled->system.parameters;
    FitSearch search;
    search.n = static_cast<Eigen::Index>(settings->parameters.size());
    search.m = static_cast<Eigen::Index>(model.t.size());
    if (Diagnostics errors = startFitSearch(table, settings.value(), where, model, search);
        errors.hasErrors())
        return Result<ExperimentResult>(errors);
    if (search.m <= search.n)
        return Result<ExperimentResult>::failure(where.at(QStringLiteral("analysis.data")),
            QStringLiteral("%1 points cannot determine %2 parameters").arg(search.m).arg(search.n));

    Diagnostics failure;
    lineariseFit(model, settings.value(), search, search.theta, search.r, search.J, failure, where);
    if (failure.hasErrors())
        return Result<ExperimentResult>(failure);
    search.initialFitted = search.r + Eigen::Map<const Eigen::VectorXd>(model.y.data(), search.m);
    search.initialTheta = search.theta;
    search.cost = search.r.squaredNorm();
    const FitReport report { experiment, output->name, dataUnit.value(), path.value(), table, where };

    // The live view: after each iteration (paced) the result at the estimate so far, with
    // the residual RMS and the estimates of every iteration in the table "iterations".
    LiveThrottle throttle(live);
    IterationHistory history(model.names, search.entries, dataUnit.value());
    history.add(0, std::sqrt(search.cost / static_cast<double>(search.m)), search.theta);
    bool heldBack = false;
    const auto showIteration = [&](bool now) {
        if (!live)
            return;
        if (!now && !throttle.due()) {
            heldBack = true;
            return;
        }
        ExperimentResult partial = assembleFitResult(report, model, search, notes);
        partial.tables.push_back(history.table());
        live->publish(std::move(partial), search.iterations);
        heldBack = false;
    };
    showIteration(false);
    // A stop ends the search where it is (a trial that failed for it is no step rejected).
    // Between iterations the last estimate reached is shown if it was held back; within
    // one, the view keeps the last iteration shown.
    const auto stop = [&](bool betweenIterations) {
        if (betweenIterations && heldBack)
            showIteration(true);
        return Result<ExperimentResult>::failure(where, QStringLiteral("cancelled"));
    };
    while (search.iterations < settings->maxIterations) {
        if (cancel && cancel->load())
            return stop(true);
        ++search.iterations;
        Diagnostics f;
        const FitIterationOutcome outcome
            = fitIteration(model, settings.value(), search, cancel, where, notes, f);
        if (outcome == FitIterationOutcome::GradientVanished)
            break;
        if (outcome == FitIterationOutcome::Cancelled)
            return stop(false);
        if (outcome == FitIterationOutcome::Failed)
            return Result<ExperimentResult>(f);
        history.add(search.iterations, std::sqrt(search.cost / static_cast<double>(search.m)), search.theta);
        showIteration(false);
        if (search.converged)
            break;
    }
    if (!search.converged)
        notes.warning(where,
            QStringLiteral("did not converge in %1 iterations; the estimates are the best found")
                .arg(settings->maxIterations));

    ExperimentResult result = assembleFitResult(report, model, search, notes);
    if (live)
        live->publishFinal(result);
    return result;
}

} // namespace paynter::analysis
