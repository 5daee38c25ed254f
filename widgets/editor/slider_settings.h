#pragma once
// The parameter sliders a project keeps in its ui section ("sliders": one entry per slider,
// {"parameter", "min", "max", "log"}), and the arithmetic of a slider: where a value sits
// on its track (linearly, or by the logarithm for ranges over decades) and the text a value
// is written with, as few digits as tell one step of the track from the next, so that the
// live override, the label and the edit made on release are the same number.
#include <QJsonObject>
#include <QString>

#include <optional>
#include <vector>

namespace paynter::widgets {

struct SliderSetting {
    QString parameter; // as overrides name it: "t_h", or "C1.C" for an element's parameter
    double minimum = 0.0;
    double maximum = 1.0;
    bool logScale = false;
    bool operator==(const SliderSetting&) const = default;

    static constexpr int kSteps = 1000; // positions of the track

    // +-50 % of the value (0 .. 1 for a zero value), linear.
    static SliderSetting around(const QString& parameter, double value);
    // A log scale needs a range above zero; a range needs minimum < maximum.
    bool isValid() const;
    double valueAt(int position) const; // position 0 .. kSteps
    int positionOf(double value) const; // clamped to the track
    // `value` written with the digits that one step of the track needs.
    QString text(double value) const;
};

// The number a plain numeric expression ("0.8", "-2e-3") stands for; nothing for formulas.
std::optional<double> plainNumber(const QString& expression);

std::vector<SliderSetting> slidersOf(const QJsonObject& ui);
// `ui` with its "sliders" replaced (removed when there are none); other keys stay as they are.
QJsonObject withSliders(QJsonObject ui, const std::vector<SliderSetting>& sliders);

// `ui` with its sliders following a rename: of a global parameter (`element` false: the
// slider named `from`), or of an element (its parameters' sliders, "from.X").
QJsonObject withRenamedSliders(const QJsonObject& ui, const QString& from, const QString& to, bool element);

} // namespace paynter::widgets
