#pragma once
// Physical dimensions and units. A Dimension is the exponent vector over the SI base
// dimensions; a Unit is a scale to SI plus a dimension. Dimension algebra is constexpr so
// it can be checked with static_assert.
#include "core/util/result.h"

#include <QString>
#include <QStringView>

#include <array>

namespace paynter::units {

enum class Base : int { Mass = 0, Length, Time, Current, Temperature, Amount, Luminosity, Count };

struct Dimension {
    std::array<int, static_cast<int>(Base::Count)> exponents {};

    constexpr bool operator==(const Dimension&) const = default;
    constexpr bool isDimensionless() const
    {
        for (int e : exponents)
            if (e != 0)
                return false;
        return true;
    }
    constexpr Dimension operator*(const Dimension& o) const
    {
        Dimension r;
        for (std::size_t i = 0; i < exponents.size(); ++i)
            r.exponents[i] = exponents[i] + o.exponents[i];
        return r;
    }
    constexpr Dimension operator/(const Dimension& o) const
    {
        Dimension r;
        for (std::size_t i = 0; i < exponents.size(); ++i)
            r.exponents[i] = exponents[i] - o.exponents[i];
        return r;
    }
    constexpr Dimension power(int n) const
    {
        Dimension r;
        for (std::size_t i = 0; i < exponents.size(); ++i)
            r.exponents[i] = exponents[i] * n;
        return r;
    }
    static constexpr Dimension of(Base b, int exponent = 1)
    {
        Dimension d;
        d.exponents[static_cast<int>(b)] = exponent;
        return d;
    }
};

namespace dim {
    constexpr Dimension none {};
    constexpr Dimension mass = Dimension::of(Base::Mass);
    constexpr Dimension length = Dimension::of(Base::Length);
    constexpr Dimension time = Dimension::of(Base::Time);
    constexpr Dimension current = Dimension::of(Base::Current);
    constexpr Dimension temperature = Dimension::of(Base::Temperature);
    constexpr Dimension force = mass * length / time.power(2);
    constexpr Dimension velocity = length / time;
    constexpr Dimension energy = force * length;
    constexpr Dimension power = energy / time;
    constexpr Dimension voltage = power / current;
    constexpr Dimension charge = current * time;
} // namespace dim

struct Unit {
    double scale = 1.0; // SI value = scale * value in this unit (offset units like degC are refused)
    Dimension dimension {};
};

// Parses "N/um", "N*s/m", "kg/m^3", "GPa", "uF", "mrad", "Ohm", "N.m", "m/s^2", "1", ""
// (dimensionless), "%" (0.01). Prefixes y..Y with u for micro. Errors name the token.
Result<Unit> parse(QStringView text);

// "kg*m/s^2"-style text of a dimension in base units, or a recognised derived name
// ("N", "V", "m/N", ...) where one fits exactly; "1" for dimensionless.
QString format(const Dimension& d);

// Like format(), but a dimension without a name of its own is written as a ratio or
// product of two named ones where one fits ("V/N" rather than "m/(s*A)"), for messages.
QString describe(const Dimension& d);

// The SI unit text a result carries (a metric's, an output's SI unit): a name where the
// dimension has one ("N", "rad/s", "1"), else a ratio or product of two named ones
// ("m/V", not "s^3*A/(kg*m)"), else base units. Parses back to the same dimension.
QString resultText(const Dimension& d);

} // namespace paynter::units
