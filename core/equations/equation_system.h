#pragma once
// The flat equation system derived from a causal bond graph: variables, one defining
// equation per non-state variable, the states with their derivative variables, and the
// parameter table the equations refer to. It is built by SystemBuilder, ordered into
// blocks by sortEquations(), and compiled to a Tape for evaluation.
#include "core/expression/expr.h"
#include "core/parameters/parameter_table.h"

#include <QHash>
#include <QString>

#include <map>
#include <optional>
#include <vector>

namespace paynter::equations {

enum class VariableKind {
    Time,
    State, // integrated by the solver
    Input, // source values and their time derivatives: functions of time and parameters only
    Algebraic, // everything else
};

struct Variable {
    QString name; // "C1.e", "b3.f", "C1.q", "der(I2.p)", "u_in"
    VariableKind kind = VariableKind::Algebraic;
    QString origin; // element that defines it, for messages
};

struct Equation {
    int target = -1; // the variable this equation determines
    expr::Expr rhs; // explicit: target = rhs; implicit: 0 = rhs, solved for target
    bool implicit = false;
    int table = -1; // >= 0: target = table[table](rhs) (piecewise-linear lookup)
    QString origin; // element name, for the listing and messages
};

struct State {
    int variable = -1; // the state variable
    int derivative = -1; // variable whose value is d/dt of the state
    expr::Expr initial; // over parameters
    QString origin;
};

struct LookupTable {
    std::vector<double> x;
    std::vector<double> y;
    QString origin;
};

// The shape of a source block's signal and its parameters, for solvers that treat inputs
// exactly (core/solve/exact_linear): the equations hold the same signal as an expression.
struct SourceSignal {
    enum class Shape { Step, Ramp, Sine, CycloidalStep, Chirp, Table };
    int variable = -1; // the Input variable the block sets
    Shape shape = Shape::Step;
    // Indices into the parameter table, in the order of the shape's formula: step
    // (initial, amplitude, time), ramp (initial, slope, time), sine (offset, amplitude,
    // frequency, phase), cycloidal step (amplitude, rise_time), chirp (offset, amplitude,
    // f_start, f_stop, duration); a table has none.
    std::vector<int> parameters;
    int table = -1; // Table: index into EquationSystem::tables
};

// A block of the evaluation order: one explicit equation, or several solved together
// (an algebraic loop, or an implicit equation).
struct Block {
    std::vector<int> equations; // indices into EquationSystem::equations
    bool simultaneous = false;
};

class EquationSystem {
public:
    std::vector<Variable> variables;
    std::vector<Equation> equations;
    std::vector<State> states;
    std::vector<LookupTable> tables;
    params::ParameterTable parameters;
    std::vector<Block> blocks; // evaluation order, filled by sortEquations()
    std::vector<double> breakpoints; // times of known input discontinuities
    std::vector<int> breakpointParameters; // per breakpoint: the parameter it is the value of, or -1
    std::vector<SourceSignal> sources; // the time-varying source blocks
    QHash<QString, int> aliases; // extra names of variables ("TF1.p1.e", "C1.state")
    // Variables that derivative causality differentiates -> the variable holding d/dt of each
    // (states map to their derivative variables elsewhere, in `states`).
    std::map<int, int> timeDerivatives;
    int timeVariable = -1;

    int addVariable(const QString& name, VariableKind kind, const QString& origin);
    int findVariable(const QString& nameOrAlias) const; // -1 if unknown
    const Equation* equationFor(int variable) const;

    // Algebraic loops found by sortEquations: each a list of variable names.
    std::vector<std::vector<QString>> loops() const;

private:
    QHash<QString, int> m_byName;
};

} // namespace paynter::equations
