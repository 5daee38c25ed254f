#include "core/analysis/metrics.h"

#include "core/analysis/table_expression.h"
#include "core/units/unit.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

namespace paynter::analysis {

namespace {

    Result<double> fail(const QString& message)
    {
        return Result<double>::failure(QString(), message);
    }

    double stepOf(const Trace& trace)
    {
        return trace.y.back() - trace.y.front();
    }

    Diagnostics needStep(const Trace& trace)
    {
        Diagnostics errors;
        if (trace.y.size() < 2)
            errors.error(QString(), QStringLiteral("needs at least two samples in the window"));
        else if (!(std::abs(stepOf(trace)) > 0.0))
            errors.error(QString(),
                QStringLiteral("the final value equals the initial value (%1) in the window, so there is no "
                               "step to measure")
                    .arg(trace.y.front(), 0, 'g', 6));
        return errors;
    }

    // Linear interpolation of the time at which the segment [i-1, i] reaches `level`.
    double crossing(const Trace& trace, std::size_t i, double level)
    {
        if (i == 0)
            return trace.t.front();
        const double y0 = trace.y[i - 1];
        const double y1 = trace.y[i];
        const double fraction = y1 == y0 ? 1.0 : (level - y0) / (y1 - y0);
        return trace.t[i - 1] + std::clamp(fraction, 0.0, 1.0) * (trace.t[i] - trace.t[i - 1]);
    }

    // The SI unit text of an output column: its display unit's dimension, else the unit its
    // quantity has in its domain, else "" (SI of an unknown dimension).
    QString siUnitOf(const OutputColumn& column)
    {
        if (column.unit.isEmpty())
            return column.siUnit;
        auto unit = units::parse(column.unit);
        return unit ? units::resultText(unit->dimension) : column.siUnit;
    }

    Result<double> parseBand(const QString& text)
    {
        QString t = text.trimmed();
        double divisor = 1.0;
        if (t.endsWith(QLatin1Char('%'))) {
            t.chop(1);
            divisor = 100.0;
        }
        bool ok = false;
        const double value = t.toDouble(&ok) / divisor;
        if (!ok || !(value > 0.0 && value < 1.0))
            return fail(QStringLiteral("option 'band' must be a fraction between 0 and 1 such as \"0.02\" or "
                                       "\"0.05\" (or \"2%\"), got '%1'")
                            .arg(text));
        return value;
    }

    struct Prepared {
        const OutputColumn* column = nullptr;
        double band = 0.02;
        std::optional<double> stiffness;
        std::optional<double> mass;
        std::optional<double> measuredOvershoot; // fraction; replaces the simulated overshoot
        QString bUnit; // SI unit of b = 2 xi sqrt(k m), when the parameters' units tell
    };

    const QStringList& knownOptions(const QString& kind)
    {
        static const QStringList none;
        static const QStringList settling { QStringLiteral("band") };
        static const QStringList damping { QStringLiteral("stiffness"), QStringLiteral("mass"),
            QStringLiteral("measured_overshoot") };
        if (kind == QLatin1String("settling_time"))
            return settling;
        if (kind == QLatin1String("damping_from_overshoot"))
            return damping;
        return none;
    }

    // The SI dimension text of sqrt(dim(k) * dim(m)) when both name parameters with units.
    QString dampingUnit(const params::ParameterTable& table, const QString& k, const QString& m)
    {
        const int ki = table.indexOf(k.trimmed());
        const int mi = table.indexOf(m.trimmed());
        if (ki < 0 || mi < 0 || table.parameter(ki).unit.isEmpty() || table.parameter(mi).unit.isEmpty())
            return QString();
        auto ku = units::parse(table.parameter(ki).unit);
        auto mu = units::parse(table.parameter(mi).unit);
        if (!ku || !mu)
            return QString();
        const units::Dimension product = ku->dimension * mu->dimension;
        units::Dimension root;
        for (std::size_t i = 0; i < product.exponents.size(); ++i) {
            if (product.exponents[i] % 2 != 0)
                return QString();
            root.exponents[i] = product.exponents[i] / 2;
        }
        return units::resultText(root);
    }

    Result<Prepared> prepare(const MetricSpec& spec, const ExperimentResult& result,
        const params::ParameterTable& table, const Subject& where, Diagnostics& warnings)
    {
        Diagnostics errors;
        Prepared prepared;
        if (!transientMetricKinds().contains(spec.kind))
            errors.error(where,
                QStringLiteral("unknown metric kind '%1' (a transient experiment computes: %2)")
                    .arg(spec.kind, transientMetricKinds().join(QStringLiteral(", "))));
        for (const auto& c : result.columns)
            if (c.name == spec.output)
                prepared.column = &c;
        if (!prepared.column) {
            QStringList recorded;
            for (const auto& c : result.columns)
                recorded << c.name;
            errors.error(where,
                QStringLiteral("unknown output '%1' (this experiment records: %2)")
                    .arg(spec.output,
                        recorded.isEmpty() ? QStringLiteral("nothing")
                                           : recorded.join(QStringLiteral(", "))));
        }
        if (!(spec.from <= spec.to))
            errors.error(where,
                QStringLiteral("the window is empty: from %1 s is after to %2 s")
                    .arg(spec.from)
                    .arg(spec.to));
        for (auto it = spec.options.begin(); it != spec.options.end(); ++it)
            if (!knownOptions(spec.kind).contains(it.key()))
                warnings.warning(
                    where, QStringLiteral("option '%1' is not used by a %2 metric").arg(it.key(), spec.kind));
        if (spec.kind == QLatin1String("settling_time") && spec.options.contains(QStringLiteral("band"))) {
            auto band = parseBand(spec.options.value(QStringLiteral("band")));
            if (band)
                prepared.band = band.value();
            else
                errors.error(where, band.errorText());
        }
        if (spec.kind == QLatin1String("damping_from_overshoot")) {
            const bool hasK = spec.options.contains(QStringLiteral("stiffness"));
            const bool hasM = spec.options.contains(QStringLiteral("mass"));
            if (hasK != hasM)
                errors.error(where,
                    QStringLiteral("give both options 'stiffness' and 'mass' (to report %1_b) or neither")
                        .arg(spec.name));
            if (hasK && hasM) {
                const QString k = spec.options.value(QStringLiteral("stiffness"));
                const QString m = spec.options.value(QStringLiteral("mass"));
                auto kv = evaluateOverTable(table, k, where.at(QStringLiteral("option 'stiffness'")));
                auto mv = evaluateOverTable(table, m, where.at(QStringLiteral("option 'mass'")));
                if (!kv)
                    errors.append(kv.errors());
                else if (!(kv.value() > 0.0))
                    errors.error(
                        where, QStringLiteral("stiffness '%1' = %2 must be positive").arg(k).arg(kv.value()));
                else
                    prepared.stiffness = kv.value();
                if (!mv)
                    errors.append(mv.errors());
                else if (!(mv.value() > 0.0))
                    errors.error(
                        where, QStringLiteral("mass '%1' = %2 must be positive").arg(m).arg(mv.value()));
                else
                    prepared.mass = mv.value();
                prepared.bUnit = dampingUnit(table, k, m);
            }
            // Identification from a measurement (the paper's Mp = 78.39 %): an expression
            // over the table whose SI value is the overshoot as a fraction.
            if (spec.options.contains(QStringLiteral("measured_overshoot"))) {
                const QString text = spec.options.value(QStringLiteral("measured_overshoot"));
                auto mp
                    = evaluateOverTable(table, text, where.at(QStringLiteral("option 'measured_overshoot'")));
                if (!mp)
                    errors.append(mp.errors());
                else if (!(mp.value() > 0.0 && mp.value() <= 1.0))
                    errors.error(where,
                        QStringLiteral("measured_overshoot '%1' = %2 must be a fraction in (0, 1]")
                            .arg(text)
                            .arg(mp.value()));
                else
                    prepared.measuredOvershoot = mp.value();
            }
        }
        if (errors.hasErrors())
            return Result<Prepared>(errors);
        return prepared;
    }

} // namespace

std::size_t peakIndex(const Trace& trace)
{
    const bool rising = stepOf(trace) > 0.0;
    const auto it = rising ? std::max_element(trace.y.begin(), trace.y.end())
                           : std::min_element(trace.y.begin(), trace.y.end());
    return static_cast<std::size_t>(it - trace.y.begin());
}

std::optional<std::size_t> firstReaching(const Trace& trace, double level, std::size_t from)
{
    const double sign = stepOf(trace) > 0.0 ? 1.0 : -1.0;
    for (std::size_t i = from; i < trace.y.size(); ++i)
        if (sign * (trace.y[i] - level) >= 0.0)
            return i;
    return std::nullopt;
}

Trace cutWindow(const std::vector<double>& t, const std::vector<double>& y, double from, double to)
{
    Trace trace;
    for (std::size_t i = 0; i < t.size() && i < y.size(); ++i)
        if (t[i] >= from && t[i] <= to) {
            trace.t.push_back(t[i]);
            trace.y.push_back(y[i]);
        }
    trace.start = trace.t.empty() ? from : std::max(from, trace.t.front());
    return trace;
}

double stroke(const Trace& trace)
{
    return maximum(trace) - minimum(trace);
}
double maximum(const Trace& trace)
{
    return *std::max_element(trace.y.begin(), trace.y.end());
}
double minimum(const Trace& trace)
{
    return *std::min_element(trace.y.begin(), trace.y.end());
}
double finalValue(const Trace& trace)
{
    return trace.y.back();
}

double rms(const Trace& trace)
{
    if (trace.y.size() == 1)
        return std::abs(trace.y.front());
    double integral = 0.0;
    for (std::size_t i = 1; i < trace.y.size(); ++i)
        integral += 0.5 * (trace.y[i - 1] * trace.y[i - 1] + trace.y[i] * trace.y[i])
            * (trace.t[i] - trace.t[i - 1]);
    const double duration = trace.t.back() - trace.t.front();
    return duration > 0.0 ? std::sqrt(integral / duration) : std::abs(trace.y.front());
}

Result<double> overshootPercent(const Trace& trace)
{
    if (auto errors = needStep(trace); errors.hasErrors())
        return Result<double>(errors);
    const double peak = trace.y[peakIndex(trace)];
    return 100.0 * (peak - trace.y.back()) / stepOf(trace);
}

Result<double> peakTime(const Trace& trace)
{
    if (auto errors = needStep(trace); errors.hasErrors())
        return Result<double>(errors);
    return trace.t[peakIndex(trace)] - trace.start;
}

Result<double> settlingTime(const Trace& trace, double band)
{
    if (auto errors = needStep(trace); errors.hasErrors())
        return Result<double>(errors);
    const double final = trace.y.back();
    const double tolerance = band * std::abs(stepOf(trace));
    std::optional<std::size_t> lastOutside;
    for (std::size_t i = 0; i < trace.y.size(); ++i)
        if (std::abs(trace.y[i] - final) > tolerance)
            lastOutside = i;
    if (!lastOutside)
        return 0.0;
    const std::size_t i = *lastOutside + 1; // exists: the last sample is the final value
    const double boundary = trace.y[*lastOutside] > final ? final + tolerance : final - tolerance;
    return crossing(trace, i, boundary) - trace.start;
}

Result<double> riseTime(const Trace& trace, double low, double high)
{
    if (auto errors = needStep(trace); errors.hasErrors())
        return Result<double>(errors);
    const double initial = trace.y.front();
    const double lowLevel = initial + low * stepOf(trace);
    const double highLevel = initial + high * stepOf(trace);
    const auto lowIndex = firstReaching(trace, lowLevel, 0);
    const auto highIndex = lowIndex ? firstReaching(trace, highLevel, *lowIndex) : std::nullopt;
    if (!lowIndex || !highIndex)
        return fail(QStringLiteral("the signal never reaches %1 % of the step in the window")
                        .arg(100.0 * (lowIndex ? high : low)));
    return crossing(trace, *highIndex, highLevel) - crossing(trace, *lowIndex, lowLevel);
}

Result<double> dampingFromOvershoot(double overshootPercentValue)
{
    const double mp = overshootPercentValue / 100.0;
    if (!(mp > 0.0))
        return fail(QStringLiteral(
            "the overshoot is %1 %; eq. 17 needs an overshoot above 0 (an underdamped response)")
                        .arg(overshootPercentValue, 0, 'g', 6));
    if (!(mp <= 1.0))
        return fail(QStringLiteral(
            "the overshoot is %1 %; a damped second-order response overshoots by at most 100 %")
                        .arg(overshootPercentValue, 0, 'g', 6));
    const double l = std::log(mp);
    return -l / std::sqrt(std::numbers::pi * std::numbers::pi + l * l);
}

QStringList transientMetricKinds()
{
    return { QStringLiteral("stroke"), QStringLiteral("max"), QStringLiteral("min"), QStringLiteral("final"),
        QStringLiteral("overshoot"), QStringLiteral("settling_time"), QStringLiteral("rise_time"),
        QStringLiteral("peak_time"), QStringLiteral("rms"), QStringLiteral("damping_from_overshoot") };
}

Diagnostics checkTransientMetrics(
    const Experiment& experiment, const ExperimentResult& result, const params::ParameterTable& parameters)
{
    Diagnostics diagnostics;
    for (const MetricSpec& spec : experiment.metrics) {
        const Subject where
            = Subject::experiment(experiment.name, QStringLiteral("metric '%1'").arg(spec.name));
        if (auto prepared = prepare(spec, result, parameters, where, diagnostics); !prepared)
            diagnostics.append(prepared.errors());
    }
    return diagnostics;
}

Diagnostics computeTransientMetrics(
    const Experiment& experiment, ExperimentResult& result, const params::ParameterTable& parameters)
{
    Diagnostics diagnostics;
    for (const MetricSpec& spec : experiment.metrics) {
        const Subject where
            = Subject::experiment(experiment.name, QStringLiteral("metric '%1'").arg(spec.name));
        Diagnostics optionWarnings; // reported by checkTransientMetrics
        auto prepared = prepare(spec, result, parameters, where, optionWarnings);
        if (!prepared) {
            diagnostics.append(prepared.errors());
            continue;
        }
        const OutputColumn& column = *prepared->column;
        std::vector<double> si(column.values.size());
        for (std::size_t i = 0; i < si.size(); ++i)
            si[i] = column.values[i] * column.scale;
        const Trace trace = cutWindow(result.independent, si, spec.from, spec.to);
        if (trace.t.empty()) {
            diagnostics.error(where,
                QStringLiteral("no samples in the window from %1 s to %2 s (the result spans %3 s to %4 s)")
                    .arg(spec.from)
                    .arg(spec.to)
                    .arg(result.independent.front())
                    .arg(result.independent.back()));
            continue;
        }
        const QString unit = siUnitOf(column);
        const QString& kind = spec.kind;
        Result<double> value = 0.0;
        QString valueUnit = unit;
        QString displayUnit = column.unit; // a value of the output itself reads in the output's unit
        if (kind == QLatin1String("stroke"))
            value = stroke(trace);
        else if (kind == QLatin1String("max"))
            value = maximum(trace);
        else if (kind == QLatin1String("min"))
            value = minimum(trace);
        else if (kind == QLatin1String("final"))
            value = finalValue(trace);
        else if (kind == QLatin1String("rms"))
            value = rms(trace);
        else if (kind == QLatin1String("overshoot")) {
            value = overshootPercent(trace);
            valueUnit = QStringLiteral("%");
            displayUnit.clear();
        } else if (kind == QLatin1String("settling_time")) {
            value = settlingTime(trace, prepared->band);
            valueUnit = QStringLiteral("s");
            displayUnit.clear();
        } else if (kind == QLatin1String("rise_time")) {
            value = riseTime(trace);
            valueUnit = QStringLiteral("s");
            displayUnit.clear();
        } else if (kind == QLatin1String("peak_time")) {
            value = peakTime(trace);
            valueUnit = QStringLiteral("s");
            displayUnit.clear();
        } else if (kind == QLatin1String("damping_from_overshoot")) {
            auto overshoot = prepared->measuredOvershoot
                ? Result<double>(100.0 * *prepared->measuredOvershoot)
                : overshootPercent(trace);
            value = overshoot ? dampingFromOvershoot(overshoot.value()) : overshoot;
            valueUnit = QStringLiteral("1");
            displayUnit.clear();
        }
        if (!value) {
            for (const auto& d : value.errors())
                diagnostics.error(where, QStringLiteral("output '%1': %2").arg(spec.output, d.message));
            continue;
        }
        result.metrics.set(
            { .name = spec.name, .value = value.value(), .unit = valueUnit, .displayUnit = displayUnit });
        if (kind == QLatin1String("damping_from_overshoot") && prepared->stiffness && prepared->mass)
            result.metrics.set({ .name = spec.name + QStringLiteral("_b"),
                .value = 2.0 * value.value() * std::sqrt(*prepared->stiffness * *prepared->mass),
                .unit = prepared->bUnit });
    }
    return diagnostics;
}

} // namespace paynter::analysis
