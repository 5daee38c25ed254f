#include "core/model/submodel.h"

namespace paynter {

const SubmodelPort* SubmodelDefinition::port(const QString& portName) const
{
    for (const auto& p : ports)
        if (p.name == portName)
            return &p;
    return nullptr;
}

QString portKindName(PortKind kind)
{
    switch (kind) {
    case PortKind::Power:
        return QStringLiteral("power");
    case PortKind::Input:
        return QStringLiteral("input");
    case PortKind::Output:
        return QStringLiteral("output");
    }
    return {};
}

bool portKindFromName(const QString& name, PortKind& kind)
{
    for (auto candidate : { PortKind::Power, PortKind::Input, PortKind::Output })
        if (portKindName(candidate) == name.trimmed().toLower()) {
            kind = candidate;
            return true;
        }
    return false;
}

} // namespace paynter
