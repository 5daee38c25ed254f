#include "core/model/embed_component.h"

#include <QFileInfo>
#include <QRegularExpression>

#include <map>

namespace paynter {

namespace {

    // "pzt-actuator" -> "pzt_actuator": a definition name is an identifier.
    QString identifierFrom(const QString& text)
    {
        QString name = text;
        name.replace(QRegularExpression(QStringLiteral("[^A-Za-z0-9_]")), QStringLiteral("_"));
        if (name.isEmpty() || name.front().isDigit())
            name.prepend(QLatin1Char('c'));
        return name;
    }

    void renameDefinitionUses(Graph& graph, const std::map<QString, QString>& renamed)
    {
        for (auto& [id, e] : graph.elements)
            if (isSubmodelInstance(e.kind))
                if (const auto it = renamed.find(e.settings.value(kDefinitionSetting)); it != renamed.end())
                    e.settings.insert(kDefinitionSetting, it->second);
    }

    // The name `definition` has once added to `project`: its own when free, that of an
    // identical definition already there (shared), else the first free one of name_2, name_3, ...
    QString nameIn(const Project& project, const SubmodelDefinition& definition, bool& shared)
    {
        const SubmodelDefinition* same = project.submodel(definition.name);
        shared = same && *same == definition;
        QString name = definition.name;
        for (int n = 2; !shared && project.submodel(name); ++n)
            name = QStringLiteral("%1_%2").arg(definition.name).arg(n);
        return name;
    }

} // namespace

Result<EmbeddedComponent> embedLibraryComponent(
    const Project& project, ElementId instance, const LibraryComponent& component)
{
    const Element* e = project.graph.element(instance);
    const QString library = e ? e->settings.value(kLibrarySetting) : QString();
    if (!e || !isSubmodelInstance(e->kind) || library.isEmpty())
        return Result<EmbeddedComponent>::failure(
            Subject::element(e ? e->name : QString::number(instance.value)),
            QStringLiteral("is not an instance of a library component"));
    if (!component.project || QFileInfo(component.path).completeBaseName() != library)
        return Result<EmbeddedComponent>::failure(
            Subject::element(e->name), QStringLiteral("the component given is not '%1'").arg(library));
    const Project& source = *component.project;

    EmbeddedComponent embedded { project, {} };
    Project& target = embedded.project;
    // The definitions the component's graph uses, under the names they get here.
    std::map<QString, QString> renamed;
    const std::size_t firstAdded = target.submodels.size();
    for (const SubmodelDefinition& used : source.submodels) {
        bool shared = false;
        const QString name = nameIn(target, used, shared);
        if (name != used.name)
            renamed[used.name] = name;
        if (!shared) {
            target.submodels.push_back(used);
            target.submodels.back().name = name;
        }
    }
    for (std::size_t i = firstAdded; i < target.submodels.size(); ++i)
        renameDefinitionUses(target.submodels[i].graph, renamed);

    SubmodelDefinition definition;
    definition.name = identifierFrom(library);
    definition.description = source.description.isEmpty() ? source.name : source.description;
    definition.parameters = source.parameters;
    definition.graph = source.graph;
    definition.ports = source.ports;
    renameDefinitionUses(definition.graph, renamed);
    bool shared = false;
    embedded.definition = nameIn(target, definition, shared);
    if (!shared) {
        definition.name = embedded.definition;
        target.submodels.push_back(std::move(definition));
    }

    Element& embeddedInstance = target.graph.elements.at(instance);
    embeddedInstance.settings.remove(kLibrarySetting);
    embeddedInstance.settings.insert(kDefinitionSetting, embedded.definition);
    return embedded;
}

} // namespace paynter
