#pragma once
// Immutable expression trees shared by parameter formulas, constitutive laws and the
// equations derived from a bond graph. Trees are built once (parse, build, differentiate)
// and then compiled to a flat tape (core/equations/tape.h) for evaluation; nothing in the
// simulation hot path walks these trees.
#include <QString>

#include <memory>
#include <vector>

namespace paynter::expr {

enum class Op : unsigned char {
    Number, // number
    Symbol, // unresolved name, as parsed: symbol
    Variable, // resolved model variable: index
    Parameter, // resolved parameter slot: index
    Neg,
    Add,
    Sub,
    Mul,
    Div,
    Pow,
    Less,
    LessEqual,
    Greater,
    GreaterEqual,
    Equal,
    NotEqual,
    And,
    Or,
    Not,
    If, // args: condition, then, else
    Call, // func applied to args
};

enum class Func : unsigned char {
    Sin,
    Cos,
    Tan,
    Asin,
    Acos,
    Atan,
    Atan2,
    Sinh,
    Cosh,
    Tanh,
    Exp,
    Log,
    Log10,
    Sqrt,
    Abs,
    Sign,
    Pow,
    Min,
    Max,
    Floor,
    Ceil,
};

struct Node;
using Expr = std::shared_ptr<const Node>;

struct Node {
    Op op = Op::Number;
    double number = 0.0; // Op::Number
    QString symbol; // Op::Symbol
    int index = -1; // Op::Variable, Op::Parameter
    Func func = Func::Sin; // Op::Call
    std::vector<Expr> args;
};

// Builders. They fold constants and apply the obvious identities (x+0, x*1, x*0, --x, ...)
// so that derived and differentiated equations stay readable in the listing.
Expr number(double value);
Expr symbol(const QString& name);
Expr variable(int index);
Expr parameter(int index);
Expr neg(Expr a);
Expr add(Expr a, Expr b);
Expr sub(Expr a, Expr b);
Expr mul(Expr a, Expr b);
Expr div(Expr a, Expr b);
Expr pow(Expr a, Expr b);
Expr binary(Op op, Expr a, Expr b); // any binary op, including comparisons and logic
Expr logicalNot(Expr a);
Expr ifThenElse(Expr condition, Expr thenValue, Expr elseValue);
Expr call(Func func, std::vector<Expr> args);

bool isNumber(const Expr& e, double value);
bool isConstant(const Expr& e); // contains no Symbol, Variable or Parameter

// Function names as written in expressions ("sin", "atan2", ...) and their arity.
bool functionByName(const QString& name, Func& func, int& arity);
QString functionName(Func func);

// The numeric meaning of functions and operators, shared by constant folding, evaluate()
// and the tape so they can never disagree. Booleans are 1.0 / 0.0; any non-zero is true.
// 'second' is ignored by one-argument functions and unary operators.
double applyFunction(Func func, double first, double second = 0.0);
double applyOperator(Op op, double first, double second = 0.0); // Neg .. Not, not If/Call/leaves

} // namespace paynter::expr
