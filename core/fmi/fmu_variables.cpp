#include "core/fmi/fmu_variables.h"

#include "core/units/unit.h"

#include <algorithm>

namespace paynter::fmi {

Result<std::vector<ScalarVariable>> scalarVariables(
    const CompiledModel& model, const Project& project, const Experiment& experiment)
{
    std::vector<ScalarVariable> out;
    const auto& table = model.system.parameters;
    for (int i = 0; i < table.size(); ++i) {
        const params::Parameter& p = table.parameter(i);
        ScalarVariable v;
        v.name = p.name;
        v.parameter = i;
        v.causality = expr::isConstant(table.resolvedExpression(i)) ? Causality::Parameter
                                                                    : Causality::CalculatedParameter;
        if (std::size_t(i) < model.dimensions.parameters.size()
            && model.dimensions.parameters[std::size_t(i)])
            v.unit = units::format(*model.dimensions.parameters[std::size_t(i)]);
        if (v.unit == QLatin1String("1"))
            v.unit.clear();
        v.description = p.description.isEmpty()
            ? p.expression + (p.unit.isEmpty() ? QString() : QLatin1Char(' ') + p.unit)
            : p.description;
        out.push_back(v);
    }
    Diagnostics errors;
    QStringList names = experiment.outputs;
    if (names.isEmpty())
        for (const OutputSpec& o : project.outputs)
            names << o.name;
    for (const QString& name : names) {
        const OutputSpec* spec = project.output(name);
        const int variable = spec ? model.resolveQuantity(spec->quantity) : -1;
        if (variable < 0) {
            errors.error(Subject::output(name),
                spec ? QStringLiteral("unknown quantity '%1'").arg(spec->quantity)
                     : QStringLiteral("no such output"));
            continue;
        }
        ScalarVariable v;
        // FMI names are unique: an output named like a parameter is "outputs.NAME".
        const bool taken
            = std::any_of(out.begin(), out.end(), [&](const ScalarVariable& p) { return p.name == name; });
        v.name = taken ? QStringLiteral("outputs.") + name : name;
        v.causality = Causality::Output;
        v.variable = variable;
        if (const auto unit = model.dimensions.quantity(spec->quantity);
            unit && unit->unit != QLatin1String("1"))
            v.unit = unit->unit;
        v.description = spec->quantity;
        out.push_back(v);
    }
    if (errors.hasErrors())
        return errors;
    return out;
}

} // namespace paynter::fmi
