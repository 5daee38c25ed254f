#include "core/model/element.h"

namespace paynter {

QString Element::parameterExpression(const QString& parameterName) const
{
    const auto it = parameters.find(parameterName);
    if (it != parameters.end())
        return it.value();
    for (const auto& spec : kindInfo(kind).parameters)
        if (spec.name == parameterName)
            return spec.defaultExpression;
    return {};
}

} // namespace paynter
