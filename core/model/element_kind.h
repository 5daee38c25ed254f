#pragma once
// What each kind of element is: its file name, its power ports, its parameters and
// whether it is a signal block. One table, so the loader, the checker, the causality and
// the equation builder all agree.
#include <QString>
#include <QStringList>

#include <array>
#include <cstddef>
#include <optional>

namespace paynter {

enum class ElementKind {
    // power elements
    Se,
    Sf,
    MSe,
    MSf,
    C,
    I,
    R,
    TF,
    MTF,
    GY,
    MGY,
    ZeroJunction,
    OneJunction,
    // signal blocks
    Constant,
    Step,
    Ramp,
    Sine,
    CycloidalStep,
    Chirp,
    Table,
    Gain,
    Sum,
    Product,
    Integrator,
    Sensor,
    // an instance of a submodel (core/model/submodel.h); flattened before causality
    Submodel,
};

// Every kind in the order of the enum, which is the order of the kind table that kindInfo()
// indexes by the enum's value (core/model/element_kind.cpp checks both at compile time).
inline constexpr std::array kAllElementKinds {
    ElementKind::Se,
    ElementKind::Sf,
    ElementKind::MSe,
    ElementKind::MSf,
    ElementKind::C,
    ElementKind::I,
    ElementKind::R,
    ElementKind::TF,
    ElementKind::MTF,
    ElementKind::GY,
    ElementKind::MGY,
    ElementKind::ZeroJunction,
    ElementKind::OneJunction,
    ElementKind::Constant,
    ElementKind::Step,
    ElementKind::Ramp,
    ElementKind::Sine,
    ElementKind::CycloidalStep,
    ElementKind::Chirp,
    ElementKind::Table,
    ElementKind::Gain,
    ElementKind::Sum,
    ElementKind::Product,
    ElementKind::Integrator,
    ElementKind::Sensor,
    ElementKind::Submodel,
};

// Named: the ports are those of the instance's submodel definition.
enum class PortArity { None, OnePort, TwoPort, Junction, Named };

struct ParameterSpec {
    QString name;
    QString defaultExpression;
    QString description;
};

struct ElementKindInfo {
    ElementKind kind;
    QString typeName; // as in the project file: "Se", "0", "1", "sine", ...
    QString displayName;
    PortArity ports;
    int signalInputs; // -1 = any number
    bool hasSignalOutput;
    std::vector<ParameterSpec> parameters;
};

const ElementKindInfo& kindInfo(ElementKind kind);
std::optional<ElementKind> kindFromTypeName(const QString& typeName);
QStringList allTypeNames();

inline bool isSignalBlock(ElementKind k)
{
    return kindInfo(k).ports == PortArity::None;
}
inline bool isJunction(ElementKind k)
{
    return k == ElementKind::ZeroJunction || k == ElementKind::OneJunction;
}
inline bool isStorage(ElementKind k)
{
    return k == ElementKind::C || k == ElementKind::I;
}
inline bool isTwoPort(ElementKind k)
{
    return kindInfo(k).ports == PortArity::TwoPort;
}
inline bool isSubmodelInstance(ElementKind k)
{
    return k == ElementKind::Submodel;
}

// Port names: one-ports and junctions use "p", two-ports "p1" (power in) and "p2" (power out).
QStringList portNames(ElementKind kind);

} // namespace paynter
