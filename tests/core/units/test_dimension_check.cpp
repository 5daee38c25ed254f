// Dimensional analysis of expressions: the rules of core/units/dimension_check.h, the
// domain tables they are checked against, and the readable dimension names of messages.
#include "core/expression/calculus.h"
#include "core/expression/parser.h"
#include "core/model/domain.h"
#include "core/units/dimension_check.h"
#include "support/testsupport.h"

#include <QHash>
#include <QTest>

using namespace paynter;
using namespace paynter::units;

namespace {

constexpr Dimension kTorque = dim::force * dim::length;
constexpr Dimension kPressure = dim::force / dim::length.power(2);

// The algebra the checker relies on, at compile time.
static_assert(rationalPower(dim::length.power(2), { 1, 2 }) == dim::length);
static_assert(rationalPower(dim::length.power(6) / dim::time.power(3), { 2, 3 })
    == dim::length.power(4) / dim::time.power(2));
static_assert(!rationalPower(dim::length, { 1, 2 }).has_value());
static_assert(rationalPower(dim::force, { -1, 1 }) == dim::none / dim::force);
static_assert(InferredDimension::of(dim::force).known && !InferredDimension::unknown().known);

// What follows from each domain: C = q/e, I = p/f, R = e/f, and power = e*f.
constexpr DomainInfo kTranslation = domainInfo(Domain::Translation);
constexpr DomainInfo kRotation = domainInfo(Domain::Rotation);
constexpr DomainInfo kElectrical = domainInfo(Domain::Electrical);
constexpr DomainInfo kHydraulic = domainInfo(Domain::Hydraulic);
constexpr DomainInfo kThermal = domainInfo(Domain::Thermal);
static_assert(kTranslation.compliance() == dim::length / dim::force);
static_assert(kTranslation.inertance() == dim::mass);
static_assert(kTranslation.resistance() == dim::force * dim::time / dim::length);
static_assert(kRotation.inertance() == dim::mass * dim::length.power(2));
static_assert(kRotation.compliance() == dim::none / kTorque); // rad/(N*m), rad dimensionless
static_assert(kRotation.displacement() == dim::none); // an angle
static_assert(kElectrical.compliance() == dim::charge / dim::voltage);
static_assert(kElectrical.inertance() == dim::voltage * dim::time / dim::current); // H
static_assert(kElectrical.momentum() == dim::voltage * dim::time); // Wb
static_assert(kHydraulic.compliance() == dim::length.power(3) / kPressure);
static_assert(kThermal.effort * kThermal.flow == dim::power);
static_assert(kTranslation.effort * kTranslation.flow == dim::power);
static_assert(kRotation.effort * kRotation.flow == dim::power);
static_assert(kHydraulic.effort * kHydraulic.flow == dim::power);
static_assert(kElectrical.effort * kElectrical.flow == dim::power);
// The PZT transducer of the flagship: e1 = n*e2 from electrical to translation is V/N.
static_assert(kElectrical.effort / kTranslation.effort == dim::voltage / dim::force);
// A DC motor's gyrator: e1 = r*f2 is V/(rad/s) = N*m/A.
static_assert(kElectrical.effort / kRotation.flow == kTorque / dim::current);

// Every physical domain's parameters have dimensions of their own, so a parameter's unit can
// imply its domain without ambiguity.
constexpr bool allDistinct(Dimension (DomainInfo::*which)() const)
{
    for (std::size_t i = 0; i < std::size(domains::kAll); ++i)
        for (std::size_t j = i + 1; j < std::size(domains::kAll); ++j)
            if ((domains::kAll[i].*which)() == (domains::kAll[j].*which)())
                return false;
    return true;
}
static_assert(allDistinct(&DomainInfo::compliance));
static_assert(allDistinct(&DomainInfo::inertance));
static_assert(allDistinct(&DomainInfo::resistance));
static_assert(allDistinct(&DomainInfo::displacement));
static_assert(allDistinct(&DomainInfo::momentum));

// Parses `text` with its symbols as Parameter leaves of the given dimensions (a symbol
// missing from the map is unknown).
Result<InferredDimension> dimensionOf(const QString& text, const QHash<QString, Dimension>& symbols)
{
    auto parsed = expr::parse(text);
    if (!parsed)
        qFatal("cannot parse %s", qPrintable(text));
    QStringList names;
    const expr::Expr resolved = expr::substitute(*parsed, [&](const expr::Node& n) -> expr::Expr {
        if (n.op != expr::Op::Symbol)
            return nullptr;
        if (!names.contains(n.symbol))
            names << n.symbol;
        return expr::parameter(static_cast<int>(names.indexOf(n.symbol)));
    });
    const LeafDimensions leaves { [&](int i) -> std::optional<Dimension> {
                                     const auto found = symbols.constFind(names[i]);
                                     return found == symbols.constEnd() ? std::nullopt
                                                                        : std::optional<Dimension>(*found);
                                 },
        {} };
    return inferDimension(resolved, leaves, { {}, [&](int i) { return names[i]; } });
}

const QHash<QString, Dimension> kSymbols {
    { QStringLiteral("l"), dim::length },
    { QStringLiteral("t"), dim::time },
    { QStringLiteral("k"), dim::force / dim::length },
    { QStringLiteral("m"), dim::mass },
    { QStringLiteral("theta"), dim::none },
    { QStringLiteral("A"), dim::length.power(2) },
};

QString errorOf(const QString& text)
{
    const auto result = dimensionOf(text, kSymbols);
    return result ? QString() : result.errorText();
}

Dimension known(const QString& text)
{
    const auto result = dimensionOf(text, kSymbols);
    if (!result || !result->known)
        qFatal("%s: %s", qPrintable(text), qPrintable(result.errorText()));
    return result->dimension;
}

} // namespace

class TestDimensionCheck : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void multipliesDividesAndPowers()
    {
        QCOMPARE(known("k/m"), dim::none / dim::time.power(2));
        QCOMPARE(known("sqrt(k/m)"), dim::none / dim::time);
        QCOMPARE(known("(k/m)^0.5"), dim::none / dim::time);
        QCOMPARE(known("A^(3/2)"), dim::length.power(3));
        QCOMPARE(known("l^-2"), dim::none / dim::length.power(2));
        QCOMPARE(known("pow(l, 3)"), dim::length.power(3));
        QCOMPARE(known("2*l*3"), dim::length);
    }

    void unknownLeavesAreWildcards()
    {
        // "x" is not in the map: a product with it is unknown, a sum takes the other side.
        const auto product = dimensionOf(QStringLiteral("l*x"), kSymbols);
        QVERIFY(product && !product->known);
        const auto sum = dimensionOf(QStringLiteral("l + x"), kSymbols);
        QVERIFY(sum && sum->known && sum->dimension == dim::length);
        QCOMPARE(errorOf("x*l + t"), QString()); // unknown + s: nothing to report
    }

    void sumsAndComparisonsNeedEqualDimensions()
    {
        QCOMPARE(known("l + 2*l - l/3"), dim::length);
        QCOMPARE(errorOf("l + t"), QStringLiteral("'+' mixes m and s in 'l + t'"));
        QCOMPARE(errorOf("m - k"), QStringLiteral("'-' mixes kg and N/m in 'm - k'"));
        QCOMPARE(errorOf("l + 1"), QStringLiteral("'+' mixes m and 1 in 'l + 1'"));
        QCOMPARE(errorOf("if(l > t, l, l)"), QStringLiteral("'>' mixes m and s in 'l > t'"));
        QCOMPARE(errorOf("if(l > 0, l, t)"), QStringLiteral("'>' mixes m and 1 in 'l > 0'"));
        QCOMPARE(
            errorOf("if(theta > 0, l, t)"), QStringLiteral("if() mixes m and s in 'if(theta > 0, l, t)'"));
        QCOMPARE(errorOf("max(l, m)"), QStringLiteral("max() mixes m and kg in 'max(l, m)'"));
        QCOMPARE(known("atan2(l, 2*l)"), dim::none);
        QCOMPARE(errorOf("atan2(l, t)"), QStringLiteral("atan2() mixes m and s in 'atan2(l, t)'"));
    }

    void functionsNeedDimensionlessArguments()
    {
        QCOMPARE(known("sin(theta) + cos(l/l) + exp(t/t) + log(k*l/(m*l/t^2))"), dim::none);
        QCOMPARE(errorOf("sin(l)"), QStringLiteral("sin() needs a dimensionless argument, got m in 'l'"));
        QCOMPARE(errorOf("exp(t)"), QStringLiteral("exp() needs a dimensionless argument, got s in 't'"));
        QCOMPARE(known("abs(l) + floor(l)"), dim::length);
        QCOMPARE(known("sign(l)"), dim::none);
    }

    void powersNeedConstantExponentsThatLeaveWholeExponents()
    {
        QCOMPARE(errorOf("sqrt(l)"), QStringLiteral("sqrt() of m leaves a fractional exponent in 'sqrt(l)'"));
        QCOMPARE(errorOf("l^0.5"),
            QStringLiteral("'^' raises m to the power 0.5 in 'l^0.5', which leaves a fractional exponent"));
        QCOMPARE(errorOf("l^theta"),
            QStringLiteral("'^' raises m to the non-constant power 'theta' in 'l^theta'; a dimensioned base "
                           "needs a constant exponent"));
        QCOMPARE(errorOf("theta^l"),
            QStringLiteral("the exponent of '^' needs a dimensionless argument, got m in 'l'"));
        QCOMPARE(known("theta^(t/t)"), dim::none); // a dimensionless base takes any dimensionless power
        QCOMPARE(errorOf("l^0.3"),
            QStringLiteral("'^' raises m to the power 0.3 in 'l^0.3', which leaves a fractional exponent"));
    }

    void smallRationals()
    {
        QVERIFY(
            (asSmallRational(0.5).value().numerator == 1 && asSmallRational(0.5).value().denominator == 2));
        QVERIFY((
            asSmallRational(-1.5).value().numerator == -3 && asSmallRational(-1.5).value().denominator == 2));
        QVERIFY((asSmallRational(1.0 / 3.0).value().denominator == 3));
        QVERIFY(!asSmallRational(0.3001).has_value());
        QVERIFY(!asSmallRational(std::nan("")).has_value());
    }

    void describeNamesDimensionsReadably()
    {
        QCOMPARE(describe(dim::length / dim::force), QStringLiteral("m/N"));
        QCOMPARE(describe(dim::voltage / dim::force), QStringLiteral("V/N"));
        QCOMPARE(describe(dim::force / dim::voltage), QStringLiteral("N/V"));
        QCOMPARE(describe(dim::none / dim::length), QStringLiteral("1/m"));
        // Reciprocals of a named unit as such, not as a ratio that cancels ("m/J", "s/(N*m*s)").
        QCOMPARE(describe(dim::none / dim::force), QStringLiteral("1/N"));
        QCOMPARE(describe(dim::none / dim::energy), QStringLiteral("1/J"));
        QCOMPARE(describe(dim::none / (dim::force / dim::length.power(2))), QStringLiteral("1/Pa"));
        QCOMPARE(describe(dim::length.power(4)), QStringLiteral("m^4"));
        QCOMPARE(describe(dim::none), QStringLiteral("1"));
        // Whatever describe() writes parses back to the same dimension.
        for (const Dimension& d : { dim::voltage / dim::force, kTorque / dim::current,
                 dim::force * dim::time / dim::length, dim::power / dim::temperature.power(2),
                 kPressure * dim::time.power(2) / dim::length.power(3) }) {
            auto back = parse(describe(d));
            QVERIFY2(back && back->dimension == d, qPrintable(describe(d)));
        }
    }

    void domainNames()
    {
        QCOMPARE(domainFromName(QStringLiteral("Translation")), std::optional<Domain>(Domain::Translation));
        QCOMPARE(domainFromName(QStringLiteral("mechanical")), std::optional<Domain>());
        QCOMPARE(paynter::domainNames().join(QLatin1Char(',')),
            QStringLiteral("electrical,translation,rotation,hydraulic,thermal,generic"));
        for (const auto& info : domains::kAll) {
            // The unit texts say what the dimensions are.
            for (const auto& [text, dimension] :
                { std::pair { info.effortUnit, info.effort }, std::pair { info.flowUnit, info.flow },
                    std::pair { info.complianceUnit, info.compliance() },
                    std::pair { info.inertanceUnit, info.inertance() },
                    std::pair { info.resistanceUnit, info.resistance() },
                    std::pair { info.displacementUnit, info.displacement() },
                    std::pair { info.momentumUnit, info.momentum() } }) {
                auto unit = parse(QString::fromLatin1(text));
                QVERIFY2(unit && unit->dimension == dimension && unit->scale == 1.0, text);
            }
        }
    }
};

QTEST_GUILESS_MAIN(TestDimensionCheck)
#include "test_dimension_check.moc"
