#pragma once
// Physical domains of power bonds and the dimensions that follow from them.
//
// A user states a domain with the element setting "domain" (one-ports and junctions; on a
// TF/GY it means both sides), "domain1"/"domain2" (the p1/p2 side of a TF/GY) or on a
// submodel's power port. Bonds joined through junctions form a cluster that shares one
// domain; a one-port belongs to its bond's cluster; the two sides of a TF/GY are separate
// clusters. A cluster without a statement takes the domain its elements' parameters imply
// (an I whose expression has the dimension kg is translation, H electrical, ...); one with
// neither stays unresolved, which the dimension check treats as generic but unchecked.
#include "core/model/graph.h"
#include "core/units/unit.h"
#include "core/util/result.h"

#include <functional>
#include <map>
#include <optional>

namespace paynter {

enum class Domain { Electrical, Translation, Rotation, Hydraulic, Thermal, Generic };

// What an effort, a flow and the element parameters are in one domain. The unit texts are
// how Paynter writes those dimensions in messages and result headers.
struct DomainInfo {
    Domain domain;
    const char* name; // as in files: "electrical", "translation", ...
    units::Dimension effort;
    units::Dimension flow;
    const char* effortUnit;
    const char* flowUnit;
    const char* displacementUnit; // q, the time integral of the flow
    const char* momentumUnit; // p, the time integral of the effort
    const char* complianceUnit; // C = q/e
    const char* inertanceUnit; // I = p/f
    const char* resistanceUnit; // R = e/f

    constexpr units::Dimension displacement() const { return flow * units::dim::time; }
    constexpr units::Dimension momentum() const { return effort * units::dim::time; }
    constexpr units::Dimension compliance() const { return displacement() / effort; }
    constexpr units::Dimension inertance() const { return momentum() / flow; }
    constexpr units::Dimension resistance() const { return effort / flow; }
};

namespace domains {
    using units::Dimension;
    namespace d = units::dim;
    inline constexpr Dimension kTorque = d::force * d::length;
    inline constexpr Dimension kPressure = d::force / d::length.power(2);
    inline constexpr Dimension kVolumeFlow = d::length.power(3) / d::time;
    inline constexpr Dimension kEntropyFlow = d::power / d::temperature;

    // Thermal bonds are true power bonds: temperature times entropy flow is a power.
    inline constexpr DomainInfo kAll[] = {
        { Domain::Electrical, "electrical", d::voltage, d::current, "V", "A", "C", "Wb", "F", "H", "Ohm" },
        { Domain::Translation, "translation", d::force, d::velocity, "N", "m/s", "m", "N*s", "m/N", "kg",
            "N*s/m" },
        { Domain::Rotation, "rotation", kTorque, d::none / d::time, "N*m", "rad/s", "rad", "N*m*s",
            "rad/(N*m)", "kg*m^2", "N*m*s/rad" },
        { Domain::Hydraulic, "hydraulic", kPressure, kVolumeFlow, "Pa", "m^3/s", "m^3", "Pa*s", "m^3/Pa",
            "Pa*s^2/m^3", "Pa*s/m^3" },
        { Domain::Thermal, "thermal", d::temperature, kEntropyFlow, "K", "W/K", "J/K", "K*s", "J/K^2",
            "K^2*s/W", "K^2/W" },
        { Domain::Generic, "generic", d::none, d::none, "1", "1", "s", "s", "s", "s", "1" },
    };
} // namespace domains

constexpr const DomainInfo& domainInfo(Domain domain)
{
    return domains::kAll[static_cast<int>(domain)];
}
std::optional<Domain> domainFromName(const QString& name);
QStringList domainNames();

// The domains whose quantity (selected by `which`, e.g. &DomainInfo::inertance) has the
// given dimension.
std::vector<Domain> domainsWith(units::Dimension (DomainInfo::*which)() const, const units::Dimension& d);

struct DomainAssignment {
    std::map<BondId, std::optional<Domain>> bonds; // nullopt: unresolved
    Diagnostics notes; // unresolved clusters
    Diagnostics problems; // parameters implying different domains in one cluster

    std::optional<Domain> of(BondId bond) const;
};

// The dimension an element parameter's expression has, when it tells something (nullopt
// for constants and for unknown dimensions). Used to infer unstated domains.
using ParameterDimension
    = std::function<std::optional<units::Dimension>(const Element&, const QString& parameter)>;

// Errors: an unknown domain name, and two statements that disagree within one cluster
// (naming both elements).
Result<DomainAssignment> assignDomains(const Graph& graph, const ParameterDimension& parameterDimension = {});

} // namespace paynter
