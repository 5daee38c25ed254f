#pragma once
// The parameter table: named expressions with units, evaluated to SI values in dependency
// order. Element parameters take part as ordinary entries named "<element>.<parameter>"
// (and submodel parameters as "<instance>.<name>"), so one mechanism serves them all.
//
// Name lookup is scoped: inside the entry "a.b.x", the symbol "y" means "a.b.y" if that
// exists, else "a.y", else "y"; a dotted symbol "c.y" is looked up the same way. The
// constant pi is always known. An entry never refers to itself: in "R1.R = R" the name
// R skips "R1.R" and finds the outer "R".
#include "core/expression/expr.h"
#include "core/util/result.h"

#include <QHash>
#include <QString>

#include <vector>

namespace paynter::params {

// How a parameter scatters around its nominal value (Monte Carlo, tolerance analysis).
enum class Distribution {
    Uniform, // nominal +- tolerance, flat
    Normal, // tolerance is one standard deviation
};

struct Parameter {
    QString name;
    QString expression; // a number or a formula over other parameters
    QString unit; // the expression's value is in this unit; "" means SI / dimensionless
    QString description;
    // Tolerance: 0 = none. Relative tolerances are stored as a fraction of the nominal value
    // (the file's "20%" is 0.2); absolute ones are in the entry's unit (like its numbers).
    double tolerance = 0.0;
    bool toleranceIsRelative = true;
    Distribution distribution = Distribution::Uniform;
    bool operator==(const Parameter&) const = default;
};

class ParameterTable {
public:
    // Value rule: an expression's numbers are in the entry's unit, referenced parameters
    // contribute their SI values, and value(i) = evaluate(resolvedExpression(i)) * scale(i).
    // So "45" with unit "GPa" is 45e9, and "d*t^3/12" with unit "" combines SI values.
    //
    // Parses, resolves names, orders by dependency and evaluates. Errors name the
    // parameter: "parameter 'k_lb': unknown name 'k_l'", "parameter 'a': cycle a -> b -> a",
    // "parameter 'x': division by zero or non-finite value in '1/(l_h-l_h)'", unit errors.
    static Result<ParameterTable> build(std::vector<Parameter> parameters);

    int size() const { return static_cast<int>(m_parameters.size()); }
    int indexOf(const QString& name) const; // -1 if absent
    const Parameter& parameter(int index) const { return m_parameters[index]; }
    double value(int index) const { return m_values[index]; } // SI
    const std::vector<double>& values() const { return m_values; }
    double scale(int index) const { return m_scales[index]; } // the entry's unit to SI
    // The parsed expression with Parameter leaves (indices into this table).
    const expr::Expr& resolvedExpression(int index) const { return m_resolved[index]; }
    // Entries that depend directly on the given one.
    const std::vector<int>& dependents(int index) const { return m_dependents[index]; }

    // Changes one expression; re-parses only it and re-evaluates only what depends on it,
    // in dependency order. On any error the table is left exactly as it was.
    Diagnostics setExpression(int index, const QString& expression);

    // Resolves a name as seen from the given scope ("" = global) using the scoped lookup.
    // The scope of entry "a.b.x" is "a.b". Returns -1 for "pi" (a constant, not an entry).
    // A name never resolves to the entry being defined (exclude): the element parameter
    // "R1.R" with expression "R" means the outer "R", not itself.
    int resolve(const QString& name, const QString& scope, int exclude = -1) const;

private:
    std::vector<Parameter> m_parameters;
    std::vector<expr::Expr> m_resolved;
    std::vector<double> m_scales; // unit scale to SI of each entry
    std::vector<double> m_values;
    std::vector<std::vector<int>> m_dependents;
    std::vector<int> m_order; // evaluation order
    QHash<QString, int> m_index;
};

} // namespace paynter::params
