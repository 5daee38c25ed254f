#include "core/analysis/metric_derivative.h"

#include "core/analysis/metrics.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace paynter::analysis {

namespace {

    MetricDerivative none(const QString& reason)
    {
        return { std::nullopt, reason };
    }

    std::size_t indexOf(const std::vector<double>& y, std::vector<double>::const_iterator it)
    {
        return static_cast<std::size_t>(it - y.begin());
    }

    // d/dp of the crossing time of metrics.cpp: t[i-1] + clamp((L - y0)/(y1 - y0), 0, 1) dt.
    double crossingDerivative(const Trace& trace, const Trace& d, std::size_t i, double level, double dLevel)
    {
        if (i == 0)
            return 0.0;
        const double y0 = trace.y[i - 1], y1 = trace.y[i];
        if (y1 == y0)
            return 0.0; // the fraction is the constant 1 there
        const double fraction = (level - y0) / (y1 - y0);
        if (fraction < 0.0 || fraction > 1.0)
            return 0.0; // clamped: flat
        const double dy0 = d.y[i - 1], dy1 = d.y[i];
        const double dFraction
            = ((dLevel - dy0) * (y1 - y0) - (level - y0) * (dy1 - dy0)) / ((y1 - y0) * (y1 - y0));
        return dFraction * (trace.t[i] - trace.t[i - 1]);
    }

    std::optional<double> overshootDerivative(const Trace& trace, const Trace& d, double& overshoot)
    {
        const double step = trace.y.back() - trace.y.front();
        if (trace.y.size() < 2 || !(std::abs(step) > 0.0))
            return std::nullopt;
        const std::size_t peak = peakIndex(trace);
        const double rise = trace.y[peak] - trace.y.back();
        const double dRise = d.y[peak] - d.y.back();
        const double dStep = d.y.back() - d.y.front();
        overshoot = 100.0 * rise / step;
        return 100.0 * (dRise * step - rise * dStep) / (step * step);
    }

} // namespace

QString metricDerivativeObstacle(const MetricSpec& spec)
{
    const QString& kind = spec.kind;
    if (kind == QLatin1String("peak_time"))
        return QStringLiteral("peak_time is the time of a sample, piecewise constant in the parameters");
    if (kind == QLatin1String("settling_time"))
        return QStringLiteral("settling_time is not differentiated from sensitivities");
    if (kind == QLatin1String("damping_from_overshoot")
        && spec.options.contains(QStringLiteral("measured_overshoot")))
        return QStringLiteral("it is computed from a measured overshoot, not from the outputs");
    const QStringList exact { QStringLiteral("stroke"), QStringLiteral("max"), QStringLiteral("min"),
        QStringLiteral("final"), QStringLiteral("rms"), QStringLiteral("overshoot"),
        QStringLiteral("rise_time"), QStringLiteral("damping_from_overshoot") };
    if (!exact.contains(kind))
        return QStringLiteral("metric kind '%1' is not differentiated from sensitivities").arg(kind);
    return QString();
}

MetricDerivative metricDerivative(const MetricSpec& spec, const std::vector<double>& t,
    const std::vector<double>& y, const std::vector<double>& dy)
{
    if (const QString obstacle = metricDerivativeObstacle(spec); !obstacle.isEmpty())
        return none(obstacle);
    const Trace trace = cutWindow(t, y, spec.from, spec.to);
    const Trace d = cutWindow(t, dy, spec.from, spec.to);
    if (trace.y.empty() || d.y.size() != trace.y.size())
        return none(QStringLiteral("no samples in the window"));
    const QString& kind = spec.kind;
    const auto& v = trace.y;
    const std::size_t maxIndex = indexOf(v, std::max_element(v.begin(), v.end()));
    const std::size_t minIndex = indexOf(v, std::min_element(v.begin(), v.end()));
    if (kind == QLatin1String("max"))
        return { d.y[maxIndex], {} };
    if (kind == QLatin1String("min"))
        return { d.y[minIndex], {} };
    if (kind == QLatin1String("stroke"))
        return { d.y[maxIndex] - d.y[minIndex], {} };
    if (kind == QLatin1String("final"))
        return { d.y.back(), {} };
    if (kind == QLatin1String("rms")) {
        const double duration = trace.t.back() - trace.t.front();
        if (v.size() == 1 || !(duration > 0.0))
            return v.front() == 0.0 ? none(QStringLiteral("|y| is not differentiable at 0"))
                                    : MetricDerivative { std::copysign(1.0, v.front()) * d.y.front(), {} };
        double integral = 0.0, dIntegral = 0.0;
        for (std::size_t i = 1; i < v.size(); ++i) {
            const double dt = trace.t[i] - trace.t[i - 1];
            integral += 0.5 * (v[i - 1] * v[i - 1] + v[i] * v[i]) * dt;
            dIntegral += (v[i - 1] * d.y[i - 1] + v[i] * d.y[i]) * dt;
        }
        const double value = std::sqrt(integral / duration);
        if (!(value > 0.0))
            return none(QStringLiteral("the rms is 0, where its derivative is not defined"));
        return { dIntegral / (2.0 * duration * value), {} };
    }
    double overshoot = 0.0;
    if (kind == QLatin1String("overshoot")) {
        const auto derivative = overshootDerivative(trace, d, overshoot);
        return derivative ? MetricDerivative { *derivative, {} }
                          : none(QStringLiteral("there is no step in the window"));
    }
    if (kind == QLatin1String("damping_from_overshoot")) {
        // xi = -l / sqrt(pi^2 + l^2), l = ln(Mp): dxi/dl = -pi^2 / (pi^2 + l^2)^(3/2).
        const auto derivative = overshootDerivative(trace, d, overshoot);
        const double mp = overshoot / 100.0;
        if (!derivative || !(mp > 0.0 && mp <= 1.0))
            return none(QStringLiteral("the overshoot is outside (0, 100] %"));
        const double l = std::log(mp);
        const double pi2 = std::numbers::pi * std::numbers::pi;
        return { -pi2 / std::pow(pi2 + l * l, 1.5) * (*derivative / 100.0) / mp, {} };
    }
    // rise_time: the 10 % and 90 % crossings of the step from initial to final.
    const double step = v.back() - v.front();
    if (v.size() < 2 || !(std::abs(step) > 0.0))
        return none(QStringLiteral("there is no step in the window"));
    const double dStep = d.y.back() - d.y.front();
    const double lowLevel = v.front() + 0.1 * step, highLevel = v.front() + 0.9 * step;
    const auto low = firstReaching(trace, lowLevel, 0);
    const auto high = low ? firstReaching(trace, highLevel, *low) : std::nullopt;
    if (!low || !high)
        return none(QStringLiteral("the signal does not cross 10 % and 90 % of the step"));
    return { crossingDerivative(trace, d, *high, highLevel, d.y.front() + 0.9 * dStep)
            - crossingDerivative(trace, d, *low, lowLevel, d.y.front() + 0.1 * dStep),
        {} };
}

} // namespace paynter::analysis
