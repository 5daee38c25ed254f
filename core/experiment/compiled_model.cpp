#include "core/experiment/compiled_model.h"

#include "core/equations/system_builder.h"
#include "core/experiment/parameter_sanity.h"
#include "core/io/library.h"
#include "core/model/validation.h"

namespace paynter {

Result<CompiledModel> CompiledModel::build(const Project& unflattened,
    const QMap<QString, QString>& overrides, const QString& modelName, const QString& sourceDirectory)
{
    std::optional<FlatModel> flattened;
    if (needsFlattening(unflattened, modelName)) {
        auto flat = io::flattenProject(unflattened, modelName, sourceDirectory);
        if (!flat)
            return Result<CompiledModel>(flat.errors());
        flattened = std::move(flat.value());
    }
    const Project& project = flattened ? flattened->project : unflattened;
    Diagnostics structure = validateStructure(project.graph);
    if (structure.hasErrors())
        return Result<CompiledModel>(structure);
    auto assignment = causality::assign(project.graph);
    if (!assignment)
        return Result<CompiledModel>(assignment.errors());
    auto system = equations::buildSystem(project, assignment.value(), overrides);
    if (!system)
        return Result<CompiledModel>(system.errors());
    // Before anything runs: a zero mass is a clear message here, a division by zero later.
    const Diagnostics values = checkParameterValues(project.graph, system.value());
    if (values.hasErrors())
        return Result<CompiledModel>(values);
    auto tape = equations::Tape::compile(system.value());
    if (!tape)
        return Result<CompiledModel>(tape.errors());

    CompiledModel model { std::move(assignment.value()), std::move(system.value()), std::move(tape.value()),
        {} };
    model.structureNotes = structure;
    model.tape.setParameters(model.system.parameters.values());
    model.dimensions = checkDimensions(project, model.system.parameters);
    for (ElementId id : model.causality.derivativeStorage)
        model.causalityNotes.warning(Subject::element(project.graph.element(id)->name),
            QStringLiteral(
                "derivative causality; its state is not independent and is eliminated symbolically"));
    for (const auto& loop : model.system.loops()) {
        QStringList names(loop.begin(), loop.end());
        model.causalityNotes.warning(QString(),
            QStringLiteral("algebraic loop in %1; solved by Newton's method at every evaluation")
                .arg(names.join(QStringLiteral(", "))));
    }
    model.notes = model.structureNotes;
    model.notes.append(values);
    model.notes.append(model.causalityNotes);
    // Last: `project` may refer to the flattened copy being moved.
    model.flat = flattened ? std::move(flattened->project) : project;
    return model;
}

std::optional<CompiledModel> CompiledModel::withParameters(const QMap<QString, QString>& expressions) const
{
    CompiledModel changed = *this;
    // A number for a number keeps every unit: the dimension check (a sixth of a sweep
    // point's time on the flagship) need not run again.
    const auto isNumber = [](const QString& text) {
        bool ok = false;
        text.trimmed().toDouble(&ok);
        return ok;
    };
    bool numbersOnly = true;
    for (auto it = expressions.begin(); it != expressions.end(); ++it) {
        const int index = changed.system.parameters.indexOf(it.key());
        if (index < 0)
            return std::nullopt;
        numbersOnly = numbersOnly && isNumber(changed.system.parameters.parameter(index).expression)
            && isNumber(it.value());
        if (changed.system.parameters.setExpression(index, it.value()).hasErrors())
            return std::nullopt;
    }
    const Diagnostics values = checkParameterValues(changed.flat.graph, changed.system);
    if (values.hasErrors())
        return std::nullopt;
    auto& system = changed.system;
    for (std::size_t k = 0; k < system.breakpoints.size(); ++k)
        if (const int p = system.breakpointParameters[k]; p >= 0)
            system.breakpoints[k] = system.parameters.value(p);
    changed.tape.setParameters(system.parameters.values());
    if (!numbersOnly)
        changed.dimensions = checkDimensions(changed.flat, system.parameters);
    changed.notes = changed.structureNotes;
    changed.notes.append(values);
    changed.notes.append(changed.causalityNotes);
    return changed;
}

int CompiledModel::resolveQuantity(const QString& quantity) const
{
    return system.findVariable(quantity);
}

} // namespace paynter
