#include "core/model/element_kind.h"

#include <array>

namespace paynter {

namespace {

    // A kind's row in the table below. No default: a kind added to the enum is a -Wswitch
    // error here until it has its row.
    constexpr std::size_t tableRow(ElementKind kind)
    {
        using K = ElementKind;
        switch (kind) {
        case K::Se:
            return 0;
        case K::Sf:
            return 1;
        case K::MSe:
            return 2;
        case K::MSf:
            return 3;
        case K::C:
            return 4;
        case K::I:
            return 5;
        case K::R:
            return 6;
        case K::TF:
            return 7;
        case K::MTF:
            return 8;
        case K::GY:
            return 9;
        case K::MGY:
            return 10;
        case K::ZeroJunction:
            return 11;
        case K::OneJunction:
            return 12;
        case K::Constant:
            return 13;
        case K::Step:
            return 14;
        case K::Ramp:
            return 15;
        case K::Sine:
            return 16;
        case K::CycloidalStep:
            return 17;
        case K::Chirp:
            return 18;
        case K::Table:
            return 19;
        case K::Gain:
            return 20;
        case K::Sum:
            return 21;
        case K::Product:
            return 22;
        case K::Integrator:
            return 23;
        case K::Sensor:
            return 24;
        case K::Submodel:
            return 25;
        }
        return kAllElementKinds.size(); // not a kind
    }

    // kAllElementKinds lists every kind once, in the enum's order, each at its table row.
    constexpr bool kindsInTableOrder()
    {
        for (std::size_t i = 0; i < kAllElementKinds.size(); ++i)
            if (kAllElementKinds[i] != static_cast<ElementKind>(i) || tableRow(kAllElementKinds[i]) != i)
                return false;
        return true;
    }
    static_assert(
        kindsInTableOrder(), "kAllElementKinds and tableRow() must list the kinds in the enum's order");
    // A kind after the last listed one would have a row of its own in tableRow().
    static_assert(tableRow(static_cast<ElementKind>(kAllElementKinds.size())) == kAllElementKinds.size(),
        "a kind of the enum is missing from kAllElementKinds");

    // The rows in table order (row i describes kAllElementKinds[i]); makeTable() refuses any other.
    std::vector<ElementKindInfo> tableRows()
    {
        using K = ElementKind;
        using P = PortArity;
        const auto s = [](const char* text) { return QString::fromLatin1(text); };
        return {
            { K::Se, s("Se"), s("Effort source"), P::OnePort, 0, false,
                { { s("effort"), s("0"), s("effort") } } },
            { K::Sf, s("Sf"), s("Flow source"), P::OnePort, 0, false,
                { { s("flow"), s("0"), s("flow out of the source") } } },
            { K::MSe, s("MSe"), s("Modulated effort source"), P::OnePort, 1, false, {} },
            { K::MSf, s("MSf"), s("Modulated flow source"), P::OnePort, 1, false, {} },
            { K::C, s("C"), s("Capacitance"), P::OnePort, 0, false,
                { { s("C"), s("1"), s("capacitance (compliance)") },
                    { s("q0"), s("0"), s("initial state") } } },
            { K::I, s("I"), s("Inertance"), P::OnePort, 0, false,
                { { s("I"), s("1"), s("inertance (mass)") }, { s("p0"), s("0"), s("initial state") } } },
            { K::R, s("R"), s("Resistance"), P::OnePort, 0, false, { { s("R"), s("1"), s("resistance") } } },
            { K::TF, s("TF"), s("Transformer"), P::TwoPort, 0, false,
                { { s("n"), s("1"), s("modulus: e1 = n*e2, f2 = n*f1") } } },
            { K::MTF, s("MTF"), s("Modulated transformer"), P::TwoPort, 1, false, {} },
            { K::GY, s("GY"), s("Gyrator"), P::TwoPort, 0, false,
                { { s("r"), s("1"), s("modulus: e1 = r*f2, e2 = r*f1") } } },
            { K::MGY, s("MGY"), s("Modulated gyrator"), P::TwoPort, 1, false, {} },
            { K::ZeroJunction, s("0"), s("0-junction"), P::Junction, 0, false, {} },
            { K::OneJunction, s("1"), s("1-junction"), P::Junction, 0, false, {} },
            { K::Constant, s("constant"), s("Constant"), P::None, 0, true,
                { { s("value"), s("0"), s("value") } } },
            { K::Step, s("step"), s("Step"), P::None, 0, true,
                { { s("amplitude"), s("1"), s("final value") }, { s("time"), s("0"), s("step time") },
                    { s("initial"), s("0"), s("value before the step") } } },
            { K::Ramp, s("ramp"), s("Ramp"), P::None, 0, true,
                { { s("slope"), s("1"), s("slope") }, { s("time"), s("0"), s("start time") },
                    { s("initial"), s("0"), s("value before the start") } } },
            { K::Sine, s("sine"), s("Sine"), P::None, 0, true,
                { { s("amplitude"), s("1"), s("amplitude") },
                    { s("frequency"), s("1"), s("frequency in Hz") },
                    { s("phase"), s("0"), s("phase in rad") }, { s("offset"), s("0"), s("offset") } } },
            { K::CycloidalStep, s("cycloidal"), s("Cycloidal step"), P::None, 0, true,
                { { s("amplitude"), s("1"), s("final value U0") },
                    { s("rise_time"), s("0.1"), s("rise time t_r") } } },
            { K::Chirp, s("chirp"), s("Sine sweep"), P::None, 0, true,
                { { s("amplitude"), s("1"), s("amplitude") },
                    { s("f_start"), s("1"), s("start frequency in Hz") },
                    { s("f_stop"), s("100"), s("stop frequency in Hz") },
                    { s("duration"), s("1"), s("sweep duration in s") },
                    { s("offset"), s("0"), s("offset") } } },
            { K::Table, s("table"), s("Piecewise-linear table"), P::None, 0, true, {} },
            { K::Gain, s("gain"), s("Gain"), P::None, 1, true, { { s("k"), s("1"), s("gain") } } },
            { K::Sum, s("sum"), s("Sum"), P::None, -1, true, {} },
            { K::Product, s("product"), s("Product"), P::None, -1, true, {} },
            { K::Integrator, s("integrator"), s("Integrator"), P::None, 1, true,
                { { s("initial"), s("0"), s("initial value") } } },
            { K::Sensor, s("sensor"), s("Sensor"), P::None, 0, true, {} },
            // Its parameters are overrides of the definition's, its inputs feed the
            // definition's input ports in order; both are checked when flattening.
            { K::Submodel, s("submodel"), s("Submodel instance"), P::Named, -1, true, {} },
        };
    }

    std::vector<ElementKindInfo> makeTable()
    {
        std::vector<ElementKindInfo> rows = tableRows();
        bool inOrder = rows.size() == kAllElementKinds.size();
        for (std::size_t i = 0; inOrder && i < rows.size(); ++i)
            inOrder = rows[i].kind == kAllElementKinds[i];
        if (!inOrder) // a programming error that every test would meet at once
            qFatal("the element kind table is not in the order of ElementKind");
        return rows;
    }

} // namespace

const ElementKindInfo& kindInfo(ElementKind kind)
{
    static const std::vector<ElementKindInfo> table = makeTable(); // immutable after first use
    return table[static_cast<std::size_t>(kind)];
}

std::optional<ElementKind> kindFromTypeName(const QString& typeName)
{
    for (const ElementKind kind : kAllElementKinds)
        if (kindInfo(kind).typeName == typeName)
            return kind;
    return std::nullopt;
}

QStringList allTypeNames()
{
    QStringList names;
    for (const ElementKind kind : kAllElementKinds)
        names << kindInfo(kind).typeName;
    return names;
}

QStringList portNames(ElementKind kind)
{
    switch (kindInfo(kind).ports) {
    case PortArity::None:
        return {};
    case PortArity::OnePort:
    case PortArity::Junction:
        return { QStringLiteral("p") };
    case PortArity::TwoPort:
        return { QStringLiteral("p1"), QStringLiteral("p2") };
    case PortArity::Named:
        return {};
    }
    return {};
}

} // namespace paynter
