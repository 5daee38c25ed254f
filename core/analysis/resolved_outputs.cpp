#include "core/analysis/resolved_outputs.h"

#include "core/units/unit.h"

namespace paynter::analysis {

Result<std::vector<ResolvedOutput>> resolveOutputs(const Project& project, const CompiledModel& model,
    const QStringList& names, const QStringList& experimentOutputs, const Subject& where)
{
    QStringList wanted = names.isEmpty() ? experimentOutputs : names;
    if (wanted.isEmpty())
        for (const auto& o : project.outputs)
            wanted << o.name;
    Diagnostics errors;
    std::vector<ResolvedOutput> outputs;
    if (wanted.isEmpty())
        errors.error(where, QStringLiteral("no outputs: the project defines none"));
    for (const QString& name : wanted) {
        const OutputSpec* spec = project.output(name);
        if (!spec) {
            QStringList known;
            for (const auto& o : project.outputs)
                known << o.name;
            errors.error(where,
                QStringLiteral("unknown output '%1' (the project has: %2)")
                    .arg(name, known.join(QStringLiteral(", "))));
            continue;
        }
        ResolvedOutput out;
        out.name = spec->name;
        out.unit = spec->unit;
        out.variable = model.resolveQuantity(spec->quantity);
        if (out.variable < 0) {
            errors.error(Subject::output(spec->name),
                QStringLiteral("unknown quantity '%1' (use ELEMENT.e, ELEMENT.f, ELEMENT.state, "
                               "TWOPORT.p1.e, BOND.e or a signal block name)")
                    .arg(spec->quantity));
            continue;
        }
        if (!spec->unit.isEmpty()) {
            auto unit = units::parse(spec->unit);
            if (!unit) {
                errors.error(Subject::output(spec->name), unit.errorText());
                continue;
            }
            out.scale = unit->scale;
            out.dimension = unit->dimension;
            out.dimensionKnown = true;
            out.siUnit = units::format(unit->dimension);
        } else if (const auto si = model.dimensions.quantity(spec->quantity)) {
            // No display unit: the quantity's SI unit from its domain.
            out.dimension = si->dimension;
            out.dimensionKnown = true;
            out.siUnit = si->unit;
        }
        outputs.push_back(out);
    }
    if (errors.hasErrors())
        return Result<std::vector<ResolvedOutput>>(errors);
    return outputs;
}

QString ratioUnit(const QString& numerator, const QString& denominator)
{
    if (denominator.isEmpty())
        return numerator;
    const bool compound = denominator.contains(QLatin1Char('*')) || denominator.contains(QLatin1Char('/'));
    return (numerator.isEmpty() ? QStringLiteral("1") : numerator) + QLatin1Char('/')
        + (compound ? QLatin1Char('(') + denominator + QLatin1Char(')') : denominator);
}

} // namespace paynter::analysis
