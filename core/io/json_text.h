#pragma once
// A JSON document parsed with where each value lies in its text, so that an edit can copy
// the untouched parts byte for byte (json_patch). Keys keep their order in the text.
#include "core/io/json_tree.h"

#include <QByteArray>

#include <optional>
#include <vector>

namespace paynter::io {

struct JsonTextMember;

struct JsonTextNode {
    JsonTree::Type type = JsonTree::Type::Null;
    qsizetype begin = 0; // the value's first byte
    qsizetype end = 0; // one past its last byte
    bool boolean = false;
    double number = 0.0;
    QString string;
    std::vector<JsonTextMember> children; // array items (empty keys) or object members

    // The content as a tree (what the node says, without where).
    JsonTree tree() const;
    // The member's value, or nullptr.
    const JsonTextNode* member(const QString& key) const;
};

struct JsonTextMember {
    QString key; // "" for array items
    qsizetype begin = 0; // where the member starts: its key, or the item itself
    JsonTextNode value;
};

// Nesting deeper than this is refused (a project file is a few levels deep).
inline constexpr int kMaxJsonTextDepth = 256;

// The document's root value, or nullopt if `text` is not exactly one JSON value surrounded by
// whitespace (or nests deeper than kMaxJsonTextDepth).
std::optional<JsonTextNode> parseJsonText(const QByteArray& text);

} // namespace paynter::io
