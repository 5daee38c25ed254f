#include "core/analysis/table_expression.h"

namespace paynter::analysis {

Result<double> evaluateOverTable(
    const params::ParameterTable& table, const QString& expression, const Subject& where)
{
    const QString trimmed = expression.trimmed();
    if (trimmed.isEmpty())
        return Result<double>::failure(where, QStringLiteral("empty expression"));
    if (const int index = table.indexOf(trimmed); index >= 0)
        return table.value(index);
    // A formula: evaluate it as one more entry of a copy of the table, so that name lookup,
    // units and error messages are exactly those of the parameter table.
    std::vector<params::Parameter> entries;
    entries.reserve(static_cast<std::size_t>(table.size()) + 1);
    for (int i = 0; i < table.size(); ++i)
        entries.push_back(table.parameter(i));
    QString name = QStringLiteral("expression");
    while (table.indexOf(name) >= 0)
        name += QLatin1Char('_');
    entries.push_back({ name, trimmed, QString(), QString() });
    auto built = params::ParameterTable::build(std::move(entries));
    if (!built) {
        Diagnostics errors;
        for (const auto& d : built.errors())
            errors.error(where, QStringLiteral("'%1': %2").arg(trimmed, d.message));
        return Result<double>(errors);
    }
    return built->value(built->size() - 1);
}

} // namespace paynter::analysis
