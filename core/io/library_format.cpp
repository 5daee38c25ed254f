#include "core/io/library_format.h"

#include "core/io/json_reader.h"
#include "core/io/project_reader.h"
#include "core/model/domain.h"
#include "core/model/validation.h"
#include "core/util/text.h"

#include <QSet>

namespace paynter::io {

namespace {

    using text::quoted;

    QString prefixed(const QString& prefix, const QString& location)
    {
        return location.isEmpty() ? prefix : prefix + QLatin1Char('.') + location;
    }

    void readPorts(JsonReader& json, const QJsonObject& root, const QString& path, const Graph& graph,
        std::vector<SubmodelPort>& ports)
    {
        const auto value = json.lookup(root, path, QStringLiteral("ports"), Presence::Optional, {});
        if (!value)
            return;
        const QString arrayPath = memberPath(path, QStringLiteral("ports"));
        const auto array = json.asArray(*value, arrayPath);
        if (!array)
            return;
        QSet<QString> names;
        for (qsizetype i = 0; i < array->size(); ++i) {
            const QString portPath = itemPath(arrayPath, i);
            const auto object = json.asObject(array->at(i), portPath);
            if (!object)
                continue;
            json.checkKeys(*object, portPath, { "name", "kind", "domain", "element", "port", "description" });
            SubmodelPort port;
            if (json.readString(*object, portPath, QStringLiteral("name"), Presence::Required, port.name)) {
                if (!isValidName(port.name))
                    json.error(memberPath(portPath, QStringLiteral("name")),
                        QStringLiteral("invalid port name %1: expected an identifier")
                            .arg(quoted(port.name)));
                else if (names.contains(port.name))
                    json.error(memberPath(portPath, QStringLiteral("name")),
                        QStringLiteral("duplicate port name %1; port names must be unique")
                            .arg(quoted(port.name)));
                names.insert(port.name);
            }
            QString kind;
            if (json.readString(*object, portPath, QStringLiteral("kind"), Presence::Optional, kind)
                && !kind.isEmpty() && !portKindFromName(kind, port.kind))
                json.error(memberPath(portPath, QStringLiteral("kind")),
                    QStringLiteral("unknown port kind %1; expected power, input or output")
                        .arg(quoted(kind)));
            if (json.readString(*object, portPath, QStringLiteral("domain"), Presence::Optional, port.domain)
                && !port.domain.isEmpty()) {
                if (port.kind != PortKind::Power)
                    json.error(memberPath(portPath, QStringLiteral("domain")),
                        QStringLiteral("only power ports have a domain"));
                else if (!domainFromName(port.domain))
                    json.error(memberPath(portPath, QStringLiteral("domain")),
                        QStringLiteral("unknown domain %1; expected one of: %2")
                            .arg(quoted(port.domain), domainNames().join(QStringLiteral(", "))));
            }
            if (json.readString(
                    *object, portPath, QStringLiteral("element"), Presence::Required, port.element)
                && !graph.elementByName(port.element))
                json.error(memberPath(portPath, QStringLiteral("element")),
                    QStringLiteral("no element is named %1").arg(quoted(port.element)));
            json.readString(*object, portPath, QStringLiteral("port"), Presence::Optional, port.port);
            json.readString(
                *object, portPath, QStringLiteral("description"), Presence::Optional, port.description);
            ports.push_back(std::move(port));
        }
    }

    void readDefinition(const QJsonValue& value, const QString& path, QSet<QString>& names, Project& project,
        Diagnostics& errors, Diagnostics* notes)
    {
        JsonReader json(errors, notes);
        const auto object = json.asObject(value, path);
        if (!object)
            return;
        for (const char* ignored : { "formatVersion", "outputs", "experiments", "ui" })
            if (object->contains(QLatin1String(ignored)) && notes)
                notes->warning(memberPath(path, QLatin1String(ignored)),
                    QStringLiteral(
                        "ignored: a submodel definition has name, description, parameters, elements, bonds "
                        "and ports; outputs and experiments belong to the project"));
        SubmodelDefinition definition;
        if (json.readString(*object, path, QStringLiteral("name"), Presence::Required, definition.name)) {
            if (!isValidName(definition.name))
                json.error(memberPath(path, QStringLiteral("name")),
                    QStringLiteral("invalid submodel name %1: expected an identifier")
                        .arg(quoted(definition.name)));
            else if (names.contains(definition.name))
                json.error(memberPath(path, QStringLiteral("name")),
                    QStringLiteral("duplicate submodel name %1; names must be unique")
                        .arg(quoted(definition.name)));
            names.insert(definition.name);
        }
        // The body reads like a project, with its own ids and names; locations get the
        // definition's path in front.
        Diagnostics bodyErrors;
        Diagnostics bodyNotes;
        QJsonObject body = *object;
        for (const char* ignored : { "formatVersion", "outputs", "experiments", "ui" })
            body.remove(QLatin1String(ignored));
        Project read = readProjectObject(body, bodyErrors, notes ? &bodyNotes : nullptr);
        for (const Diagnostic& d : bodyErrors)
            errors.add({ d.severity, prefixed(path, d.location), d.message, d.subject });
        if (notes)
            for (const Diagnostic& d : bodyNotes)
                notes->add({ d.severity, prefixed(path, d.location), d.message, d.subject });
        if (!read.submodels.empty())
            json.error(memberPath(path, QStringLiteral("submodels")),
                QStringLiteral("submodel definitions do not nest; put %1 in the project's \"submodels\"")
                    .arg(quoted(read.submodels.front().name)));
        definition.description = read.description;
        definition.parameters = std::move(read.parameters);
        definition.graph = std::move(read.graph);
        definition.ports = std::move(read.ports);
        project.submodels.push_back(std::move(definition));
    }

} // namespace

void readSubmodelSections(const QJsonObject& root, Project& project, Diagnostics& errors, Diagnostics* notes)
{
    JsonReader json(errors, notes);
    readPorts(json, root, QString(), project.graph, project.ports);
    const auto value = json.lookup(root, QString(), QStringLiteral("submodels"), Presence::Optional, {});
    if (!value)
        return;
    const auto array = json.asArray(*value, QStringLiteral("submodels"));
    if (!array)
        return;
    QSet<QString> names;
    for (qsizetype i = 0; i < array->size(); ++i)
        readDefinition(array->at(i), itemPath(QStringLiteral("submodels"), i), names, project, errors, notes);
}

} // namespace paynter::io
