#include "widgets/editor/slider_target.h"

#include "core/model/element_kind.h"

#include <QCoreApplication>

namespace paynter::widgets {

namespace {

    QString tr(const char* text)
    {
        return QCoreApplication::translate("SliderTarget", text);
    }

    bool hasKindParameter(const Element& element, const QString& parameter)
    {
        const auto& specs = kindInfo(element.kind).parameters;
        return std::any_of(
            specs.begin(), specs.end(), [&](const ParameterSpec& s) { return s.name == parameter; });
    }

    struct Expression {
        QString text, unit;
    };

    // What `definition` says for the override key (its parameter "k", an inner element's
    // "spring.C", a nested instance's "armA.k" or deeper), read the way the flattener applies
    // an override: a parameter first, else an inner element's parameter.
    std::optional<Expression> definitionDefault(const SubmodelDefinition& definition, const QString& key,
        const DefinitionLookup& definitions, int depth)
    {
        for (const params::Parameter& p : definition.parameters)
            if (p.name == key)
                return Expression { p.expression, p.unit };
        const qsizetype dot = key.indexOf(QLatin1Char('.'));
        const Element* inner = dot > 0 ? definition.graph.elementByName(key.left(dot)) : nullptr;
        if (!inner)
            return std::nullopt;
        const QString rest = key.mid(dot + 1);
        if (!isSubmodelInstance(inner->kind))
            return !rest.contains(QLatin1Char('.')) && hasKindParameter(*inner, rest)
                ? std::optional<Expression>(Expression {
                    inner->parameterExpression(rest), QString() }) // an element's parameters are in SI
                : std::nullopt;
        const SubmodelDefinition* nested
            = definitions && depth < 32 ? definitions(*inner) : nullptr; // 32: the flattener's depth limit
        std::optional<Expression> found
            = nested ? definitionDefault(*nested, rest, definitions, depth + 1) : std::nullopt;
        if (inner->parameters.contains(rest)) // the nested instance's own override wins over its definition
            return Expression { inner->parameters.value(rest), found ? found->unit : QString() };
        return found;
    }

} // namespace

std::optional<SliderTarget> sliderTarget(
    const Project& project, const QString& parameter, const DefinitionLookup& definitions, QString* why)
{
    const auto refuse = [&](const QString& reason) -> std::optional<SliderTarget> {
        if (why)
            *why = reason;
        return std::nullopt;
    };
    for (std::size_t i = 0; i < project.parameters.size(); ++i)
        if (project.parameters[i].name == parameter)
            return SliderTarget { .kind = SliderTarget::Kind::Global,
                .parameterIndex = static_cast<int>(i),
                .element = {},
                .key = parameter,
                .expression = project.parameters[i].expression,
                .unit = project.parameters[i].unit };
    const qsizetype dot = parameter.indexOf(QLatin1Char('.'));
    const Element* e = dot > 0 ? project.graph.elementByName(parameter.left(dot)) : nullptr;
    if (!e)
        return refuse(tr("there is no parameter %1").arg(parameter));
    const QString key = parameter.mid(dot + 1);
    if (!isSubmodelInstance(e->kind)) {
        if (key.contains(QLatin1Char('.')) || !hasKindParameter(*e, key))
            return refuse(tr("element '%1' has no parameter '%2'").arg(e->name, key));
        return SliderTarget { .kind = SliderTarget::Kind::ElementOwn,
            .parameterIndex = -1,
            .element = e->id,
            .key = key,
            .expression = e->parameterExpression(key),
            .unit = QString() };
    }
    // An instance: the slider sets its override, which the run reads as "instance.key" too.
    const SubmodelDefinition* definition = definitions ? definitions(*e) : nullptr;
    const auto fromDefinition
        = definition ? definitionDefault(*definition, key, definitions, 0) : std::nullopt;
    if (e->parameters.contains(key))
        return SliderTarget { .kind = SliderTarget::Kind::InstanceOverride,
            .parameterIndex = -1,
            .element = e->id,
            .key = key,
            .expression = e->parameters.value(key),
            .unit = fromDefinition ? fromDefinition->unit : QString() };
    if (!definition)
        return refuse(tr("the definition of submodel '%1' is not found, so %2 has no value to start from")
                          .arg(e->name, parameter));
    if (!fromDefinition)
        return refuse(tr("submodel '%1' (%2) has no parameter and no inner element's parameter '%3'")
                          .arg(e->name, definition->name, key));
    return SliderTarget { .kind = SliderTarget::Kind::InstanceOverride,
        .parameterIndex = -1,
        .element = e->id,
        .key = key,
        .expression = fromDefinition->text,
        .unit = fromDefinition->unit };
}

} // namespace paynter::widgets
