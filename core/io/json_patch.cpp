#include "core/io/json_patch.h"

#include "core/io/json_text.h"

#include <QHash>

#include <algorithm>

namespace paynter::io {

namespace {

    // An array item's identity: its "id", else its "name"; "" if it has neither.
    QString identity(const JsonTree& item)
    {
        if (item.type != JsonTree::Type::Object)
            return {};
        if (const JsonTree* id = item.member(QStringLiteral("id")); id && id->type == JsonTree::Type::Number)
            return QStringLiteral("id:") + QString::fromLatin1(formatJsonNumber(id->number));
        if (const JsonTree* name = item.member(QStringLiteral("name"));
            name && name->type == JsonTree::Type::String)
            return QStringLiteral("name:") + name->string;
        return {};
    }

    QString identity(const JsonTextNode& item)
    {
        if (const JsonTextNode* id = item.member(QStringLiteral("id"));
            id && id->type == JsonTree::Type::Number)
            return QStringLiteral("id:") + QString::fromLatin1(formatJsonNumber(id->number));
        if (const JsonTextNode* name = item.member(QStringLiteral("name"));
            name && name->type == JsonTree::Type::String)
            return QStringLiteral("name:") + name->string;
        return {};
    }

    // What matches an item of base with one of mine: its identity, else its whole content.
    QString matchToken(const JsonTree& item)
    {
        const QString id = identity(item);
        return id.isEmpty() ? QStringLiteral("=") + QString::fromUtf8(formatJson(item, 0, true)) : id;
    }

    // One step of turning base's items into mine's: keep (and patch) base[b] as mine[m], drop
    // base[b] (m = -1) or insert mine[m] (b = -1).
    struct Step {
        qsizetype b = -1;
        qsizetype m = -1;
    };

    // Larger middles (after the common prefix and suffix) are replaced whole rather than
    // aligned: the longest common subsequence costs their product in time and memory.
    constexpr qsizetype kMaxAlignedProduct = qsizetype(4) * 1000 * 1000;

    std::vector<Step> align(const std::vector<JsonTree>& base, const std::vector<JsonTree>& mine)
    {
        std::vector<QString> b, m;
        for (const auto& item : base)
            b.push_back(matchToken(item));
        for (const auto& item : mine)
            m.push_back(matchToken(item));
        const auto nb = static_cast<qsizetype>(b.size());
        const auto nm = static_cast<qsizetype>(m.size());
        qsizetype prefix = 0;
        while (prefix < nb && prefix < nm && b[prefix] == m[prefix])
            ++prefix;
        qsizetype suffix = 0;
        while (suffix < nb - prefix && suffix < nm - prefix && b[nb - 1 - suffix] == m[nm - 1 - suffix])
            ++suffix;
        const qsizetype rb = nb - prefix - suffix;
        const qsizetype rm = nm - prefix - suffix;

        std::vector<Step> middle;
        if (rb * rm <= kMaxAlignedProduct) {
            // lcs[i][j]: the longest common subsequence of b[prefix + i ..] and m[prefix + j ..].
            std::vector<std::vector<int>> lcs(rb + 1, std::vector<int>(rm + 1, 0));
            for (qsizetype i = rb - 1; i >= 0; --i)
                for (qsizetype j = rm - 1; j >= 0; --j)
                    lcs[i][j] = b[prefix + i] == m[prefix + j] ? lcs[i + 1][j + 1] + 1
                                                               : std::max(lcs[i + 1][j], lcs[i][j + 1]);
            qsizetype i = 0, j = 0;
            while (i < rb || j < rm) {
                if (i < rb && j < rm && b[prefix + i] == m[prefix + j]) {
                    middle.push_back({ prefix + i++, prefix + j++ });
                } else if (j == rm || (i < rb && lcs[i + 1][j] >= lcs[i][j + 1])) {
                    middle.push_back({ prefix + i++, -1 });
                } else {
                    middle.push_back({ -1, prefix + j++ });
                }
            }
        } else {
            for (qsizetype i = 0; i < rb; ++i)
                middle.push_back({ prefix + i, -1 });
            for (qsizetype j = 0; j < rm; ++j)
                middle.push_back({ -1, prefix + j });
        }

        // A run of removals next to a run of insertions is an edit of the items in place (a
        // renamed parameter, a changed coordinate), so that it keeps its layout.
        std::vector<Step> steps;
        for (qsizetype i = 0; i < prefix; ++i)
            steps.push_back({ i, i });
        for (std::size_t k = 0; k < middle.size();) {
            if (middle[k].b >= 0 && middle[k].m >= 0) {
                steps.push_back(middle[k++]);
                continue;
            }
            std::vector<qsizetype> removed, inserted;
            for (; k < middle.size() && (middle[k].b < 0 || middle[k].m < 0); ++k)
                (middle[k].b >= 0 ? removed.push_back(middle[k].b) : inserted.push_back(middle[k].m));
            const std::size_t paired = std::min(removed.size(), inserted.size());
            for (std::size_t p = 0; p < paired; ++p)
                steps.push_back({ removed[p], inserted[p] });
            for (std::size_t p = paired; p < removed.size(); ++p)
                steps.push_back({ removed[p], -1 });
            for (std::size_t p = paired; p < inserted.size(); ++p)
                steps.push_back({ -1, inserted[p] });
        }
        for (qsizetype i = 0; i < suffix; ++i)
            steps.push_back({ nb - suffix + i, nm - suffix + i });
        return steps;
    }

    // A piece of a rewritten container: a member or item of the text (t >= 0), possibly with a
    // new value, or a new one (t = -1).
    struct Piece {
        qsizetype t = -1;
        QByteArray text;
    };

    class Patcher {
    public:
        explicit Patcher(const QByteArray& text)
            : m_text(text)
        {
        }

        QByteArray value(
            const JsonTextNode& t, const JsonTree& base, const JsonTree& mine, bool compact) const
        {
            if (base == mine)
                return slice(t.begin, t.end);
            const bool sameContainer = mine.isContainer() && t.type == mine.type && base.type == mine.type;
            if (sameContainer && !t.children.empty() && !mine.isEmptyContainer())
                return mine.type == JsonTree::Type::Object ? object(t, base, mine) : array(t, base, mine);
            return formatJson(mine, indentOfLine(t.begin), compact);
        }

    private:
        const QByteArray& m_text;

        QByteArray slice(qsizetype from, qsizetype to) const { return m_text.mid(from, to - from); }

        bool singleLine(const JsonTextNode& t) const { return !slice(t.begin, t.end).contains('\n'); }

        int indentOfLine(qsizetype pos) const
        {
            qsizetype start = pos;
            while (start > 0 && m_text[start - 1] != '\n')
                --start;
            int indent = 0;
            while (start + indent < pos && (m_text[start + indent] == ' ' || m_text[start + indent] == '\t'))
                ++indent;
            return indent;
        }

        // The column of the container's members: that of its last member if it starts its line.
        int childIndent(const JsonTextNode& t) const
        {
            const qsizetype begin = t.children.back().begin;
            const int indent = indentOfLine(begin);
            qsizetype lineStart = begin;
            while (lineStart > 0 && m_text[lineStart - 1] != '\n')
                --lineStart;
            return lineStart + indent == begin ? indent : indentOfLine(t.begin) + 2;
        }

        // A new value goes on one line if the container is on one line, or if its neighbour is a
        // container on one line (the hand-written `{ "id": 1, ... }` rows of the examples).
        bool compactBeside(const JsonTextNode& t, const std::vector<Piece>& pieces, std::size_t at) const
        {
            if (singleLine(t))
                return true;
            for (std::size_t k = at; k-- > 0;)
                if (pieces[k].t >= 0) {
                    const JsonTextNode& n = t.children[pieces[k].t].value;
                    return n.type == JsonTree::Type::Array || n.type == JsonTree::Type::Object ? singleLine(n)
                                                                                               : false;
                }
            for (std::size_t k = at + 1; k < pieces.size(); ++k)
                if (pieces[k].t >= 0) {
                    const JsonTextNode& n = t.children[pieces[k].t].value;
                    return n.type == JsonTree::Type::Array || n.type == JsonTree::Type::Object ? singleLine(n)
                                                                                               : false;
                }
            return false;
        }

        QByteArray gapAfter(const JsonTextNode& t, qsizetype i) const
        {
            return slice(t.children[i].value.end, t.children[i + 1].begin);
        }

        // The pieces joined with the separators the text had where it had them.
        QByteArray join(const JsonTextNode& t, const std::vector<Piece>& pieces, bool isObject) const
        {
            if (pieces.empty())
                return isObject ? "{}" : "[]";
            const auto n = static_cast<qsizetype>(t.children.size());
            QByteArray fallback;
            if (n >= 2)
                fallback = gapAfter(t, 0);
            else if (singleLine(t))
                fallback = ", ";
            else
                fallback = ",\n" + QByteArray(childIndent(t), ' ');
            QByteArray out = slice(t.begin, t.children.front().begin);
            for (std::size_t k = 0; k < pieces.size(); ++k) {
                if (k > 0) {
                    const qsizetype prev = pieces[k - 1].t;
                    const qsizetype next = pieces[k].t;
                    if (prev >= 0 && prev < n - 1)
                        out += gapAfter(t, prev);
                    else if (next > 0)
                        out += gapAfter(t, next - 1);
                    else
                        out += fallback;
                }
                out += pieces[k].text;
            }
            out += slice(t.children.back().value.end, t.end);
            return out;
        }

        QByteArray object(const JsonTextNode& t, const JsonTree& base, const JsonTree& mine) const
        {
            const bool compactChildren = singleLine(t);
            const auto n = static_cast<qsizetype>(t.children.size());
            QHash<QString, qsizetype> inText;
            for (qsizetype i = 0; i < n; ++i)
                inText.insert(t.children[i].key, i);
            // New keys go after the member of the text that precedes them in mine's order.
            std::vector<std::vector<const std::pair<QString, JsonTree>*>> newAfter(n + 1);
            qsizetype last = -1;
            for (const auto& member : mine.members) {
                if (const auto it = inText.constFind(member.first); it != inText.constEnd())
                    last = it.value();
                else
                    newAfter[last + 1].push_back(&member);
            }
            std::vector<Piece> pieces;
            std::vector<std::size_t> newPieces;
            const auto addNew = [&](qsizetype slot) {
                for (std::size_t k = 0; k < newAfter[slot].size(); ++k) {
                    newPieces.push_back(pieces.size());
                    pieces.push_back({ -1, {} });
                }
            };
            addNew(0);
            for (qsizetype i = 0; i < n; ++i) {
                const JsonTextMember& member = t.children[i];
                const JsonTree* b = base.member(member.key);
                const JsonTree* m = mine.member(member.key);
                if (!m) {
                    if (!b) // what the writer never writes (a default spelt out, an unknown key): kept
                        pieces.push_back({ i, slice(member.begin, member.value.end) });
                } else {
                    const JsonTree fromText = b ? JsonTree() : member.value.tree();
                    pieces.push_back({ i,
                        slice(member.begin, member.value.begin)
                            + value(member.value, b ? *b : fromText, *m, compactChildren) });
                }
                addNew(i + 1);
            }
            // Fill in the new members now that their neighbours are known.
            std::size_t next = 0;
            for (qsizetype slot = 0; slot <= n; ++slot)
                for (const auto* member : newAfter[slot]) {
                    const std::size_t at = newPieces[next++];
                    pieces[at].text = formatJsonString(member->first) + ": "
                        + formatJson(member->second, childIndent(t), compactBeside(t, pieces, at));
                }
            return join(t, pieces, true);
        }

        // Which item of the text each item of base was read from; empty if they do not correspond.
        static std::vector<qsizetype> textIndexOfBase(const JsonTextNode& t, const JsonTree& base)
        {
            const std::size_t n = t.children.size();
            if (n != base.items.size())
                return {};
            std::vector<qsizetype> index(n);
            bool inOrder = true;
            for (std::size_t i = 0; i < n; ++i) {
                index[i] = static_cast<qsizetype>(i);
                if (identity(t.children[i].value) != identity(base.items[i]))
                    inOrder = false;
            }
            if (inOrder)
                return index;
            QHash<QString, qsizetype> byIdentity;
            for (std::size_t i = 0; i < n; ++i)
                byIdentity.insert(identity(t.children[i].value), static_cast<qsizetype>(i));
            for (std::size_t i = 0; i < n; ++i) {
                const auto it = byIdentity.constFind(identity(base.items[i]));
                if (it == byIdentity.constEnd() || identity(base.items[i]).isEmpty())
                    return {};
                index[i] = it.value();
            }
            return index;
        }

        QByteArray array(const JsonTextNode& t, const JsonTree& base, const JsonTree& mine) const
        {
            const std::vector<qsizetype> textIndex = textIndexOfBase(t, base);
            if (textIndex.empty())
                return formatJson(mine, indentOfLine(t.begin), singleLine(t));
            const bool compactChildren = singleLine(t);
            std::vector<Piece> pieces;
            std::vector<std::pair<std::size_t, qsizetype>> newPieces; // (piece, item of mine)
            for (const Step& step : align(base.items, mine.items)) {
                if (step.m < 0)
                    continue; // removed
                if (step.b < 0) {
                    newPieces.emplace_back(pieces.size(), step.m);
                    pieces.push_back({ -1, {} });
                    continue;
                }
                const qsizetype i = textIndex[step.b];
                pieces.push_back({ i,
                    value(t.children[i].value, base.items[step.b], mine.items[step.m], compactChildren) });
            }
            for (const auto& [at, m] : newPieces)
                pieces[at].text = formatJson(mine.items[m], childIndent(t), compactBeside(t, pieces, at));
            return join(t, pieces, false);
        }
    };

} // namespace

std::optional<QByteArray> patchJsonText(const QByteArray& text, const JsonTree& base, const JsonTree& mine)
{
    const auto root = parseJsonText(text);
    if (!root)
        return std::nullopt;
    return text.left(root->begin) + Patcher(text).value(*root, base, mine, false) + text.mid(root->end);
}

} // namespace paynter::io
