#pragma once
// Stable identities of document objects. They never change while an object lives and are
// never reused within a document, so undo commands and scene items can hold them.
#include <QHashFunctions>

#include <compare>
#include <cstdint>
#include <functional>

namespace paynter {

template <typename Tag> struct Id {
    std::uint32_t value = 0; // 0 = none
    constexpr bool valid() const { return value != 0; }
    constexpr auto operator<=>(const Id&) const = default;
};

struct ElementTag;
struct BondTag;
using ElementId = Id<ElementTag>;
using BondId = Id<BondTag>;

template <typename Tag> inline size_t qHash(Id<Tag> id, size_t seed = 0) noexcept
{
    return ::qHash(id.value, seed);
}

} // namespace paynter

template <typename Tag> struct std::hash<paynter::Id<Tag>> {
    size_t operator()(paynter::Id<Tag> id) const noexcept { return std::hash<std::uint32_t>()(id.value); }
};
