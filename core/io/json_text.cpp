#include "core/io/json_text.h"

namespace paynter::io {

JsonTree JsonTextNode::tree() const
{
    switch (type) {
    case JsonTree::Type::Null:
        return {};
    case JsonTree::Type::Bool:
        return JsonTree::ofBool(boolean);
    case JsonTree::Type::Number:
        return JsonTree::ofNumber(number);
    case JsonTree::Type::String:
        return JsonTree::ofString(string);
    case JsonTree::Type::Array: {
        JsonTree result = JsonTree::array();
        for (const auto& child : children)
            result.append(child.value.tree());
        return result;
    }
    case JsonTree::Type::Object: {
        JsonTree result = JsonTree::object();
        for (const auto& child : children)
            result.insert(child.key, child.value.tree());
        return result;
    }
    }
    return {};
}

const JsonTextNode* JsonTextNode::member(const QString& key) const
{
    if (type != JsonTree::Type::Object)
        return nullptr;
    for (const auto& child : children)
        if (child.key == key)
            return &child.value;
    return nullptr;
}

namespace {

    // Recursive descent over the UTF-8 bytes; any deviation from RFC 8259 fails the whole parse.
    class TextParser {
    public:
        explicit TextParser(const QByteArray& text)
            : m_text(text)
        {
        }

        std::optional<JsonTextNode> document()
        {
            JsonTextNode root;
            skipSpace();
            if (!value(root, 0))
                return std::nullopt;
            skipSpace();
            if (m_pos != m_text.size())
                return std::nullopt;
            return root;
        }

    private:
        const QByteArray& m_text;
        qsizetype m_pos = 0;

        bool atEnd() const { return m_pos >= m_text.size(); }
        char peek() const { return atEnd() ? '\0' : m_text[m_pos]; }

        void skipSpace()
        {
            while (!atEnd() && (peek() == ' ' || peek() == '\t' || peek() == '\n' || peek() == '\r'))
                ++m_pos;
        }

        bool literal(const char* word)
        {
            for (const char* c = word; *c; ++c, ++m_pos)
                if (peek() != *c)
                    return false;
            return true;
        }

        bool value(JsonTextNode& node, int depth)
        {
            if (depth > kMaxJsonTextDepth)
                return false;
            node.begin = m_pos;
            bool ok = false;
            switch (peek()) {
            case '{':
                node.type = JsonTree::Type::Object;
                ok = container(node, '}', depth);
                break;
            case '[':
                node.type = JsonTree::Type::Array;
                ok = container(node, ']', depth);
                break;
            case '"':
                node.type = JsonTree::Type::String;
                ok = string(node.string);
                break;
            case 't':
                node.type = JsonTree::Type::Bool;
                node.boolean = true;
                ok = literal("true");
                break;
            case 'f':
                node.type = JsonTree::Type::Bool;
                ok = literal("false");
                break;
            case 'n':
                ok = literal("null");
                break;
            default:
                node.type = JsonTree::Type::Number;
                ok = number(node.number);
            }
            node.end = m_pos;
            return ok;
        }

        bool container(JsonTextNode& node, char close, int depth)
        {
            ++m_pos; // the opening bracket
            skipSpace();
            if (peek() == close) {
                ++m_pos;
                return true;
            }
            for (;;) {
                JsonTextMember member;
                member.begin = m_pos;
                if (close == '}') {
                    if (peek() != '"' || !string(member.key))
                        return false;
                    skipSpace();
                    if (peek() != ':')
                        return false;
                    ++m_pos;
                    skipSpace();
                }
                if (!value(member.value, depth + 1))
                    return false;
                node.children.push_back(std::move(member));
                skipSpace();
                if (peek() == ',') {
                    ++m_pos;
                    skipSpace();
                    continue;
                }
                if (peek() != close)
                    return false;
                ++m_pos;
                return true;
            }
        }

        bool hex4(char16_t& unit)
        {
            if (m_pos + 4 > m_text.size())
                return false;
            bool ok = false;
            unit = static_cast<char16_t>(m_text.mid(m_pos, 4).toUShort(&ok, 16));
            m_pos += 4;
            return ok;
        }

        bool string(QString& out)
        {
            ++m_pos; // the opening quote
            QByteArray bytes;
            for (;;) {
                if (atEnd())
                    return false;
                const char c = m_text[m_pos++];
                if (c == '"')
                    break;
                if (static_cast<unsigned char>(c) < 0x20)
                    return false;
                if (c != '\\') {
                    bytes += c;
                    continue;
                }
                if (atEnd())
                    return false;
                const char escaped = m_text[m_pos++];
                switch (escaped) {
                case '"':
                case '\\':
                case '/':
                    bytes += escaped;
                    break;
                case 'b':
                    bytes += '\b';
                    break;
                case 'f':
                    bytes += '\f';
                    break;
                case 'n':
                    bytes += '\n';
                    break;
                case 'r':
                    bytes += '\r';
                    break;
                case 't':
                    bytes += '\t';
                    break;
                case 'u': {
                    char16_t units[2] = {};
                    if (!hex4(units[0]))
                        return false;
                    int count = 1;
                    if (QChar::isHighSurrogate(units[0]) && m_text.mid(m_pos, 2) == "\\u") {
                        m_pos += 2;
                        if (!hex4(units[1]))
                            return false;
                        count = 2;
                    }
                    bytes += QString(reinterpret_cast<const QChar*>(units), count).toUtf8();
                    break;
                }
                default:
                    return false;
                }
            }
            out = QString::fromUtf8(bytes);
            return true;
        }

        bool number(double& out)
        {
            const qsizetype start = m_pos;
            while (!atEnd()
                && ((peek() >= '0' && peek() <= '9') || peek() == '-' || peek() == '+' || peek() == '.'
                    || peek() == 'e' || peek() == 'E'))
                ++m_pos;
            if (m_pos == start)
                return false;
            bool ok = false;
            out = m_text.mid(start, m_pos - start).toDouble(&ok); // locale-independent
            return ok;
        }
    };

} // namespace

std::optional<JsonTextNode> parseJsonText(const QByteArray& text)
{
    return TextParser(text).document();
}

} // namespace paynter::io
