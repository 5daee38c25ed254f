#include "core/units/unit.h"

#include <QStringList>

#include <charconv>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>

namespace paynter::units {

namespace {

    constexpr Dimension kMass = dim::mass, kLength = dim::length, kTime = dim::time, kCurrent = dim::current;
    constexpr Dimension kResistance = dim::voltage / dim::current;

    struct NamedUnit {
        const char16_t* symbol;
        double scale;
        Dimension dimension;
        bool takesPrefix;
    };

    // Symbols as written. Grams are the prefixable mass unit so that "kg" and "mg" come out
    // of the prefix rule; "h" is the hour and "min" the minute (exact matches win before
    // prefixes, see lookUp()).
    constexpr NamedUnit kUnits[] = {
        { u"m", 1.0, kLength, true },
        { u"g", 1e-3, kMass, true },
        { u"s", 1.0, kTime, true },
        { u"A", 1.0, kCurrent, true },
        { u"K", 1.0, dim::temperature, true },
        { u"mol", 1.0, Dimension::of(Base::Amount), true },
        { u"cd", 1.0, Dimension::of(Base::Luminosity), true },
        { u"N", 1.0, dim::force, true },
        { u"Pa", 1.0, dim::force / kLength.power(2), true },
        { u"J", 1.0, dim::energy, true },
        { u"W", 1.0, dim::power, true },
        { u"V", 1.0, dim::voltage, true },
        { u"C", 1.0, dim::charge, true },
        { u"F", 1.0, dim::charge / dim::voltage, true },
        { u"Ohm", 1.0, kResistance, true },
        { u"ohm", 1.0, kResistance, true },
        { u"\u03a9", 1.0, kResistance, true }, // Greek capital omega
        { u"\u2126", 1.0, kResistance, true }, // ohm sign
        { u"S", 1.0, dim::none / kResistance, true },
        { u"H", 1.0, dim::voltage* kTime / kCurrent, true },
        { u"Wb", 1.0, dim::voltage* kTime, true },
        { u"T", 1.0, dim::voltage* kTime / kLength.power(2), true },
        { u"Hz", 1.0, dim::none / kTime, true },
        { u"rad", 1.0, dim::none, true },
        { u"sr", 1.0, dim::none, true },
        { u"deg", std::numbers::pi / 180.0, dim::none, false },
        { u"min", 60.0, kTime, false },
        { u"h", 3600.0, kTime, false },
        { u"l", 1e-3, kLength.power(3), true },
        { u"L", 1e-3, kLength.power(3), true },
        { u"bar", 1e5, dim::force / kLength.power(2), true },
        { u"%", 0.01, dim::none, false },
    };

    struct Prefix {
        const char16_t* symbol;
        double scale;
    };

    // "da" precedes "d" so that "dam" is a decametre.
    constexpr Prefix kPrefixes[] = {
        { u"da", 1e1 },
        { u"y", 1e-24 },
        { u"z", 1e-21 },
        { u"a", 1e-18 },
        { u"f", 1e-15 },
        { u"p", 1e-12 },
        { u"n", 1e-9 },
        { u"u", 1e-6 },
        { u"\u00b5", 1e-6 }, // micro sign
        { u"\u03bc", 1e-6 }, // Greek small mu
        { u"m", 1e-3 },
        { u"c", 1e-2 },
        { u"d", 1e-1 },
        { u"h", 1e2 },
        { u"k", 1e3 },
        { u"M", 1e6 },
        { u"G", 1e9 },
        { u"T", 1e12 },
        { u"P", 1e15 },
        { u"E", 1e18 },
        { u"Z", 1e21 },
        { u"Y", 1e24 },
    };

    const NamedUnit* exactUnit(QStringView word)
    {
        for (const auto& unit : kUnits)
            if (word == QStringView(unit.symbol))
                return &unit;
        return nullptr;
    }

    // Exact symbols first ("Pa", "min", "cd", "T", "h"), then prefix + prefixable symbol.
    std::optional<Unit> lookUp(QStringView word)
    {
        if (const NamedUnit* unit = exactUnit(word))
            return Unit { unit->scale, unit->dimension };
        for (const auto& prefix : kPrefixes) {
            const QStringView prefixText(prefix.symbol);
            if (word.size() <= prefixText.size() || !word.startsWith(prefixText))
                continue;
            const NamedUnit* unit = exactUnit(word.mid(prefixText.size()));
            if (unit && unit->takesPrefix)
                return Unit { prefix.scale * unit->scale, unit->dimension };
        }
        return std::nullopt;
    }

    bool isWordChar(QChar c)
    {
        return c.isLetter() || c == u'%' || c == QChar(0x2126);
    }

    Unit multiply(const Unit& a, const Unit& b)
    {
        return { a.scale * b.scale, a.dimension * b.dimension };
    }
    Unit divide(const Unit& a, const Unit& b)
    {
        return { a.scale / b.scale, a.dimension / b.dimension };
    }

    // product := factor (('*' | '.' | '·' | '/' | space) factor)*, left-associative, so
    // "N*s/m" is (N*s)/m and "W/m/K" is W/(m*K); factor := primary ('^' integer)?;
    // primary := word | number | '(' product ')'.
    class UnitParser {
    public:
        explicit UnitParser(QStringView text)
            : m_text(text)
        {
        }

        Result<Unit> run()
        {
            std::optional<Unit> unit = product(0);
            if (unit) {
                skipSpace();
                if (!atEnd())
                    fail(QStringLiteral("unexpected '%1'").arg(m_text[m_pos]));
            }
            if (!m_error.isEmpty())
                return Result<Unit>::failure(QString(), m_error);
            if (!std::isfinite(unit->scale) || unit->scale == 0.0)
                return Result<Unit>::failure(
                    QString(), QStringLiteral("unit scale out of range in '%1'").arg(m_text));
            // Products can pile up exponents that no single '^' may write ("m m m ..."); a
            // unit must stay writable, so the same bound holds for the whole dimension.
            for (const int e : unit->dimension.exponents)
                if (e > kMaxExponent || e < -kMaxExponent)
                    return Result<Unit>::failure(
                        QString(), QStringLiteral("exponent %1 is out of range in '%2'").arg(e).arg(m_text));
            return *unit;
        }

    private:
        static constexpr int kMaxNesting = 20;
        static constexpr int kMaxExponent = 99;

        bool atEnd() const { return m_pos >= m_text.size(); }
        QChar peek() const { return atEnd() ? QChar() : m_text[m_pos]; }
        void skipSpace()
        {
            while (!atEnd() && peek().isSpace())
                ++m_pos;
        }
        std::nullopt_t fail(const QString& message)
        {
            if (m_error.isEmpty())
                m_error = QStringLiteral("%1 in '%2'").arg(message, m_text);
            return std::nullopt;
        }

        std::optional<Unit> product(int nesting)
        {
            if (nesting > kMaxNesting)
                return fail(QStringLiteral("too many nested parentheses"));
            std::optional<Unit> result = factor(nesting);
            while (result) {
                const qsizetype before = m_pos;
                skipSpace();
                const QChar c = peek();
                const bool spaced = m_pos > before;
                bool dividing = false;
                if (c == u'/') {
                    dividing = true;
                    ++m_pos;
                } else if (c == u'*' || c == u'.' || c == QChar(0x00b7)) {
                    ++m_pos;
                } else if (!(spaced && (isWordChar(c) || c == u'('))) { // "N m" multiplies too
                    break;
                }
                std::optional<Unit> next = factor(nesting);
                if (!next)
                    return std::nullopt;
                result = dividing ? divide(*result, *next) : multiply(*result, *next);
            }
            return result;
        }

        std::optional<Unit> factor(int nesting)
        {
            std::optional<Unit> base = primary(nesting);
            if (!base)
                return std::nullopt;
            const qsizetype afterBase = m_pos;
            skipSpace();
            if (peek() != u'^') {
                m_pos = afterBase; // a following space may mean multiplication ("N m")
                return base;
            }
            ++m_pos;
            skipSpace();
            const bool bracketed = peek() == u'(';
            if (bracketed)
                ++m_pos;
            const qsizetype start = m_pos;
            if (peek() == u'-' || peek() == u'+')
                ++m_pos;
            while (peek().isDigit())
                ++m_pos;
            const QStringView digits = m_text.mid(start, m_pos - start);
            bool ok = false;
            const int exponent = digits.toInt(&ok);
            if (!ok || peek() == u'.')
                return fail(QStringLiteral("the exponent after '^' must be an integer"));
            if (bracketed) {
                if (peek() != u')')
                    return fail(QStringLiteral("expected ')' after the exponent"));
                ++m_pos;
            }
            // Not std::abs: it overflows for the most negative int, which "^-2147483648" gives.
            if (exponent > kMaxExponent || exponent < -kMaxExponent)
                return fail(QStringLiteral("exponent %1 is out of range").arg(exponent));
            return Unit { std::pow(base->scale, exponent), base->dimension.power(exponent) };
        }

        std::optional<Unit> primary(int nesting)
        {
            skipSpace();
            if (atEnd())
                return fail(m_pos == 0
                        ? QStringLiteral("expected a unit")
                        : QStringLiteral("expected a unit after '%1'").arg(m_text.left(m_pos).trimmed()));
            const QChar c = peek();
            if (c == u'(') {
                ++m_pos;
                std::optional<Unit> inner = product(nesting + 1);
                if (!inner)
                    return std::nullopt;
                skipSpace();
                if (peek() != u')')
                    return fail(QStringLiteral("expected ')'"));
                ++m_pos;
                return inner;
            }
            if (c.isDigit())
                return numberFactor();
            if (isWordChar(c))
                return word();
            return fail(QStringLiteral("unexpected '%1'").arg(c));
        }

        // A plain number scales the unit: "1" is dimensionless, "1/s" a rate, "1000*m" km.
        std::optional<Unit> numberFactor()
        {
            const qsizetype start = m_pos;
            while (peek().isDigit() || peek() == u'.')
                ++m_pos;
            if ((peek() == u'e' || peek() == u'E') && m_pos + 1 < m_text.size()
                && (m_text[m_pos + 1].isDigit() || m_text[m_pos + 1] == u'-' || m_text[m_pos + 1] == u'+')) {
                m_pos += 2;
                while (peek().isDigit())
                    ++m_pos;
            }
            const std::string text = m_text.mid(start, m_pos - start).toLatin1().toStdString();
            double value = 0.0;
            const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
            if (error != std::errc() || end != text.data() + text.size())
                return fail(QStringLiteral("malformed number '%1'").arg(QString::fromStdString(text)));
            if (isWordChar(peek()))
                return fail(QStringLiteral("expected an operator between '%1' and '%2'")
                                .arg(QString::fromStdString(text))
                                .arg(peek()));
            return Unit { value, dim::none };
        }

        std::optional<Unit> word()
        {
            const qsizetype start = m_pos;
            // Digits directly after letters ("m2") belong to the word so the error names it.
            while (!atEnd() && (isWordChar(peek()) || peek().isDigit()))
                ++m_pos;
            const QStringView text = m_text.mid(start, m_pos - start);
            if (std::optional<Unit> unit = lookUp(text))
                return unit;
            if (text.startsWith(u"deg") && text.size() > 3)
                return fail(QStringLiteral("offset unit '%1' is not supported (use K, and differences in K)")
                                .arg(text));
            return fail(QStringLiteral("unknown unit '%1'").arg(text));
        }

        QStringView m_text;
        qsizetype m_pos = 0;
        QString m_error;
    };

    struct DerivedName {
        const char* text;
        Dimension dimension;
    };

    // One name per dimension: the first match wins. Energy and torque share a dimension
    // (J is shown); so do angular velocity and frequency (rad/s is shown, the rotational flow).
    constexpr DerivedName kDerivedNames[] = {
        { "kg", kMass },
        { "m", kLength },
        { "s", kTime },
        { "A", kCurrent },
        { "K", dim::temperature },
        { "mol", Dimension::of(Base::Amount) },
        { "cd", Dimension::of(Base::Luminosity) },
        { "N", dim::force },
        { "J", dim::energy },
        { "W", dim::power },
        { "V", dim::voltage },
        { "C", dim::charge },
        { "F", dim::charge / dim::voltage },
        { "Ohm", kResistance },
        { "S", dim::none / kResistance },
        { "H", dim::voltage* kTime / kCurrent },
        { "Wb", dim::voltage* kTime },
        { "T", dim::voltage* kTime / kLength.power(2) },
        { "Pa", dim::force / kLength.power(2) },
        { "rad/s", dim::none / kTime },
        { "m/s", dim::velocity },
        { "m/s^2", dim::velocity / kTime },
        { "N/m", dim::force / kLength },
        { "m/N", kLength / dim::force },
        { "N*s/m", dim::force* kTime / kLength },
        { "N*s", dim::force* kTime },
        { "N*m*s", dim::energy* kTime },
        { "kg*m^2", kMass* kLength.power(2) },
        { "m^2", kLength.power(2) },
        { "m^3", kLength.power(3) },
        { "m^3/s", kLength.power(3) / kTime },
        { "kg/m^3", kMass / kLength.power(3) },
        { "m^3/Pa", kLength.power(3) / (dim::force / kLength.power(2)) },
        { "Pa*s/m^3", dim::force / kLength.power(2) * kTime / kLength.power(3) },
        { "Pa*s^2/m^3", dim::force / kLength.power(2) * kTime.power(2) / kLength.power(3) },
        { "W/K", dim::power / dim::temperature },
        { "J/K", dim::energy / dim::temperature },
    };

    constexpr const char* kBaseSymbols[] = { "kg", "m", "s", "A", "K", "mol", "cd" };

    QString basePower(int baseIndex, int exponent)
    {
        const QString symbol = QLatin1String(kBaseSymbols[baseIndex]);
        return exponent == 1 ? symbol : QStringLiteral("%1^%2").arg(symbol).arg(exponent);
    }

} // namespace

Result<Unit> parse(QStringView text)
{
    if (text.trimmed().isEmpty() || text.trimmed() == QStringView(u"1"))
        return Unit {};
    return UnitParser(text).run();
}

QString describe(const Dimension& d)
{
    if (d == dim::none / dim::time)
        return QStringLiteral(
            "1/s"); // format() says rad/s, the rotational flow; out of context a rate is clearer
    for (const auto& derived : kDerivedNames)
        if (derived.dimension == d)
            return QLatin1String(derived.text);
    // Two base units read fine as they are ("1/m", "m^2/s").
    int bases = 0;
    for (int e : d.exponents)
        bases += e != 0 ? 1 : 0;
    if (bases <= 2)
        return format(d);
    // Simple names first, so that the pair found reads like what a person would write.
    constexpr const char* kSimple[]
        = { "N", "V", "A", "m", "s", "kg", "Pa", "W", "J", "K", "C", "m^2", "m^3" };
    const auto dimensionOf = [](const char* text) {
        for (const auto& derived : kDerivedNames)
            if (QLatin1String(derived.text) == QLatin1String(text))
                return derived.dimension;
        return Dimension {};
    };
    const auto wrapped = [](const char* text) {
        const QString s = QLatin1String(text);
        return s.contains(QLatin1Char('/')) || s.contains(QLatin1Char('*'))
            ? QLatin1Char('(') + s + QLatin1Char(')')
            : s;
    };
    for (const auto& denominator : kDerivedNames)
        if (dim::none / denominator.dimension == d)
            return QStringLiteral("1/") + wrapped(denominator.text);
    for (const char* numerator : kSimple)
        for (const auto& denominator : kDerivedNames)
            if (dimensionOf(numerator) / denominator.dimension == d
                && QLatin1String(denominator.text) != QLatin1String("rad/s"))
                return QLatin1String(numerator) + QLatin1Char('/') + wrapped(denominator.text);
    for (const char* first : kSimple)
        for (const auto& second : kDerivedNames)
            if (dimensionOf(first) * second.dimension == d
                && !QLatin1String(second.text).contains(QLatin1Char('/')))
                return QLatin1String(first) + QLatin1Char('*') + second.text;
    return format(d);
}

QString resultText(const Dimension& d)
{
    // describe() writes a rate as 1/s; results keep format()'s name for it, the rotational flow.
    return d == dim::none / dim::time ? format(d) : describe(d);
}

// Base-unit form puts positive exponents over negative ones: "kg*m^2/(s^3*A)", "1/s^2".
// The result parses back with parse() to the same dimension.
QString format(const Dimension& d)
{
    if (d.isDimensionless())
        return QStringLiteral("1");
    for (const auto& derived : kDerivedNames)
        if (derived.dimension == d)
            return QLatin1String(derived.text);
    QStringList numerator, denominator;
    for (int i = 0; i < static_cast<int>(Base::Count); ++i) {
        const int exponent = d.exponents[i];
        if (exponent > 0)
            numerator << basePower(i, exponent);
        else if (exponent < 0)
            denominator << basePower(i, -exponent);
    }
    QString text = numerator.isEmpty() ? QStringLiteral("1") : numerator.join(QLatin1Char('*'));
    if (denominator.size() == 1)
        text += QLatin1Char('/') + denominator.first();
    else if (denominator.size() > 1)
        text += QStringLiteral("/(") + denominator.join(QLatin1Char('*')) + QLatin1Char(')');
    return text;
}

} // namespace paynter::units
