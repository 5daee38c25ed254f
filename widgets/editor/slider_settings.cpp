#include "widgets/editor/slider_settings.h"

#include <QJsonArray>

#include <algorithm>
#include <cmath>

namespace paynter::widgets {

namespace {
    const QString kSliders = QStringLiteral("sliders");

    // 1.5 * 0.8 is 1.2000000000000002 in doubles; the range is kept as a person would write it.
    double rounded(double value)
    {
        return QString::number(value, 'g', 12).toDouble();
    }
}

SliderSetting SliderSetting::around(const QString& parameter, double value)
{
    if (value == 0.0)
        return { parameter, 0.0, 1.0, false };
    const double a = rounded(0.5 * value), b = rounded(1.5 * value);
    return { parameter, std::min(a, b), std::max(a, b), false };
}

bool SliderSetting::isValid() const
{
    return std::isfinite(minimum) && std::isfinite(maximum) && minimum < maximum
        && (!logScale || minimum > 0.0);
}

double SliderSetting::valueAt(int position) const
{
    const double f = std::clamp(position, 0, kSteps) / static_cast<double>(kSteps);
    if (position >= kSteps)
        return maximum; // exactly, not by rounding
    if (logScale)
        return minimum * std::pow(maximum / minimum, f);
    return minimum + f * (maximum - minimum);
}

int SliderSetting::positionOf(double value) const
{
    double f = 0.0;
    if (logScale)
        f = value > 0.0 ? std::log(value / minimum) / std::log(maximum / minimum) : 0.0;
    else
        f = (value - minimum) / (maximum - minimum);
    if (!std::isfinite(f))
        return 0;
    return static_cast<int>(std::lround(std::clamp(f, 0.0, 1.0) * kSteps));
}

QString SliderSetting::text(double value) const
{
    if (value == 0.0)
        return QStringLiteral("0");
    // One step of the track near `value`, and enough significant digits to resolve it.
    const double step
        = logScale ? std::abs(value) * std::log(maximum / minimum) / kSteps : (maximum - minimum) / kSteps;
    const int digits = static_cast<int>(std::ceil(std::log10(std::abs(value) / step))) + 1;
    return QString::number(value, 'g', std::clamp(digits, 3, 15));
}

std::optional<double> plainNumber(const QString& expression)
{
    bool ok = false;
    const double value = expression.trimmed().toDouble(&ok);
    if (!ok || !std::isfinite(value))
        return std::nullopt;
    return value;
}

std::vector<SliderSetting> slidersOf(const QJsonObject& ui)
{
    std::vector<SliderSetting> sliders;
    for (const QJsonValue& entry : ui.value(kSliders).toArray()) {
        const QJsonObject o = entry.toObject();
        SliderSetting s { o.value(QStringLiteral("parameter")).toString(),
            o.value(QStringLiteral("min")).toDouble(), o.value(QStringLiteral("max")).toDouble(),
            o.value(QStringLiteral("log")).toBool() };
        // An entry edited by hand into nonsense is left out rather than shown broken.
        if (!s.parameter.isEmpty() && s.isValid())
            sliders.push_back(std::move(s));
    }
    return sliders;
}

QJsonObject withSliders(QJsonObject ui, const std::vector<SliderSetting>& sliders)
{
    if (sliders.empty()) {
        ui.remove(kSliders);
        return ui;
    }
    QJsonArray entries;
    for (const SliderSetting& s : sliders)
        entries.append(
            QJsonObject { { QStringLiteral("parameter"), s.parameter }, { QStringLiteral("min"), s.minimum },
                { QStringLiteral("max"), s.maximum }, { QStringLiteral("log"), s.logScale } });
    ui.insert(kSliders, entries);
    return ui;
}

QJsonObject withRenamedSliders(const QJsonObject& ui, const QString& from, const QString& to, bool element)
{
    if (!ui.contains(kSliders))
        return ui;
    std::vector<SliderSetting> sliders = slidersOf(ui);
    const QString prefix = from + QLatin1Char('.');
    for (SliderSetting& s : sliders) {
        if (!element && s.parameter == from)
            s.parameter = to;
        else if (element && s.parameter.startsWith(prefix))
            s.parameter = to + QLatin1Char('.') + s.parameter.mid(prefix.size());
    }
    return withSliders(ui, sliders);
}

} // namespace paynter::widgets
