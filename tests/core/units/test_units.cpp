// Dimension algebra, unit parsing with prefixes and compounds, and formatting.
#include "core/units/unit.h"
#include "support/testsupport.h"

#include <QTest>

#include <numbers>

using namespace paynter;
using namespace paynter::units;

namespace {

constexpr Dimension kPressure = dim::force / dim::length.power(2);
constexpr Dimension kResistance = dim::voltage / dim::current;
constexpr Dimension kCapacitance = dim::charge / dim::voltage;

// The algebra is constexpr, so mistakes here fail the build.
static_assert(dim::force / dim::length == dim::mass / dim::time.power(2));
static_assert(dim::energy == dim::force * dim::length);
static_assert(dim::velocity * dim::time == dim::length);
static_assert(dim::power / dim::current == dim::voltage);
static_assert(dim::voltage * dim::charge == dim::energy);
static_assert(dim::power == dim::force * dim::velocity);
static_assert(!dim::force.isDimensionless());
static_assert((dim::force / dim::force).isDimensionless());
static_assert(dim::none.isDimensionless());
static_assert(dim::length.power(3).exponents[static_cast<int>(Base::Length)] == 3);
static_assert(dim::time.power(-2) == dim::none / (dim::time * dim::time));
static_assert(kResistance * kCapacitance == dim::time); // an RC time constant

struct ParseCase {
    const char16_t* text;
    double scale;
    Dimension dimension;
};

} // namespace

class TestUnits : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void parsesUnitsAndScales()
    {
        const ParseCase cases[] = {
            { u"N/um", 1e6, dim::force / dim::length },
            { u"GPa", 1e9, kPressure },
            { u"uF", 1e-6, kCapacitance },
            { u"\u00b5F", 1e-6, kCapacitance },
            { u"\u03bcF", 1e-6, kCapacitance },
            { u"mrad", 1e-3, dim::none },
            { u"kg/m^3", 1.0, dim::mass / dim::length.power(3) },
            { u"N*s/m", 1.0, dim::force * dim::time / dim::length },
            { u"mm", 1e-3, dim::length },
            { u"ms", 1e-3, dim::time },
            { u"kOhm", 1e3, kResistance },
            { u"ohm", 1.0, kResistance },
            { u"M\u03a9", 1e6, kResistance },
            { u"Pa", 1.0, kPressure },
            { u"hPa", 100.0, kPressure },
            { u"mbar", 100.0, kPressure },
            { u"min", 60.0, dim::time },
            { u"h", 3600.0, dim::time },
            { u"km/h", 1000.0 / 3600.0, dim::velocity },
            { u"kg", 1.0, dim::mass },
            { u"g", 1e-3, dim::mass },
            { u"N.m", 1.0, dim::energy },
            { u"N m", 1.0, dim::energy },
            { u"m/s^2", 1.0, dim::velocity / dim::time },
            { u"m^-1", 1.0, dim::none / dim::length },
            { u"s^-2", 1.0, dim::time.power(-2) },
            { u"m^(-2)", 1.0, dim::length.power(-2) },
            { u"mm^2", 1e-6, dim::length.power(2) },
            { u"kg*m^2/(s^3*A)", 1.0, dim::voltage },
            { u"W/m/K", 1.0, dim::power / dim::length / dim::temperature },
            { u"1", 1.0, dim::none },
            { u"", 1.0, dim::none },
            { u"  ", 1.0, dim::none },
            { u"1/s", 1.0, dim::none / dim::time },
            { u"%", 0.01, dim::none },
            { u"Hz", 1.0, dim::none / dim::time },
            { u"kHz", 1e3, dim::none / dim::time },
            { u"mol", 1.0, Dimension::of(Base::Amount) },
            { u"mmol", 1e-3, Dimension::of(Base::Amount) },
            { u"cd", 1.0, Dimension::of(Base::Luminosity) },
            { u"T", 1.0, dim::voltage * dim::time / dim::length.power(2) },
            { u"mT", 1e-3, dim::voltage * dim::time / dim::length.power(2) },
            { u"Wb", 1.0, dim::voltage * dim::time },
            { u"nH", 1e-9, dim::voltage * dim::time / dim::current },
            { u"mS", 1e-3, dim::none / kResistance },
            { u"kJ", 1e3, dim::energy },
            { u"MW", 1e6, dim::power },
            { u"mV", 1e-3, dim::voltage },
            { u"pC", 1e-12, dim::charge },
            { u"mA", 1e-3, dim::current },
            { u"L", 1e-3, dim::length.power(3) },
            { u"ml", 1e-6, dim::length.power(3) },
            { u"dam", 10.0, dim::length },
            { u"deg", std::numbers::pi / 180.0, dim::none },
            { u"rad/s", 1.0, dim::none / dim::time },
        };
        for (const ParseCase& c : cases) {
            const QString text = QString::fromUtf16(c.text);
            const Result<Unit> unit = parse(text);
            QVERIFY2(unit, qPrintable(text + QStringLiteral(": ") + unit.errorText()));
            QVERIFY2(test::closeRelative(unit->scale, c.scale, 1e-12),
                qPrintable(QStringLiteral("%1 scale %2").arg(text).arg(unit->scale, 0, 'g', 17)));
            QVERIFY2(unit->dimension == c.dimension,
                qPrintable(QStringLiteral("%1 has dimension %2").arg(text, format(unit->dimension))));
        }
    }

    void reportsErrors_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("fragment");
        QTest::newRow("unknown") << "N/xyz"
                                 << "unknown unit 'xyz' in 'N/xyz'";
        QTest::newRow("digits glued on") << "m2"
                                         << "unknown unit 'm2'";
        QTest::newRow("prefix on non-prefixable") << "kmin"
                                                  << "unknown unit 'kmin'";
        QTest::newRow("symbolic exponent") << "m^x"
                                           << "integer";
        QTest::newRow("fractional exponent") << "m^0.5"
                                             << "integer";
        QTest::newRow("missing operand") << "N/"
                                         << "expected a unit after 'N/'";
        QTest::newRow("unbalanced") << "(m"
                                    << "expected ')'";
        QTest::newRow("offset unit") << "degC"
                                     << "offset unit 'degC'";
        QTest::newRow("stray character") << "m#"
                                         << "unexpected '#'";
        QTest::newRow("overflow") << "Ym^99*Ym^99"
                                  << "out of range";
        // Found by fuzz_units: juxtaposed factors summed to m^161, which format() then wrote
        // as a name that parse() refused.
        QTest::newRow("exponents piled up by products") << "m^60 m^60"
                                                        << "exponent 120 is out of range";
    }
    void reportsErrors()
    {
        QFETCH(QString, text);
        QFETCH(QString, fragment);
        const Result<Unit> unit = parse(text);
        QVERIFY2(!unit, qPrintable(text + QStringLiteral(" parsed")));
        QVERIFY2(unit.errorText().contains(fragment), qPrintable(unit.errorText()));
    }

    void formatsDerivedNames()
    {
        QCOMPARE(format(dim::none), QStringLiteral("1"));
        QCOMPARE(format(dim::mass), QStringLiteral("kg"));
        QCOMPARE(format(dim::force), QStringLiteral("N"));
        QCOMPARE(format(dim::energy), QStringLiteral("J"));
        QCOMPARE(format(dim::power), QStringLiteral("W"));
        QCOMPARE(format(dim::voltage), QStringLiteral("V"));
        QCOMPARE(format(dim::current), QStringLiteral("A"));
        QCOMPARE(format(dim::charge), QStringLiteral("C"));
        QCOMPARE(format(kCapacitance), QStringLiteral("F"));
        QCOMPARE(format(kResistance), QStringLiteral("Ohm"));
        QCOMPARE(format(dim::voltage * dim::time / dim::current), QStringLiteral("H"));
        QCOMPARE(format(kPressure), QStringLiteral("Pa"));
        QCOMPARE(format(dim::velocity), QStringLiteral("m/s"));
        QCOMPARE(format(dim::force / dim::length), QStringLiteral("N/m"));
        QCOMPARE(format(dim::length / dim::force), QStringLiteral("m/N"));
        QCOMPARE(format(dim::force * dim::time / dim::length), QStringLiteral("N*s/m"));
        QCOMPARE(format(dim::mass * dim::length.power(2)), QStringLiteral("kg*m^2"));
        QCOMPARE(format(dim::none / dim::time), QStringLiteral("rad/s"));
    }

    void formatsBaseUnitsOtherwise()
    {
        QCOMPARE(format(kResistance * dim::length), QStringLiteral("kg*m^3/(s^3*A^2)"));
        QCOMPARE(format(dim::time.power(-2)), QStringLiteral("1/s^2"));
        QCOMPARE(format(dim::none / dim::length), QStringLiteral("1/m"));
        QCOMPARE(format(dim::mass / dim::length), QStringLiteral("kg/m"));
        QCOMPARE(format(dim::mass / dim::time), QStringLiteral("N*s/m")); // same dimension as kg/s
        QCOMPARE(format(dim::length.power(4)), QStringLiteral("m^4"));
    }

    void resultTextNamesRatiosOfNamedUnits()
    {
        // A piezo's FRF (displacement per voltage) is m/V, not its base-unit form.
        QCOMPARE(format(dim::length / dim::voltage), QStringLiteral("s^3*A/(kg*m)"));
        QCOMPARE(resultText(dim::length / dim::voltage), QStringLiteral("m/V"));
        QCOMPARE(resultText(dim::force / dim::voltage), QStringLiteral("N/V"));
        // Named dimensions keep their names, the rate its rotational one, as format() writes them.
        QCOMPARE(resultText(dim::force), QStringLiteral("N"));
        QCOMPARE(resultText(dim::length / dim::force), QStringLiteral("m/N"));
        QCOMPARE(resultText(dim::none / dim::time), QStringLiteral("rad/s"));
        QCOMPARE(resultText(dim::none), QStringLiteral("1"));
        QCOMPARE(resultText(dim::length.power(4)), QStringLiteral("m^4"));
        for (const Dimension& d : { dim::length / dim::voltage, dim::velocity / dim::voltage,
                 kResistance * dim::length, dim::force / dim::current }) {
            const Result<Unit> unit = parse(resultText(d));
            QVERIFY2(unit && unit->dimension == d, qPrintable(resultText(d)));
        }
    }

    void formattedTextParsesBack()
    {
        const Dimension dimensions[]
            = { dim::force, dim::voltage, kResistance * dim::length, dim::time.power(-2),
                  dim::mass / dim::time, dim::length.power(4), dim::force * dim::time / dim::length,
                  dim::temperature / dim::power, Dimension::of(Base::Amount) / dim::length.power(3) };
        for (const Dimension& d : dimensions) {
            const QString text = format(d);
            const Result<Unit> unit = parse(text);
            QVERIFY2(unit, qPrintable(text + QStringLiteral(": ") + unit.errorText()));
            QVERIFY2(unit->dimension == d, qPrintable(text));
            QCOMPARE(unit->scale, 1.0);
        }
    }
};

QTEST_APPLESS_MAIN(TestUnits)
#include "test_units.moc"
