#include "core/model/element.h"

#include <algorithm>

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

QString inputSourcePortKey(std::size_t k)
{
    return QStringLiteral("input%1").arg(k + 1);
}

std::vector<QString> Element::inputSourcePorts() const
{
    std::vector<QString> ports;
    ports.reserve(inputs.size());
    for (std::size_t k = 0; k < inputs.size(); ++k)
        ports.push_back(settings.value(inputSourcePortKey(k)));
    return ports;
}

void Element::setInputs(std::vector<ElementId> sources, const std::vector<QString>& sourcePorts)
{
    for (std::size_t k = 0; k < std::max(inputs.size(), sources.size()); ++k)
        settings.remove(inputSourcePortKey(k));
    inputs = std::move(sources);
    for (std::size_t k = 0; k < inputs.size() && k < sourcePorts.size(); ++k)
        if (!sourcePorts[k].isEmpty())
            settings.insert(inputSourcePortKey(k), sourcePorts[k]);
}

} // namespace paynter
