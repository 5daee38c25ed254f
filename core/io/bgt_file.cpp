#include "core/io/bgt_file.h"

#include <yaml-cpp/yaml.h>

#include <QRegularExpression>

namespace paynter::io::bgt {

namespace {

    QString text(const YAML::Node& node)
    {
        return QString::fromStdString(node.Scalar()).trimmed();
    }
    int lineOf(const YAML::Node& node)
    {
        return node.Mark().line + 1;
    }

    QStringList tokens(const QString& line)
    {
        static const QRegularExpression space(QStringLiteral("\\s+"));
        return line.trimmed().split(space, Qt::SkipEmptyParts);
    }

    class Parser {
    public:
        explicit Parser(const QString& sourceName)
            : m_source(sourceName)
        {
        }

        void error(int line, const QString& message)
        {
            m_errors.error(lineLocation(m_source, line), message);
        }
        const Diagnostics& errors() const { return m_errors; }

        // The scalar strings of a sequence (a missing key is an empty list).
        std::vector<std::pair<int, QString>> lines(const YAML::Node& model, const char* key)
        {
            std::vector<std::pair<int, QString>> out;
            const YAML::Node list = model[key];
            if (!list)
                return out;
            if (!list.IsSequence()) {
                error(lineOf(list), QStringLiteral("'%1' must be a list of strings").arg(QLatin1String(key)));
                return out;
            }
            for (const YAML::Node& item : list) {
                if (!item.IsScalar())
                    error(lineOf(item),
                        QStringLiteral("'%1': each entry must be a string").arg(QLatin1String(key)));
                else
                    out.emplace_back(lineOf(item), text(item));
            }
            return out;
        }

        void component(Model& model, int line, const QString& entry)
        {
            const QStringList t = tokens(entry);
            if (t.size() < 2) {
                error(
                    line, QStringLiteral("component '%1': expected 'NAME TEMPLATE [PARAMETERS]'").arg(entry));
                return;
            }
            ComponentLine c { line, t[0], t[1], {}, {} };
            for (qsizetype i = 2; i < t.size(); ++i) {
                const qsizetype eq = t[i].indexOf(QLatin1Char('='));
                if (eq < 0)
                    c.positional << t[i];
                else if (eq == 0 || eq == t[i].size() - 1 || t[i].indexOf(QLatin1Char('='), eq + 1) >= 0)
                    error(line,
                        QStringLiteral("component '%1': parameter '%2' is not VALUE or PARAM=VALUE")
                            .arg(c.name, t[i]));
                else
                    c.named.emplace_back(t[i].left(eq), t[i].mid(eq + 1));
            }
            model.components.push_back(std::move(c));
        }

        bool portEnd(int line, const QString& token, PortEnd& end)
        {
            const QStringList parts = token.split(QLatin1Char('.'));
            if (parts.size() > 2 || parts.contains(QString())) {
                error(line, QStringLiteral("bond end '%1': expected COMPONENT or COMPONENT.PORT").arg(token));
                return false;
            }
            end = { parts[0], parts.size() == 2 ? parts[1] : QString() };
            return true;
        }

        void bond(Model& model, int line, const QString& entry)
        {
            const QStringList t = tokens(entry);
            if (t.size() != 2) {
                error(line, QStringLiteral("bond '%1': expected 'TAIL HEAD'").arg(entry));
                return;
            }
            BondLine b { line, {}, {} };
            if (portEnd(line, t[0], b.tail) && portEnd(line, t[1], b.head))
                model.netlist.push_back(std::move(b));
        }

        void port(Model& model, int line, const QString& entry)
        {
            const QStringList t = tokens(entry);
            if (t.size() != 2) {
                error(line, QStringLiteral("port '%1': expected 'COMPONENT LABEL'").arg(entry));
                return;
            }
            model.ports.push_back({ line, t[0], t[1] });
        }

        Model model(const QString& key, const YAML::Node& node)
        {
            Model m { key, lineOf(node), {}, {}, {} };
            if (!node.IsMap()) {
                error(lineOf(node),
                    QStringLiteral("model '%1' must be a mapping with 'components', 'netlist' and 'ports'")
                        .arg(key));
                return m;
            }
            for (const auto& entry : node) {
                const QString k = text(entry.first);
                if (k != QLatin1String("components") && k != QLatin1String("netlist")
                    && k != QLatin1String("ports"))
                    error(lineOf(entry.first),
                        QStringLiteral("model '%1': unknown key '%2' (not supported)").arg(key, k));
            }
            for (const auto& [line, entry] : lines(node, "components"))
                component(m, line, entry);
            for (const auto& [line, entry] : lines(node, "netlist"))
                bond(m, line, entry);
            for (const auto& [line, entry] : lines(node, "ports"))
                port(m, line, entry);
            return m;
        }

    private:
        QString m_source;
        Diagnostics m_errors;
    };

} // namespace

const Model* File::model(const QString& key) const
{
    for (const Model& m : models)
        if (m.key == key)
            return &m;
    return nullptr;
}

QString lineLocation(const QString& sourceName, int line)
{
    return QStringLiteral("%1:%2").arg(sourceName).arg(line);
}

Result<File> parseFile(const QByteArray& bytes, const QString& sourceName)
{
    YAML::Node document;
    try {
        document = YAML::Load(bytes.toStdString());
    } catch (const YAML::Exception& e) {
        return Result<File>::failure(lineLocation(sourceName, e.mark.line + 1),
            QStringLiteral("not valid YAML: %1").arg(QString::fromStdString(e.msg)));
    }
    const YAML::Node& root = document; // const: operator[] must not add keys
    if (!root.IsMap())
        return Result<File>::failure(lineLocation(sourceName, 1),
            QStringLiteral("a BondGraphTools file is a YAML mapping with 'version', 'root' and 'models'"));
    Parser parser(sourceName);
    File file;
    try {
        const YAML::Node version = root["version"];
        if (!version || !version.IsScalar())
            parser.error(1, QStringLiteral("no 'version' (BondGraphTools files have version: 0.1)"));
        else if (text(version) != QLatin1String("0.1"))
            parser.error(lineOf(version),
                QStringLiteral("file format version %1 is not supported (only 0.1)").arg(text(version)));
        const YAML::Node rootName = root["root"];
        if (!rootName || !rootName.IsScalar())
            parser.error(1, QStringLiteral("no 'root' naming the model"));
        else
            file.rootName = text(rootName);
        const YAML::Node models = root["models"];
        if (!models || !models.IsMap()) {
            parser.error(models ? lineOf(models) : 1, QStringLiteral("no 'models' mapping"));
        } else {
            for (const auto& entry : models)
                file.models.push_back(parser.model(text(entry.first), entry.second));
        }
        for (const auto& entry : root) {
            const QString k = text(entry.first);
            if (k != QLatin1String("version") && k != QLatin1String("root") && k != QLatin1String("models"))
                parser.error(lineOf(entry.first), QStringLiteral("unknown key '%1' (not supported)").arg(k));
        }
    } catch (const YAML::Exception& e) {
        parser.error(e.mark.line + 1,
            QStringLiteral("unexpected YAML structure: %1").arg(QString::fromStdString(e.msg)));
    }
    if (parser.errors().hasErrors())
        return parser.errors();
    file.rootKey = file.model(QStringLiteral("/")) ? QStringLiteral("/") : file.rootName;
    if (!file.model(file.rootKey))
        return Result<File>::failure(lineLocation(sourceName, 1),
            QStringLiteral("the root model is neither models['/'] nor models['%1']").arg(file.rootName));
    return file;
}

} // namespace paynter::io::bgt
