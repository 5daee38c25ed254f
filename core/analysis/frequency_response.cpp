#include "core/analysis/frequency_response.h"

#include "core/analysis/table_expression.h"

#include <QJsonArray>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace paynter::analysis {

FrequencyGridSettings readFrequencyGrid(SettingsReader& reader)
{
    FrequencyGridSettings grid;
    // A bound is a number or an expression over the parameters, evaluated once the model is built.
    if (reader.value(QStringLiteral("fmin")).isString())
        grid.fminExpression = reader.expression(QStringLiteral("fmin"));
    else if (reader.has(QStringLiteral("fmin")))
        grid.fmin = reader.positiveNumber(QStringLiteral("fmin"), 1.0);
    if (reader.value(QStringLiteral("fmax")).isString())
        grid.fmaxExpression = reader.expression(QStringLiteral("fmax"));
    else if (reader.has(QStringLiteral("fmax")))
        grid.fmax = reader.positiveNumber(QStringLiteral("fmax"), 100.0);
    grid.points = reader.integer(QStringLiteral("points"), grid.points, 2);
    grid.log = reader.boolean(QStringLiteral("log"), grid.log);
    if (reader.has(QStringLiteral("frequencies"))) {
        const QJsonValue value = reader.value(QStringLiteral("frequencies"));
        const QJsonArray list = value.toArray();
        if (!value.isArray() || list.isEmpty())
            reader.error(QStringLiteral("frequencies"),
                QStringLiteral("expected a list of frequencies in Hz, e.g. [10, 100, 1000]"));
        for (qsizetype i = 0; i < list.size(); ++i) {
            const double f = list[i].toDouble(-1.0);
            if (!list[i].isDouble() || !(f > 0.0) || !std::isfinite(f)) {
                reader.error(QStringLiteral("frequencies[%1]").arg(i),
                    QStringLiteral("expected a frequency above 0 Hz"));
            } else if (!grid.frequencies.empty() && !(f > grid.frequencies.back())) {
                reader.error(QStringLiteral("frequencies[%1]").arg(i),
                    QStringLiteral("%1 Hz does not increase (the one before is %2 Hz)")
                        .arg(f)
                        .arg(grid.frequencies.back()));
            } else {
                grid.frequencies.push_back(f);
            }
        }
    }
    return grid;
}

Diagnostics evaluateGridBounds(
    FrequencyGridSettings& grid, const params::ParameterTable& table, const Subject& where)
{
    Diagnostics errors;
    const auto evaluate = [&](const QString& expression, const char* key, std::optional<double>& bound) {
        if (expression.isEmpty())
            return;
        const Subject setting = where.at(QStringLiteral("analysis.") + QLatin1String(key));
        auto value = evaluateOverTable(table, expression, setting);
        if (!value)
            errors.append(value.errors());
        else if (!(value.value() > 0.0) || !std::isfinite(value.value()))
            errors.error(setting,
                QStringLiteral("'%1' is %2 Hz; a frequency must be above 0")
                    .arg(expression)
                    .arg(value.value()));
        else
            bound = value.value();
    };
    evaluate(grid.fminExpression, "fmin", grid.fmin);
    evaluate(grid.fmaxExpression, "fmax", grid.fmax);
    return errors;
}

std::vector<kinds::SettingField> frequencyGridSettings(const QString& fminDefault, const QString& fmaxDefault)
{
    using kinds::SettingType;
    return {
        { .key = "fmin",
            .type = SettingType::Number,
            .help = "lowest frequency of the grid",
            .defaultText = fminDefault,
            .expression = true,
            .unit = "Hz",
            .minimum = 0.0 },
        { .key = "fmax",
            .type = SettingType::Number,
            .help = "highest frequency of the grid",
            .defaultText = fmaxDefault,
            .expression = true,
            .unit = "Hz",
            .minimum = 0.0 },
        { .key = "points",
            .type = SettingType::Integer,
            .help = "number of grid points",
            .defaultText = "200",
            .minimum = 2 },
        { .key = "log",
            .type = SettingType::Boolean,
            .help = "logarithmic grid (else evenly spaced)",
            .defaultText = "true" },
        { .key = "frequencies",
            .type = SettingType::NumberList,
            .help = "explicit frequencies in Hz, increasing, in place of the grid (fmin, fmax, points, log "
                    "are then unused)",
            .defaultText = "the grid",
            .unit = "Hz" },
    };
}

Result<std::vector<double>> frequencyPoints(
    const FrequencyGridSettings& grid, double fmin, double fmax, const Subject& where)
{
    if (!grid.frequencies.empty())
        return grid.frequencies;
    return frequencyGrid(grid.fmin.value_or(fmin), grid.fmax.value_or(fmax), grid.points, grid.log, where);
}

Result<std::vector<double>> frequencyGrid(
    double fmin, double fmax, int points, bool log, const Subject& where)
{
    if (!(fmin < fmax))
        return Result<std::vector<double>>::failure(where,
            QStringLiteral("the frequency grid is empty: fmin = %1 Hz is not below fmax = %2 Hz")
                .arg(fmin)
                .arg(fmax));
    if (log && !(fmin > 0.0))
        return Result<std::vector<double>>::failure(
            where, QStringLiteral("a logarithmic frequency grid needs fmin > 0, got %1 Hz").arg(fmin));
    std::vector<double> f(static_cast<std::size_t>(points));
    for (int i = 0; i < points; ++i) {
        const double u = static_cast<double>(i) / (points - 1);
        f[static_cast<std::size_t>(i)] = log ? fmin * std::pow(fmax / fmin, u) : fmin + u * (fmax - fmin);
    }
    f.back() = fmax; // exact end point whatever the rounding of pow
    return f;
}

std::vector<double> unwrappedPhaseDegrees(const std::vector<Complex>& h)
{
    std::vector<double> phase(h.size());
    double previous = 0.0;
    for (std::size_t i = 0; i < h.size(); ++i) {
        double p = std::arg(h[i]) * 180.0 / std::numbers::pi;
        if (i > 0) {
            p += 360.0 * std::round((previous - p) / 360.0);
        }
        phase[i] = p;
        previous = p;
    }
    return phase;
}

Peak findPeak(const std::vector<double>& frequencies, const std::vector<Complex>& h, bool logGrid,
    const std::function<Complex(double)>& evaluate)
{
    Peak peak;
    if (h.empty())
        return peak;
    std::size_t best = 0;
    for (std::size_t i = 1; i < h.size(); ++i)
        if (std::abs(h[i]) > std::abs(h[best]))
            best = i;
    peak.frequency = frequencies[best];
    peak.magnitude = std::abs(h[best]);
    peak.interior = best > 0 && best + 1 < h.size();
    if (!peak.interior || !evaluate)
        return peak;
    // Golden-section search for the maximum of |H| between the neighbours of the best
    // grid point; |H| is unimodal there when the grid resolves the peak at all.
    const auto toU = [&](double f) { return logGrid ? std::log(f) : f; };
    const auto toF = [&](double u) { return logGrid ? std::exp(u) : u; };
    const auto g = [&](double u) { return std::abs(evaluate(toF(u))); };
    double a = toU(frequencies[best - 1]);
    double b = toU(frequencies[best + 1]);
    const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;
    double c = b - ratio * (b - a);
    double d = a + ratio * (b - a);
    double gc = g(c);
    double gd = g(d);
    for (int iteration = 0; iteration < 80 && std::abs(b - a) > 1e-12 * std::max(1.0, std::abs(a));
         ++iteration) {
        if (gc > gd) {
            b = d;
            d = c;
            gd = gc;
            c = b - ratio * (b - a);
            gc = g(c);
        } else {
            a = c;
            c = d;
            gc = gd;
            d = a + ratio * (b - a);
            gd = g(d);
        }
    }
    const double u = 0.5 * (a + b);
    const double refined = g(u);
    if (refined >= peak.magnitude) {
        peak.frequency = toF(u);
        peak.magnitude = refined;
    }
    return peak;
}

void appendResponseColumns(ExperimentResult& result, const FrequencyResponse& response, bool severalInputs)
{
    const QString label
        = severalInputs ? response.output + QLatin1Char('/') + response.input : response.output;
    OutputColumn magnitude { label + QStringLiteral(" |H|"), response.magnitudeUnit,
        1.0 / response.displayScale, {} };
    OutputColumn decibel { label + QStringLiteral(" dB"), QStringLiteral("dB"), 1.0, {} };
    OutputColumn phase { label + QStringLiteral(" phase"), QStringLiteral("deg"), 1.0,
        unwrappedPhaseDegrees(response.h) };
    for (const Complex& value : response.h) {
        const double m = std::abs(value) * response.displayScale;
        magnitude.values.push_back(m);
        decibel.values.push_back(20.0 * std::log10(m));
    }
    result.columns.push_back(std::move(magnitude));
    result.columns.push_back(std::move(decibel));
    result.columns.push_back(std::move(phase));
}

Metric magnitudeMetric(const QString& name, double magnitude, const FrequencyResponse& response)
{
    return {
        .name = name, .value = magnitude, .unit = response.siUnit, .displayUnit = response.magnitudeUnit
    };
}

} // namespace paynter::analysis
