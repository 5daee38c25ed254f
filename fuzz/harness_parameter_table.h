#pragma once
// The parameter table on arbitrary text: each line is "name;expression;unit", so names,
// scopes, formulas, units and dependency cycles all come from the fuzzer. A table that
// builds holds finite values; an incremental edit either applies or leaves it unchanged.
#include "fuzz/fuzz_support.h"

#include "core/parameters/parameter_table.h"

#include <QStringList>

#include <cmath>

namespace paynter::fuzz {

inline void fuzzParameterTable(const std::uint8_t* data, std::size_t size)
{
    const QString text = QString::fromUtf8(bytes(data, size));
    const QStringList lines = text.split(QLatin1Char('\n'));
    std::vector<params::Parameter> parameters;
    QString edit; // the last line, if it starts with '=', is an edit of entry 0
    for (const QString& line : lines) {
        if (line.startsWith(QLatin1Char('='))) {
            edit = line.mid(1);
            continue;
        }
        const QStringList fields = line.split(QLatin1Char(';'));
        params::Parameter p;
        p.name = fields.value(0);
        p.expression = fields.value(1);
        p.unit = fields.value(2);
        parameters.push_back(std::move(p));
        if (parameters.size() > 256)
            break;
    }
    auto table = params::ParameterTable::build(std::move(parameters));
    if (!table) {
        requireExplained(table.errors());
        return;
    }
    for (double v : table->values())
        require(std::isfinite(v), "a built table holds a non-finite value");
    if (table->size() > 0 && !edit.isNull()) {
        const std::vector<double> before = table->values();
        const Diagnostics errors = table->setExpression(0, edit);
        if (errors.hasErrors()) {
            requireExplained(errors);
            require(table->values() == before, "a refused edit changed the table");
        }
        for (double v : table->values())
            require(std::isfinite(v), "an edited table holds a non-finite value");
    }
}

} // namespace paynter::fuzz
