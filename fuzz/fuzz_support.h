#pragma once
// Shared by the libFuzzer targets. A target's only oracle besides the sanitizers is the
// core's promise that every failure is reported as a Diagnostic with a message; a broken
// promise aborts, so libFuzzer saves the input as a crash like any sanitizer report.
#include "core/util/diagnostic.h"

#include <QByteArray>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

namespace paynter::fuzz {

inline QByteArray bytes(const std::uint8_t* data, std::size_t size)
{
    return QByteArray(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
}

[[noreturn]] inline void broken(const char* what)
{
    std::fprintf(stderr, "fuzz oracle violated: %s\n", what);
    std::abort();
}

inline void require(bool condition, const char* what)
{
    if (!condition)
        broken(what);
}

// A failure must say what went wrong: at least one error, none without a message.
inline void requireExplained(const Diagnostics& errors)
{
    require(errors.hasErrors(), "a failure without an error diagnostic");
    for (const Diagnostic& d : errors)
        require(!d.message.isEmpty(), "a diagnostic without a message");
}

} // namespace paynter::fuzz
