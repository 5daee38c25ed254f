#include "core/io/bgt_import.h"

#include "core/io/bgt_file.h"
#include "core/model/auto_layout.h"
#include "core/model/validation.h"

#include <QFile>
#include <QFileInfo>
#include <QLocale>

#include <map>
#include <set>

namespace paynter::io {

namespace {

    using namespace bgt;

    enum class Base { Se, Sf, C, I, R, TF, GY, Zero, One, SS };

    struct BaseParameter {
        QString name; // BondGraphTools' name
        QString defaultValue; // "" = a control variable when not given
    };

    struct BaseSpec {
        QString name; // after "base/"
        Base base;
        ElementKind kind;
        std::vector<BaseParameter> parameters; // in BondGraphTools' (positional) order
    };

    // BondGraphTools' components/base.json: parameter names, order and default values.
    const std::vector<BaseSpec>& baseSpecs()
    {
        using K = ElementKind;
        const auto s = [](const char* t) { return QString::fromLatin1(t); };
        static const std::vector<BaseSpec> specs {
            { s("Se"), Base::Se, K::Se, { { s("e"), {} } } },
            { s("Sf"), Base::Sf, K::Sf, { { s("f"), {} } } },
            { s("C"), Base::C, K::C, { { s("C"), s("1000") } } },
            { s("I"), Base::I, K::I, { { s("L"), s("2000") } } },
            { s("R"), Base::R, K::R, { { s("r"), s("1000") } } },
            { s("TF"), Base::TF, K::TF, { { s("r"), s("1") } } },
            { s("GY"), Base::GY, K::GY, { { s("R"), s("1") } } },
            { s("0"), Base::Zero, K::ZeroJunction, {} },
            { s("1"), Base::One, K::OneJunction, {} },
            { s("SS"), Base::SS, K::ZeroJunction, { { s("f"), {} }, { s("e"), {} } } },
        };
        return specs;
    }

    const BaseSpec* baseSpec(const QString& name)
    {
        for (const BaseSpec& spec : baseSpecs())
            if (spec.name == name)
                return &spec;
        return nullptr;
    }

    // Which way a bond may point at one of its ends ("in" = towards this element).
    enum class EndRule { Free, PreferIn, PreferOut, MustIn, MustOut };
    bool isMust(EndRule r)
    {
        return r == EndRule::MustIn || r == EndRule::MustOut;
    }

    struct Component {
        const ComponentLine* line = nullptr;
        ElementId id;
        const BaseSpec* spec = nullptr; // null for an instance of a compound model
        const Model* compound = nullptr;
    };

    struct End {
        PortRef ref;
        EndRule rule = EndRule::Free;
    };

    // A port label of BondGraphTools as a Paynter port name (labels may be numbers).
    QString portName(const QString& label)
    {
        return isValidName(label) ? label : QStringLiteral("port_") + label;
    }

    // A compound model's key ("/load", "load") as a definition name.
    QString definitionName(const QString& key)
    {
        QString name = key;
        while (name.startsWith(QLatin1Char('/')))
            name.remove(0, 1);
        name.replace(QLatin1Char('/'), QLatin1Char('_'));
        return isValidName(name)
            ? name
            : QStringLiteral("model_") + QString(name).replace(QLatin1Char('-'), QLatin1Char('_'));
    }

    bool isNumber(const QString& text)
    {
        bool ok = false;
        QLocale::c().toDouble(text, &ok);
        return ok;
    }

    // "2" -> "-2", "-2" -> "2", for GY r = -R.
    QString negated(const QString& value)
    {
        if (value.startsWith(QLatin1Char('-')))
            return value.mid(1);
        return QStringLiteral("-") + (value.startsWith(QLatin1Char('+')) ? value.mid(1) : value);
    }

    class ModelConverter {
    public:
        ModelConverter(const File& file, const Model& model, const QString& source, Diagnostics& errors,
            Diagnostics* notes)
            : m_file(file)
            , m_model(model)
            , m_source(source)
            , m_errors(errors)
            , m_notes(notes)
        {
        }

        void convert()
        {
            for (const ComponentLine& line : m_model.components)
                addComponent(line);
            for (const PortLine& line : m_model.ports)
                addPort(line);
            for (const ComponentLine& line : m_model.components)
                if (const auto it = m_components.find(line.name); it != m_components.end() && it->second.spec
                    && it->second.spec->base == Base::SS && !m_exposed.count(line.name))
                    error(line.line,
                        QStringLiteral("SS component '%1' is not one of the model's ports; only exposed SS "
                                       "components (a compound model's 'ports') are supported")
                            .arg(line.name));
            for (const BondLine& line : m_model.netlist)
                addBond(line);
            checkEveryPortBonded();
            layoutGraph(m_graph);
        }

        Graph graph() const { return m_graph; }
        std::vector<SubmodelPort> ports() const { return m_ports; }

    private:
        void error(int line, const QString& message)
        {
            m_errors.error(lineLocation(m_source, line), message);
        }
        void note(int line, const QString& message)
        {
            if (m_notes)
                m_notes->warning(lineLocation(m_source, line), message);
        }

        ElementId addElement(Element element)
        {
            element.id = m_graph.nextElementId();
            const ElementId id = element.id;
            m_graph.elements.emplace(id, std::move(element));
            return id;
        }

        void addComponent(const ComponentLine& line)
        {
            if (!isValidName(line.name)) {
                error(line.line,
                    QStringLiteral("component name '%1' is not a valid Paynter name (a letter or '_', then "
                                   "letters, digits or '_')")
                        .arg(line.name));
                return;
            }
            if (m_components.count(line.name)) {
                error(line.line, QStringLiteral("a second component named '%1'").arg(line.name));
                return;
            }
            Component component;
            component.line = &line;
            Element element;
            element.name = line.name;
            if (const Model* compound = m_file.model(line.templateName);
                compound && !line.templateName.startsWith(QLatin1String("base/"))) {
                if (!line.positional.isEmpty() || !line.named.empty()) {
                    error(line.line,
                        QStringLiteral("component '%1': compound model '%2' takes no parameters")
                            .arg(line.name, line.templateName));
                    return;
                }
                component.compound = compound;
                element.kind = ElementKind::Submodel;
                element.settings.insert(kDefinitionSetting, definitionName(compound->key));
            } else {
                const qsizetype slash = line.templateName.indexOf(QLatin1Char('/'));
                if (slash < 0) {
                    error(line.line,
                        QStringLiteral("component '%1': no model '%2' in this file, and not a library "
                                       "component (LIBRARY/NAME)")
                            .arg(line.name, line.templateName));
                    return;
                }
                const QString library = line.templateName.left(slash);
                const QString name = line.templateName.mid(slash + 1);
                if (library != QLatin1String("base")) {
                    error(line.line,
                        QStringLiteral("component '%1': template '%2' is from BondGraphTools' '%3' library; "
                                       "only 'base' components are supported")
                            .arg(line.name, line.templateName, library));
                    return;
                }
                component.spec = baseSpec(name);
                if (!component.spec) {
                    error(line.line,
                        QStringLiteral("component '%1': base/%2 is not supported (supported: Se, Sf, C, I, "
                                       "R, TF, GY, 0, 1, SS)")
                            .arg(line.name, name));
                    return;
                }
                element.kind = component.spec->kind;
                if (!setParameters(line, *component.spec, element))
                    return;
            }
            component.id = addElement(std::move(element));
            m_components.emplace(line.name, component);
        }

        // Positional values in the template's order, then PARAM=VALUE; values must be numbers.
        bool setParameters(const ComponentLine& line, const BaseSpec& spec, Element& element)
        {
            std::map<QString, QString> values;
            if (line.positional.size() > qsizetype(spec.parameters.size())) {
                error(line.line,
                    QStringLiteral("component '%1': %2 values given, base/%3 has %4 parameter(s)")
                        .arg(line.name)
                        .arg(line.positional.size())
                        .arg(spec.name)
                        .arg(spec.parameters.size()));
                return false;
            }
            for (qsizetype i = 0; i < line.positional.size(); ++i)
                values[spec.parameters[std::size_t(i)].name] = line.positional[i];
            for (const auto& [name, value] : line.named) {
                const bool known = std::any_of(
                    spec.parameters.begin(), spec.parameters.end(), [&name = name](const BaseParameter& p) {
                        return p.name == name;
                    }); // clang 14 cannot capture a binding implicitly
                if (!known) {
                    QStringList names;
                    for (const BaseParameter& p : spec.parameters)
                        names << p.name;
                    error(line.line,
                        QStringLiteral("component '%1': base/%2 has no parameter '%3' (its parameters: %4)")
                            .arg(line.name, spec.name, name,
                                names.isEmpty() ? QStringLiteral("none") : names.join(QStringLiteral(", "))));
                    return false;
                }
                values[name] = value;
            }
            for (const auto& [name, value] : values)
                if (!isNumber(value)) {
                    error(line.line,
                        QStringLiteral("component '%1': parameter %2 = '%3' is not a number; symbolic values "
                                       "are not supported")
                            .arg(line.name, name, value));
                    return false;
                }
            if (spec.base == Base::SS) {
                if (!values.empty()) {
                    error(line.line,
                        QStringLiteral(
                            "component '%1': SS values are not supported (an exposed SS is a port)")
                            .arg(line.name));
                    return false;
                }
                return true;
            }
            const auto value = [&](const BaseParameter& p) {
                const auto it = values.find(p.name);
                return it != values.end() ? it->second : p.defaultValue;
            };
            const BaseParameter* first = spec.parameters.empty() ? nullptr : &spec.parameters.front();
            if (!first)
                return true;
            const QString v = value(*first);
            switch (spec.base) {
            case Base::Se:
            case Base::Sf: {
                const QString parameter
                    = spec.base == Base::Se ? QStringLiteral("effort") : QStringLiteral("flow");
                if (v.isEmpty()) {
                    note(line.line,
                        QStringLiteral("%1 '%2' has no value: BondGraphTools makes it a control variable; "
                                       "imported as a source of 0 (set %2.%3, or drive an M%1 with a signal)")
                            .arg(spec.name, line.name, parameter));
                    element.parameters.insert(parameter, QStringLiteral("0"));
                } else {
                    element.parameters.insert(parameter, v);
                }
                return true;
            }
            case Base::C:
                element.parameters.insert(QStringLiteral("C"), v);
                return true;
            case Base::I:
                element.parameters.insert(QStringLiteral("I"), v);
                return true;
            case Base::R:
                element.parameters.insert(QStringLiteral("R"), v);
                return true;
            case Base::TF: // e_1 = r e_0: Paynter's e1 = n e2 with p1 = port 0, so n = 1/r
                element.parameters.insert(QStringLiteral("n"),
                    v.startsWith(QLatin1Char('-')) ? QStringLiteral("1/(%1)").arg(v)
                                                   : QStringLiteral("1/") + v);
                return true;
            case Base::GY: // e_0 = R f_1 with f_1 into port 1: Paynter's e1 = r f2 (f2 out of p2), so r = -R
                element.parameters.insert(QStringLiteral("r"), negated(v));
                return true;
            case Base::Zero:
            case Base::One:
            case Base::SS:
                return true;
            }
            return true;
        }

        void addPort(const PortLine& line)
        {
            const auto it = m_components.find(line.component);
            if (it == m_components.end()) {
                error(line.line,
                    QStringLiteral("port '%1': no component '%2' in model '%3'")
                        .arg(line.label, line.component, m_model.key));
                return;
            }
            if (!it->second.spec || it->second.spec->base != Base::SS) {
                error(line.line,
                    QStringLiteral(
                        "port '%1': component '%2' is not an SS; only SS components can be exposed")
                        .arg(line.label, line.component));
                return;
            }
            const QString name = portName(line.label);
            for (const SubmodelPort& p : m_ports)
                if (p.name == name) {
                    error(line.line, QStringLiteral("a second port labelled '%1'").arg(line.label));
                    return;
                }
            if (!m_exposed.insert(line.component).second) {
                error(line.line, QStringLiteral("SS component '%1' is exposed twice").arg(line.component));
                return;
            }
            SubmodelPort port;
            port.name = name;
            port.kind = PortKind::Power;
            port.element = line.component;
            port.description
                = QStringLiteral("BondGraphTools port %1 (SS %2)").arg(line.label, line.component);
            m_ports.push_back(std::move(port));
        }

        // The Paynter port and direction rule of one end of a netlist line.
        std::optional<End> resolve(const BondLine& line, const PortEnd& end)
        {
            const auto it = m_components.find(end.component);
            if (it == m_components.end()) {
                error(line.line,
                    QStringLiteral("bond: no component '%1' in model '%2'").arg(end.component, m_model.key));
                return std::nullopt;
            }
            const Component& c = it->second;
            const QString where
                = end.port.isEmpty() ? end.component : end.component + QLatin1Char('.') + end.port;
            const auto useOnce = [&](const QString& key) {
                if (m_used.insert(key).second)
                    return true;
                error(line.line, QStringLiteral("bond: port %1 is already bonded").arg(where));
                return false;
            };
            if (c.compound) {
                std::vector<const PortLine*> ports;
                for (const PortLine& p : c.compound->ports)
                    ports.push_back(&p);
                const PortLine* chosen = nullptr;
                if (end.port.isEmpty() && ports.size() == 1)
                    chosen = ports.front();
                for (const PortLine* p : ports)
                    if (!end.port.isEmpty() && p->label == end.port)
                        chosen = p;
                if (!chosen) {
                    QStringList labels;
                    for (const PortLine* p : ports)
                        labels << p->label;
                    error(line.line,
                        QStringLiteral("bond: %1: model '%2' has %3 (name one as %4.LABEL)")
                            .arg(where, c.compound->key,
                                labels.isEmpty()
                                    ? QStringLiteral("no ports")
                                    : QStringLiteral("ports ") + labels.join(QStringLiteral(", ")),
                                end.component));
                    return std::nullopt;
                }
                if (!useOnce(end.component + QLatin1Char('.') + chosen->label))
                    return std::nullopt;
                return End { { c.id, portName(chosen->label) }, EndRule::Free };
            }
            switch (c.spec->base) {
            case Base::One:
                if (end.port == QLatin1String("non_inverting"))
                    return End { { c.id, QStringLiteral("p") }, EndRule::MustIn };
                if (end.port == QLatin1String("inverting"))
                    return End { { c.id, QStringLiteral("p") }, EndRule::MustOut };
                error(line.line,
                    QStringLiteral("bond: %1: a 1-junction's port must be 'inverting' or 'non_inverting'")
                        .arg(where));
                return std::nullopt;
            case Base::Zero:
            case Base::SS:
                if (!end.port.isEmpty() && !(c.spec->base == Base::Zero && isNumber(end.port))
                    && !(c.spec->base == Base::SS && end.port == QLatin1String("0"))) {
                    error(line.line,
                        QStringLiteral("bond: %1: a %2 has no port '%3'")
                            .arg(where,
                                c.spec->base == Base::SS ? QStringLiteral("SS")
                                                         : QStringLiteral("0-junction"),
                                end.port));
                    return std::nullopt;
                }
                if (!end.port.isEmpty() && !useOnce(where))
                    return std::nullopt;
                if (c.spec->base == Base::SS && !useOnce(end.component))
                    return std::nullopt;
                return End { { c.id, QStringLiteral("p") }, EndRule::Free };
            case Base::TF:
            case Base::GY:
                if (end.port != QLatin1String("0") && end.port != QLatin1String("1")) {
                    error(line.line, QStringLiteral("bond: %1: a two-port's port must be 0 or 1").arg(where));
                    return std::nullopt;
                }
                if (!useOnce(end.component + QLatin1Char('.') + end.port))
                    return std::nullopt;
                return end.port == QLatin1String("0")
                    ? End { { c.id, QStringLiteral("p1") }, EndRule::PreferIn }
                    : End { { c.id, QStringLiteral("p2") }, EndRule::PreferOut };
            case Base::Se:
            case Base::Sf:
            case Base::C:
            case Base::I:
            case Base::R:
                if (!end.port.isEmpty() && end.port != QLatin1String("0")) {
                    error(line.line, QStringLiteral("bond: %1: a one-port's only port is 0").arg(where));
                    return std::nullopt;
                }
                if (!useOnce(end.component))
                    return std::nullopt;
                return End { { c.id, QStringLiteral("p") },
                    c.spec->base == Base::Se || c.spec->base == Base::Sf ? EndRule::PreferOut
                                                                         : EndRule::PreferIn };
            }
            return std::nullopt;
        }

        void addPaynterBond(const PortRef& from, const PortRef& to)
        {
            Bond bond;
            bond.id = m_graph.nextBondId();
            bond.from = from;
            bond.to = to;
            m_graph.bonds.emplace(bond.id, bond);
        }

        QString adapterName(const QString& a, const QString& b) const
        {
            const QString base = QStringLiteral("%1_%2_link").arg(a, b);
            QString name = base;
            for (int k = 2; m_components.count(name) || m_graph.elementByName(name); ++k)
                name = base + QString::number(k);
            return name;
        }

        void addBond(const BondLine& line)
        {
            const auto tail = resolve(line, line.tail);
            const auto head = resolve(line, line.head);
            if (!tail || !head)
                return;
            if (isMust(tail->rule) && tail->rule == head->rule) {
                // Both ends want the bond in (or both out): through a 0-junction with two bonds
                // out of it (into it), whose flows are opposite, as BondGraphTools' are.
                Element adapter;
                adapter.kind = ElementKind::ZeroJunction;
                adapter.name = adapterName(line.tail.component, line.head.component);
                const PortRef middle { addElement(std::move(adapter)), QStringLiteral("p") };
                if (tail->rule == EndRule::MustIn) {
                    addPaynterBond(middle, tail->ref);
                    addPaynterBond(middle, head->ref);
                } else {
                    addPaynterBond(tail->ref, middle);
                    addPaynterBond(head->ref, middle);
                }
                note(line.line,
                    QStringLiteral("bond %1 %2 joins two %3 ports; imported through the 0-junction '%4'")
                        .arg(line.tail.component, line.head.component,
                            tail->rule == EndRule::MustIn ? QStringLiteral("non_inverting")
                                                          : QStringLiteral("inverting"),
                            m_graph.elements.rbegin()->second.name));
                return;
            }
            bool headToTail = false;
            if (isMust(tail->rule) || isMust(head->rule))
                headToTail = tail->rule == EndRule::MustIn || head->rule == EndRule::MustOut;
            else
                headToTail = !(tail->rule == EndRule::PreferOut || head->rule == EndRule::PreferIn)
                    && (tail->rule == EndRule::PreferIn || head->rule == EndRule::PreferOut);
            if (headToTail)
                addPaynterBond(head->ref, tail->ref);
            else
                addPaynterBond(tail->ref, head->ref);
        }

        void checkEveryPortBonded()
        {
            for (const ComponentLine& line : m_model.components) {
                const auto it = m_components.find(line.name);
                if (it == m_components.end())
                    continue;
                const Component& c = it->second;
                QStringList missing;
                if (c.compound) {
                    for (const PortLine& p : c.compound->ports)
                        if (!m_used.count(line.name + QLatin1Char('.') + p.label))
                            missing << p.label;
                } else if (c.spec->base == Base::TF || c.spec->base == Base::GY) {
                    for (const char* p : { "0", "1" })
                        if (!m_used.count(line.name + QLatin1Char('.') + QLatin1String(p)))
                            missing << QLatin1String(p);
                } else if (c.spec->base != Base::Zero && c.spec->base != Base::One
                    && !m_used.count(line.name)) {
                    missing << QStringLiteral("0");
                }
                if (!missing.isEmpty())
                    error(line.line,
                        QStringLiteral("component '%1': port(s) %2 not bonded")
                            .arg(line.name, missing.join(QStringLiteral(", "))));
            }
        }

        const File& m_file;
        const Model& m_model;
        QString m_source;
        Diagnostics& m_errors;
        Diagnostics* m_notes;
        Graph m_graph;
        std::vector<SubmodelPort> m_ports;
        std::map<QString, Component> m_components;
        std::set<QString> m_exposed; // SS components named by `ports`
        std::set<QString> m_used; // ports already bonded ("C1", "TF1.0", "kcl.2", "load.A")
    };

    // Compound models the root uses, each after the ones it uses; a cycle is an error.
    void orderModels(const File& file, const Model& model, const QString& source,
        std::vector<const Model*>& order, std::set<QString>& open, Diagnostics& errors)
    {
        open.insert(model.key);
        for (const ComponentLine& line : model.components) {
            if (line.templateName.startsWith(QLatin1String("base/")))
                continue;
            const Model* child = file.model(line.templateName);
            if (!child)
                continue;
            if (open.count(child->key)) {
                errors.error(lineLocation(source, line.line),
                    QStringLiteral("component '%1': model '%2' contains itself").arg(line.name, child->key));
                continue;
            }
            if (std::find(order.begin(), order.end(), child) == order.end())
                orderModels(file, *child, source, order, open, errors);
        }
        open.erase(model.key);
        order.push_back(&model);
    }

    // Storage states over the hierarchy, as the flattened model names them ("load.C1").
    void collectStorage(
        const File& file, const Model& model, const QString& prefix, QStringList& names, int depth)
    {
        if (depth > 64)
            return;
        for (const ComponentLine& line : model.components) {
            if (line.templateName == QLatin1String("base/C") || line.templateName == QLatin1String("base/I"))
                names << prefix + line.name;
            else if (const Model* child = file.model(line.templateName);
                     child && !line.templateName.startsWith(QLatin1String("base/")))
                collectStorage(file, *child, prefix + line.name + QLatin1Char('.'), names, depth + 1);
        }
    }

    void addDefaultStudy(const File& file, const Model& root, Project& project)
    {
        QStringList storage;
        collectStorage(file, root, QString(), storage, 0);
        for (const QString& name : storage) {
            OutputSpec output;
            output.name
                = QString(name).replace(QLatin1Char('.'), QLatin1Char('_')) + QStringLiteral("_state");
            output.quantity = name + QStringLiteral(".state");
            project.outputs.push_back(std::move(output));
        }
        Experiment experiment;
        experiment.name = QStringLiteral("simulate");
        experiment.description
            = QStringLiteral("the storage states from rest (BondGraphTools files hold no experiments)");
        experiment.stop = 10.0;
        experiment.outputInterval = 0.01;
        project.experiments.push_back(std::move(experiment));
    }

} // namespace

Result<Project> importBondGraphTools(const QByteArray& text, const QString& sourceName, Diagnostics* notes)
{
    auto parsed = bgt::parseFile(text, sourceName);
    if (!parsed)
        return parsed.errors();
    const File& file = parsed.value();
    const Model& root = *file.model(file.rootKey);
    Diagnostics errors;
    std::vector<const Model*> order;
    std::set<QString> open;
    orderModels(file, root, sourceName, order, open, errors);

    Project project;
    project.name = file.rootName;
    project.description
        = QStringLiteral("Imported from the BondGraphTools model %1").arg(QFileInfo(sourceName).fileName());
    std::set<QString> definitionNames;
    for (const Model* model : order) {
        ModelConverter converter(file, *model, sourceName, errors, notes);
        converter.convert();
        if (model == &root) {
            project.graph = converter.graph();
            project.ports = converter.ports();
            continue;
        }
        SubmodelDefinition definition;
        definition.name = definitionName(model->key);
        if (!definitionNames.insert(definition.name).second)
            errors.error(lineLocation(sourceName, model->line),
                QStringLiteral("model '%1': a second model named '%2' after conversion")
                    .arg(model->key, definition.name));
        definition.description = QStringLiteral("BondGraphTools model '%1'").arg(model->key);
        definition.graph = converter.graph();
        definition.ports = converter.ports();
        project.submodels.push_back(std::move(definition));
    }
    if (errors.hasErrors())
        return errors;
    addDefaultStudy(file, root, project);
    return project;
}

Result<Project> importBondGraphToolsFile(const QString& path, Diagnostics* notes)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return Result<Project>::failure(path, QStringLiteral("cannot read: %1").arg(f.errorString()));
    return importBondGraphTools(f.readAll(), path, notes);
}

} // namespace paynter::io
