#pragma once
// A value or the diagnostics that explain why there is none (std::expected arrives in
// C++23; this is the small part of it the core needs).
#include "core/util/diagnostic.h"

#include <cassert>
#include <optional>
#include <utility>

namespace paynter {

template <typename T> class Result {
public:
    Result(T value)
        : m_value(std::move(value))
    {
    }
    Result(Diagnostics errors)
        : m_errors(std::move(errors))
    {
        assert(m_errors.hasErrors());
    }
    Result(Diagnostic error) { m_errors.add(std::move(error)); }

    static Result failure(QString location, QString message)
    {
        return Result(Diagnostic::error(std::move(location), std::move(message)));
    }
    static Result failure(Subject subject, QString message)
    {
        return Result(Diagnostic::error(std::move(subject), std::move(message)));
    }

    bool ok() const { return m_value.has_value(); }
    explicit operator bool() const { return ok(); }

    T& value() & { return *m_value; }
    const T& value() const& { return *m_value; }
    T&& value() && { return std::move(*m_value); }
    T* operator->() { return &*m_value; }
    const T* operator->() const { return &*m_value; }
    T& operator*() & { return *m_value; }
    const T& operator*() const& { return *m_value; }

    const Diagnostics& errors() const { return m_errors; }
    QString errorText() const { return m_errors.toString(); }

private:
    std::optional<T> m_value;
    Diagnostics m_errors;
};

} // namespace paynter
