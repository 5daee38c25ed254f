#pragma once
// Hard limits on what a project may contain. Each is far beyond any real model; their job
// is to turn a corrupted or hostile file into a clear message instead of a stack overflow,
// an allocation of gigabytes or a run that never ends. The file reader enforces them with
// JSON-path locations; docs/reliability.md lists them all.
#include "core/expression/parser.h"

#include <QtGlobal>

namespace paynter::limits {

// Entries of any one list in a project: elements, bonds, parameters, outputs, experiments.
inline constexpr qsizetype kMaxItems = 1'000'000;
// Names of elements, bonds, parameters, outputs, experiments and metrics.
inline constexpr qsizetype kMaxNameLength = 256;
// Parameter expressions, element parameters and constitutive laws (the parser's own limit).
inline constexpr qsizetype kMaxExpressionLength = expr::kMaxLength;
// An element's notes: pages of text, not a book.
inline constexpr qsizetype kMaxNotesLength = 100'000;

} // namespace paynter::limits
