// Parsing, printing, folding, differentiation and evaluation of expression trees.
#include "core/expression/calculus.h"
#include "core/expression/parser.h"
#include "core/expression/printer.h"
#include "support/testsupport.h"

#include <QTest>

#include <cmath>
#include <numbers>

using namespace paynter;
using namespace paynter::expr;

namespace {

bool sameTree(const Expr& a, const Expr& b)
{
    if (!a || !b)
        return a == b;
    if (a->op != b->op || a->args.size() != b->args.size())
        return false;
    switch (a->op) {
    case Op::Number:
        if (!(a->number == b->number || (std::isnan(a->number) && std::isnan(b->number))))
            return false;
        break;
    case Op::Symbol:
        if (a->symbol != b->symbol)
            return false;
        break;
    case Op::Variable:
    case Op::Parameter:
        if (a->index != b->index)
            return false;
        break;
    case Op::Call:
        if (a->func != b->func)
            return false;
        break;
    default:
        break;
    }
    for (std::size_t i = 0; i < a->args.size(); ++i)
        if (!sameTree(a->args[i], b->args[i]))
            return false;
    return true;
}

// x and y become Variables 0 and 1 so that they can be differentiated and evaluated.
Expr withVariables(const Expr& e)
{
    return substitute(e, [](const Node& node) -> Expr {
        if (node.op == Op::Symbol && node.symbol == QLatin1String("x"))
            return variable(0);
        if (node.op == Op::Symbol && node.symbol == QLatin1String("y"))
            return variable(1);
        return nullptr;
    });
}

const LeafNames kXY { [](int i) { return i == 0 ? QStringLiteral("x") : QStringLiteral("y"); }, {} };

std::optional<double> evaluateAt(const Expr& e, double x, double y)
{
    return evaluate(e, LeafValues { [&](int i) { return i == 0 ? x : y; }, {} });
}

QString parseErrorOf(const QString& text)
{
    const Result<Expr> parsed = parse(text);
    return parsed ? QString() : parsed.errorText();
}

} // namespace

class TestExpression : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void evaluatesWithUsualPrecedence_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<double>("expected");
        QTest::newRow("product before sum") << "1+2*3" << 7.0;
        QTest::newRow("power before product") << "1+2*3^2" << 19.0;
        QTest::newRow("minus applies after power") << "-2^2" << -4.0;
        QTest::newRow("negative exponent") << "2^-1" << 0.5;
        QTest::newRow("power is right associative") << "2^3^2" << 512.0;
        QTest::newRow("bracketed power") << "(2^3)^2" << 64.0;
        QTest::newRow("minus is left associative") << "7-2-1" << 4.0;
        QTest::newRow("division is left associative") << "8/2/2" << 2.0;
        QTest::newRow("mixed product") << "2*3/4" << 1.5;
        QTest::newRow("unary minus in product") << "-3*-2" << 6.0;
        QTest::newRow("double minus") << "3 - -2" << 5.0;
        QTest::newRow("unary plus") << "+4" << 4.0;
        QTest::newRow("and") << "1 < 2 && 3 > 2" << 1.0;
        QTest::newRow("and false") << "1 < 2 && 3 < 2" << 0.0;
        QTest::newRow("and binds tighter than or") << "1 || 0 && 0" << 1.0;
        QTest::newRow("or of comparison") << "0 || 2 >= 2" << 1.0;
        QTest::newRow("not") << "!0" << 1.0;
        QTest::newRow("not binds tighter than plus") << "!1 + 1" << 1.0;
        QTest::newRow("equal") << "1 == 1" << 1.0;
        QTest::newRow("not equal") << "1 != 1" << 0.0;
        QTest::newRow("less equal") << "2 <= 1" << 0.0;
        QTest::newRow("comparison of sums") << "2 + 3 < 4 + 5" << 1.0;
        QTest::newRow("comparison with negative") << "1 - 2 == -1" << 1.0;
        QTest::newRow("if") << "if(1 > 2, 10, 20)" << 20.0;
        QTest::newRow("atan2") << "atan2(1, 1)" << std::numbers::pi / 4;
        QTest::newRow("pow") << "pow(2, 10)" << 1024.0;
        QTest::newRow("min") << "min(3, -1)" << -1.0;
        QTest::newRow("max") << "max(3, -1)" << 3.0;
        QTest::newRow("sign") << "sign(-4)" << -1.0;
        QTest::newRow("floor") << "floor(-1.5)" << -2.0;
        QTest::newRow("ceil") << "ceil(1.2)" << 2.0;
        QTest::newRow("abs") << "abs(-3)" << 3.0;
        QTest::newRow("log10") << "log10(1000)" << 3.0;
        QTest::newRow("exp and log") << "log(exp(2))" << 2.0;
        QTest::newRow("sqrt") << "sqrt(16)" << 4.0;
        QTest::newRow("hyperbolic") << "cosh(0.3)^2 - sinh(0.3)^2" << 1.0;
        QTest::newRow("inverse trig") << "asin(0.5) + acos(0.5)" << std::numbers::pi / 2;
        QTest::newRow("tan and atan") << "atan(tan(0.4)) + tanh(0)" << 0.4;
        QTest::newRow("exponent forms") << "1e-6*1e6 + 2.5E+3 + .5" << 2501.5;
        QTest::newRow("spaces") << "  ( 1 +2 ) * 3 " << 9.0;
    }
    void evaluatesWithUsualPrecedence()
    {
        QFETCH(QString, text);
        QFETCH(double, expected);
        const Result<Expr> parsed = parse(text);
        QVERIFY2(parsed, qPrintable(parsed.errorText()));
        const std::optional<double> value = evaluate(*parsed, {});
        QVERIFY(value.has_value());
        QVERIFY2(test::closeRelative(*value, expected, 1e-14, 1e-14),
            qPrintable(QStringLiteral("%1 gave %2").arg(text).arg(*value, 0, 'g', 17)));
    }

    void roundTripsThroughText_data()
    {
        QTest::addColumn<QString>("text");
        const char* const cases[] = { "a + b*c", "(a + b)*c", "a - (b - c)", "a - b - c", "a - (b + c)",
            "a + (b + c)", "a*(b*c)", "a/(b*c)", "a/b/c", "a*(b/c)", "a/b*c", "a^b^c", "(a^b)^c", "-a^2",
            "(-a)^2", "-(a*b)", "-a*b", "a^(-b)", "2^-x", "x*-2", "(-2)^x", "-2*x", "-(x - y)", "x - -y",
            "a < b && c >= d || !e", "!(a < b)", "!!(a < b)", "!!x", "(a || b) && c", "a && (b && c)",
            "(a < b) == (c < d)", "a != b", "a <= -b", "if(a > 0, sin(x)^2, -cos(y))",
            "atan2(y, x) + min(a, b)*max(c, d)", "bridgeI.armA.k_lh*C1.q", "1.5e-300*x", "0.1 + 0.2*x",
            "123456789.123456789*x", "2.5E+3 + .5*x", "3 - (2 - x)", "sqrt(abs(x))/log10(y)", "1/(1/0)",
            "x^0.5", "1e21*x", "-0.000123*x", "pow(x, y)", "exp(-x^2/(2*s^2))", "floor(x) + ceil(y)*sign(z)",
            "-(a + b)", "-(-a)^2", "a - (-b)*c", "(a + b)/(c - d)^2", "sinh(x) + cosh(x) - tanh(x)", "-x/y",
            "x/-y", "6*E*I_h/(l_h*(l_h^2 + 3*(l_h + l_l)^2))" };
        for (const char* text : cases)
            QTest::newRow(text) << QString::fromLatin1(text);
    }
    void roundTripsThroughText()
    {
        QFETCH(QString, text);
        const Result<Expr> first = parse(text);
        QVERIFY2(first, qPrintable(first.errorText()));
        const QString printed = toText(*first);
        const Result<Expr> second = parse(printed);
        QVERIFY2(second, qPrintable(printed + QStringLiteral(": ") + second.errorText()));
        QVERIFY2(
            sameTree(*first, *second), qPrintable(QStringLiteral("%1 printed as %2").arg(text, printed)));
        QCOMPARE(toText(*second), printed);
    }

    void printsFewestParentheses_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("expected");
        QTest::newRow("sum of product") << "a+b*c"
                                        << "a + b*c";
        QTest::newRow("product of sum") << "(a+b)*c"
                                        << "(a + b)*c";
        QTest::newRow("redundant left") << "((a-b))+c"
                                        << "a - b + c";
        QTest::newRow("needed right") << "a-(b+c)"
                                      << "a - (b + c)";
        QTest::newRow("right power") << "a^(b^c)"
                                     << "a^b^c";
        QTest::newRow("left power") << "(a^b)^c"
                                    << "(a^b)^c";
        QTest::newRow("minus power") << "-(a^2)"
                                     << "-a^2";
        QTest::newRow("power of negative") << "(-a)^2"
                                           << "(-a)^2";
        QTest::newRow("negative factor") << "x*(-2)"
                                         << "x*(-2)";
        QTest::newRow("divide by product") << "a/(b*c)"
                                           << "a/(b*c)";
        QTest::newRow("product of quotient") << "(a/b)*c"
                                             << "a/b*c";
        QTest::newRow("negative exponent") << "a^-b"
                                           << "a^(-b)";
        QTest::newRow("comparison in and") << "(a<b)&&c"
                                           << "a < b && c";
        QTest::newRow("and in or") << "a || (b && c)"
                                   << "a || b && c";
        QTest::newRow("or in and") << "(a || b) && c"
                                   << "(a || b) && c";
        QTest::newRow("call") << "sin( x )*atan2(y,x)"
                              << "sin(x)*atan2(y, x)";
        QTest::newRow("if") << "if(x<1,x,1)"
                            << "if(x < 1, x, 1)";
        QTest::newRow("dotted name") << "C1.q/C1.C"
                                     << "C1.q/C1.C";
        QTest::newRow("shortest round-trip digits") << "0.1+0.2"
                                                    << "0.30000000000000004";
        QTest::newRow("small number") << "1e-6*x"
                                      << "1e-06*x";
        QTest::newRow("minus of difference is reversed") << "-(a-b)"
                                                         << "b - a";
    }
    void printsFewestParentheses()
    {
        QFETCH(QString, text);
        QFETCH(QString, expected);
        const Result<Expr> parsed = parse(text);
        QVERIFY2(parsed, qPrintable(parsed.errorText()));
        QCOMPARE(toText(*parsed), expected);
    }

    void foldsConstantsAndIdentities_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("expected");
        QTest::newRow("x+0") << "x+0"
                             << "x";
        QTest::newRow("0+x") << "0+x"
                             << "x";
        QTest::newRow("x-0") << "x-0"
                             << "x";
        QTest::newRow("0-x") << "0-x"
                             << "-x";
        QTest::newRow("x*1") << "x*1"
                             << "x";
        QTest::newRow("1*x") << "1*x"
                             << "x";
        QTest::newRow("x*0") << "x*0"
                             << "0";
        QTest::newRow("0*x") << "0*sin(x)"
                             << "0";
        QTest::newRow("x/1") << "x/1"
                             << "x";
        QTest::newRow("0/x") << "0/x"
                             << "0";
        QTest::newRow("double negation") << "-(-x)"
                                         << "x";
        QTest::newRow("negative number") << "-(3)"
                                         << "-3";
        QTest::newRow("pow 1") << "x^1"
                               << "x";
        QTest::newRow("pow 0") << "x^0"
                               << "1";
        QTest::newRow("numbers") << "2*3+4"
                                 << "10";
        QTest::newRow("call of numbers") << "sqrt(16) + x"
                                         << "4 + x";
        QTest::newRow("comparison of numbers") << "(1 < 2) + x"
                                               << "1 + x";
        QTest::newRow("if with constant condition") << "if(2 > 1, x, y)"
                                                    << "x";
        QTest::newRow("not of number") << "!0 + x"
                                       << "1 + x";
        QTest::newRow("plus negative") << "x + -y"
                                       << "x - y";
        QTest::newRow("division by zero stays visible") << "1/0"
                                                        << "1/0";
        QTest::newRow("domain error stays visible") << "sqrt(-1)"
                                                    << "sqrt(-1)";
    }
    void foldsConstantsAndIdentities()
    {
        QFETCH(QString, text);
        QFETCH(QString, expected);
        const Result<Expr> parsed = parse(text);
        QVERIFY2(parsed, qPrintable(parsed.errorText()));
        QCOMPARE(toText(*parsed), expected);
    }

    void buildersAndFunctionTable()
    {
        QVERIFY(isNumber(add(number(2), number(3)), 5.0));
        QVERIFY(isNumber(call(Func::Max, { number(2), number(7) }), 7.0));
        QVERIFY(isNumber(binary(Op::GreaterEqual, number(2), number(2)), 1.0));
        QVERIFY(isNumber(logicalNot(number(0.0)), 1.0));
        QVERIFY(isConstant(parse(u"sin(2)*1/0").value()));
        QVERIFY(!isConstant(parse(u"sin(2)*a").value()));
        QVERIFY(!isConstant(variable(3)));
        QVERIFY(!isConstant(mul(number(2), parameter(0))));
        const Func all[] = { Func::Sin, Func::Cos, Func::Tan, Func::Asin, Func::Acos, Func::Atan, Func::Atan2,
            Func::Sinh, Func::Cosh, Func::Tanh, Func::Exp, Func::Log, Func::Log10, Func::Sqrt, Func::Abs,
            Func::Sign, Func::Pow, Func::Min, Func::Max, Func::Floor, Func::Ceil };
        for (Func func : all) {
            Func found = Func::Sin;
            int arity = 0;
            QVERIFY(functionByName(functionName(func), found, arity));
            QVERIFY(found == func);
            const bool binaryFunction
                = func == Func::Atan2 || func == Func::Pow || func == Func::Min || func == Func::Max;
            QCOMPARE(arity, binaryFunction ? 2 : 1);
        }
        Func unused;
        int arity;
        QVERIFY(!functionByName(QStringLiteral("if"), unused, arity));
        QVERIFY(!functionByName(QStringLiteral("Sin"), unused, arity));
    }

    void parsesHierarchicalNames()
    {
        const Result<Expr> parsed = parse(u"bridgeI.armA.k_lh * _x1 + C1.q");
        QVERIFY2(parsed, qPrintable(parsed.errorText()));
        const std::set<QString> names = symbolNames(*parsed);
        const std::set<QString> expected { QStringLiteral("bridgeI.armA.k_lh"), QStringLiteral("_x1"),
            QStringLiteral("C1.q") };
        QVERIFY(names == expected);
    }

    void reportsErrorsWithColumns_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QStringList>("fragments");
        QTest::newRow("missing close") << "(1+2" << QStringList { "column 5", "expected ')' after '(1+2'" };
        QTest::newRow("missing operand") << "1 + * 2" << QStringList { "column 5", "unexpected '*'" };
        QTest::newRow("unknown function")
            << "2*foo(1)" << QStringList { "column 3", "unknown function 'foo'" };
        QTest::newRow("too many arguments") << "sin(1, 2)" << QStringList { "'sin' takes 1 argument, not 2" };
        QTest::newRow("too few arguments")
            << "atan2(1)" << QStringList { "'atan2' takes 2 arguments, not 1" };
        QTest::newRow("if arity") << "if(1, 2)" << QStringList { "'if' takes 3 arguments" };
        QTest::newRow("missing operator") << "1 2" << QStringList { "column 3", "missing operator" };
        QTest::newRow("empty") << "" << QStringList { "empty expression" };
        QTest::newRow("blank") << "   " << QStringList { "empty expression" };
        QTest::newRow("exponent without digits") << "2e" << QStringList { "malformed number" };
        QTest::newRow("dangling dot") << "a." << QStringList { "expected a name after '.'" };
        QTest::newRow("chained comparison") << "1 < 2 < 3" << QStringList { "cannot be chained" };
        QTest::newRow("single equals") << "a = b" << QStringList { "column 3", "'=='" };
        QTest::newRow("single ampersand") << "a & b" << QStringList { "'&&'" };
        QTest::newRow("single bar") << "a | b" << QStringList { "'||'" };
        QTest::newRow("ends early") << "1 +" << QStringList { "column 4", "ends after '1 +'" };
        QTest::newRow("two dots") << "1.2.3" << QStringList { "second '.'" };
        QTest::newRow("double star") << "x ** 2" << QStringList { "'^'" };
        QTest::newRow("call without parentheses")
            << "sin x" << QStringList { "column 5", "missing operator" };
        QTest::newRow("stray close") << ")" << QStringList { "column 1", "unexpected ')'" };
        QTest::newRow("bad argument list") << "max(1 2)" << QStringList { "column 7", "arguments of 'max'" };
        QTest::newRow("out of range") << "1e999" << QStringList { "out of range" };
    }
    void reportsErrorsWithColumns()
    {
        QFETCH(QString, text);
        QFETCH(QStringList, fragments);
        const QString error = parseErrorOf(text);
        QVERIFY2(!error.isEmpty(), qPrintable(text + QStringLiteral(" parsed")));
        for (const QString& fragment : fragments)
            QVERIFY2(error.contains(fragment), qPrintable(error + QStringLiteral(" lacks ") + fragment));
    }

    void refusesDeepNestingWithoutCrashing()
    {
        const QString parens
            = QString(10000, QLatin1Char('(')) + QStringLiteral("1") + QString(10000, QLatin1Char(')'));
        QVERIFY(parseErrorOf(parens).contains(QStringLiteral("nested deeper than 200")));
        QVERIFY(parseErrorOf(QString(10000, QLatin1Char('-')) + QStringLiteral("1"))
                    .contains(QStringLiteral("nested")));
        QString powers = QStringLiteral("2");
        for (int i = 0; i < 10000; ++i)
            powers += QStringLiteral("^2");
        QVERIFY(parseErrorOf(powers).contains(QStringLiteral("nested")));
        QVERIFY(parseErrorOf(
            QStringLiteral("sin(").repeated(5000) + QStringLiteral("x") + QString(5000, QLatin1Char(')')))
                    .contains(QStringLiteral("nested")));
        // Reasonable nesting is fine.
        const QString fine
            = QString(150, QLatin1Char('(')) + QStringLiteral("1") + QString(150, QLatin1Char(')'));
        QVERIFY2(parseErrorOf(fine).isEmpty(), qPrintable(parseErrorOf(fine)));
    }

    void whatParsesPrintsToTextThatParses()
    {
        // "2^-2^-...^-x" nests two levels per power as typed and three as printed
        // ("2^(-2^(-x))"): 99 powers fit the limit as typed but not as printed, so parse
        // refuses them (fuzz_expression found the printed text failing to parse).
        const QString error = parseErrorOf(QStringLiteral("2^-").repeated(99) + QStringLiteral("x"));
        QVERIFY2(error.contains(QStringLiteral("nested deeper than 200"))
                && error.contains(QStringLiteral("as printed")),
            qPrintable(error));
        // 60 powers, deeper than half the limit so the printed text is checked, round-trip.
        const Result<Expr> deep = parse(QStringLiteral("2^-").repeated(60) + QStringLiteral("x"));
        QVERIFY2(deep, qPrintable(deep.errorText()));
        const QString printed = toText(*deep);
        QVERIFY(printed.startsWith(QStringLiteral("2^(-2^(-")));
        const Result<Expr> again = parse(printed);
        QVERIFY2(again, qPrintable(again.errorText()));
        QCOMPARE(toText(*again), printed);
    }

    void refusesOverlongTextAndTrees()
    {
        const QString tooLong(kMaxLength + 1, QLatin1Char(' '));
        QVERIFY(parseErrorOf(tooLong).contains(QStringLiteral("limit")));
        // A long flat chain nests the tree without nesting the text.
        const QString deepTree = QStringLiteral("x") + QStringLiteral("+x").repeated(kMaxTreeDepth + 10);
        QVERIFY(parseErrorOf(deepTree).contains(QStringLiteral("levels of operators")));
        const QString longSum = QStringLiteral("x") + QStringLiteral("+x").repeated(999);
        const Result<Expr> sum = parse(longSum);
        QVERIFY2(sum, qPrintable(sum.errorText()));
        QCOMPARE(evaluateAt(withVariables(*sum), 2.0, 0.0).value(), 2000.0);
        QCOMPARE(depth(*sum), 1000);
    }

    void differentiatesEveryFunction_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QList<double>>("points");
        const QList<double> anywhere { -0.7, -0.2, 0.4, 0.9, 1.3 };
        const QList<double> positive { 0.3, 0.8, 1.4, 2.5 };
        QTest::newRow("sin") << "sin(2*x + y)" << anywhere;
        QTest::newRow("cos") << "cos(x^2)" << anywhere;
        QTest::newRow("tan") << "tan(x/2)" << anywhere;
        QTest::newRow("asin") << "asin(0.5*x)" << anywhere;
        QTest::newRow("acos") << "acos(0.5*x)" << anywhere;
        QTest::newRow("atan") << "atan(3*x)" << anywhere;
        QTest::newRow("atan2 both") << "atan2(x^2 + 1, 2*x - 3)" << anywhere;
        QTest::newRow("atan2 second") << "atan2(y, x)" << anywhere;
        QTest::newRow("sinh") << "sinh(x)" << anywhere;
        QTest::newRow("cosh") << "cosh(x - y)" << anywhere;
        QTest::newRow("tanh") << "tanh(2*x)" << anywhere;
        QTest::newRow("exp") << "exp(-x^2)" << anywhere;
        QTest::newRow("log") << "log(x^2 + 1)" << anywhere;
        QTest::newRow("log10") << "log10(x + 3)" << anywhere;
        QTest::newRow("sqrt") << "sqrt(x + 2)" << anywhere;
        QTest::newRow("abs") << "abs(x - 0.1)" << anywhere;
        QTest::newRow("sign") << "sign(x)*x^2" << anywhere;
        QTest::newRow("pow constant exponent") << "pow(x + 2, 2.5)" << anywhere;
        QTest::newRow("pow constant base") << "pow(2, x)" << anywhere;
        QTest::newRow("pow both") << "pow(x + 2, x)" << anywhere;
        QTest::newRow("min") << "min(x, 1 - x)" << anywhere;
        QTest::newRow("max") << "max(x^2, 0.5)" << anywhere;
        QTest::newRow("floor") << "floor(3*x) + x" << anywhere;
        QTest::newRow("ceil") << "ceil(3*x)*x" << anywhere;
        QTest::newRow("polynomial") << "x^3 - 2*x" << anywhere;
        QTest::newRow("quotient") << "(x + 1)/(x^2 + 2)" << anywhere;
        QTest::newRow("reciprocal") << "y/x" << anywhere;
        QTest::newRow("negated product") << "-x*y" << anywhere;
        QTest::newRow("if") << "if(x < 0.3, x^2, 3*x)" << anywhere;
        QTest::newRow("power of variable base") << "x^y" << positive;
        QTest::newRow("power of variable exponent") << "y^x" << anywhere;
        QTest::newRow("self power") << "x^x" << positive;
        QTest::newRow("comparison") << "(x > 0.2) + x" << anywhere;
        QTest::newRow("logic") << "(x > 0 && y > 0) + !(x < 0)*x" << anywhere;
        QTest::newRow("composition") << "exp(sin(x))*log(x + 4)" << anywhere;
    }
    void differentiatesEveryFunction()
    {
        QFETCH(QString, text);
        QFETCH(QList<double>, points);
        const Result<Expr> parsed = parse(text);
        QVERIFY2(parsed, qPrintable(parsed.errorText()));
        const Expr f = withVariables(*parsed);
        const Expr df = differentiate(f, Op::Variable, 0);
        const double y = 0.7;
        for (double x : points) {
            const double h = 1e-6 * std::max(1.0, std::abs(x));
            const double numeric = (*evaluateAt(f, x + h, y) - *evaluateAt(f, x - h, y)) / (2 * h);
            const std::optional<double> symbolic = evaluateAt(df, x, y);
            QVERIFY(symbolic.has_value());
            QVERIFY2(test::closeRelative(*symbolic, numeric, 1e-6, 1e-7),
                qPrintable(QStringLiteral("d/dx %1 = %2 at x=%3: %4 vs finite difference %5")
                               .arg(text, toText(df, kXY))
                               .arg(x)
                               .arg(*symbolic, 0, 'g', 12)
                               .arg(numeric, 0, 'g', 12)));
        }
    }

    void derivativesStayReadable()
    {
        const auto derivativeText = [](const char* text) {
            return toText(
                differentiate(withVariables(parse(QString::fromLatin1(text)).value()), Op::Variable, 0), kXY);
        };
        QCOMPARE(derivativeText("x^3"), QStringLiteral("3*x^2"));
        QCOMPARE(derivativeText("sin(x)"), QStringLiteral("cos(x)"));
        QCOMPARE(derivativeText("5*x + y"), QStringLiteral("5"));
        QCOMPARE(derivativeText("y^2"), QStringLiteral("0"));
        QCOMPARE(derivativeText("exp(2*x)"), QStringLiteral("exp(2*x)*2"));
    }

    void differentiatesWithRespectToParameters()
    {
        // d(k*x^2)/dk = x^2 where k is Parameter 4 and x is Variable 0.
        const Expr e = mul(parameter(4), pow(variable(0), number(2)));
        const Expr dk = differentiate(e, Op::Parameter, 4);
        QCOMPARE(evaluate(dk, { [](int) { return 3.0; }, [](int) { return 10.0; } }).value(), 9.0);
        QVERIFY(isNumber(differentiate(e, Op::Parameter, 5), 0.0));
        QVERIFY(isNumber(differentiate(e, Op::Variable, 1), 0.0));
    }

    void evaluatesLeavesThroughCallbacks()
    {
        QVERIFY(!evaluate(parse(u"a + 1").value(), {}).has_value());
        QVERIFY(!evaluate(variable(0), {}).has_value());
        const LeafValues values { [](int i) { return 10.0 * i; }, [](int i) { return i + 0.5; } };
        QCOMPARE(evaluate(add(variable(2), parameter(1)), values).value(), 21.5);
        QVERIFY(std::isinf(evaluate(parse(u"1/0").value(), {}).value()));
        // Only the chosen branch of an if is evaluated.
        QCOMPARE(evaluate(ifThenElse(binary(Op::Greater, variable(1), number(0)), number(1),
                              symbol(QStringLiteral("u"))),
                     values)
                     .value(),
            1.0);
        QCOMPARE(evaluate(binary(Op::And, number(0.0), symbol(QStringLiteral("u"))), values).value(), 0.0);
        QVERIFY(!evaluate(binary(Op::And, number(1.0), symbol(QStringLiteral("u"))), values).has_value());
    }

    void substitutesAndListsLeaves()
    {
        const Expr e = parse(u"a*b + a + sin(c.d)").value();
        const Expr replaced = substitute(e, [](const Node& node) -> Expr {
            if (node.op == Op::Symbol && node.symbol == QLatin1String("a"))
                return number(2);
            if (node.op == Op::Symbol && node.symbol == QLatin1String("c.d"))
                return parameter(7);
            return nullptr;
        });
        QCOMPARE(toText(replaced, { {}, [](int i) { return QStringLiteral("P%1").arg(i); } }),
            QStringLiteral("2*b + 2 + sin(P7)"));
        QVERIFY(symbolNames(replaced) == std::set<QString> { QStringLiteral("b") });
        QVERIFY(leafIndices(replaced, Op::Parameter) == std::set<int> { 7 });
        QVERIFY(leafIndices(replaced, Op::Variable).empty());
        // Nothing to replace: the very same tree comes back.
        QCOMPARE(substitute(e, [](const Node&) -> Expr { return nullptr; }).get(), e.get());
        // Substitution folds: with a = b = 1 the sum becomes a number.
        const Expr folded = substitute(parse(u"a + b*2").value(),
            [](const Node& node) -> Expr { return node.op == Op::Symbol ? number(1) : nullptr; });
        QVERIFY(isNumber(folded, 3.0));
    }

    void measuresDepth()
    {
        QCOMPARE(depth(number(1)), 1);
        QCOMPARE(depth(parse(u"a + b*c").value()), 3);
        QCOMPARE(depth(parse(u"sin(cos(x))").value()), 3);
        // Deep generated trees are measured without recursion.
        Expr chain = variable(0);
        for (int i = 0; i < 10000; ++i)
            chain = add(chain, variable(i % 3));
        QCOMPARE(depth(chain), 10001);
        QVERIFY(!isConstant(chain));
        QVERIFY(leafIndices(chain, Op::Variable) == (std::set<int> { 0, 1, 2 }));
    }

    void walksSharedSubtreesOnce()
    {
        // s(k+1) = s(k) + sin(s(k)): 2^40 paths through 81 distinct nodes. A walk that
        // skipped the memo for a shared node would not finish.
        Expr shared = symbol(QStringLiteral("x"));
        for (int level = 0; level < 40; ++level)
            shared = add(shared, call(Func::Sin, { shared }));
        QCOMPARE(depth(shared), 81);
        QVERIFY(!isConstant(shared));
        QVERIFY(symbolNames(shared) == std::set<QString> { QStringLiteral("x") });
        const Expr replaced = substitute(
            shared, [](const Node& node) -> Expr { return node.op == Op::Symbol ? parameter(3) : nullptr; });
        QCOMPARE(depth(replaced), 81);
        QVERIFY(leafIndices(replaced, Op::Parameter) == std::set<int> { 3 });
        QVERIFY(symbolNames(replaced).empty());
        // A shared subtree stays shared after substitution.
        QCOMPARE(replaced->args[0].get(), replaced->args[1]->args[0].get());
        // Nodes held once (a parsed expression) are substituted alike.
        const Expr parsed = parse(u"x*(x + sin(x))").value();
        const Expr substituted = substitute(
            parsed, [](const Node& node) -> Expr { return node.op == Op::Symbol ? parameter(1) : nullptr; });
        QCOMPARE(toText(substituted, { {}, [](int i) { return QStringLiteral("P%1").arg(i); } }),
            QStringLiteral("P1*(P1 + sin(P1))"));
    }

    void measuresDepthOfSmallAndBushyTrees()
    {
        // Around the recursive walk's limits (64 levels, 256 visits) and past them.
        for (int levels : { 63, 64, 65, 300 }) {
            Expr chain = variable(0);
            for (int i = 1; i < levels; ++i)
                chain = call(Func::Sin, { chain });
            QCOMPARE(depth(chain), levels);
        }
        // A full binary tree of 1023 distinct nodes, 10 levels.
        std::vector<Expr> row;
        for (int i = 0; i < 512; ++i)
            row.push_back(variable(i));
        while (row.size() > 1) {
            std::vector<Expr> above;
            for (std::size_t i = 0; i + 1 < row.size(); i += 2)
                above.push_back(mul(row[i], row[i + 1]));
            row = above;
        }
        QCOMPARE(depth(row.front()), 10);
        QCOMPARE(static_cast<int>(leafIndices(row.front(), Op::Variable).size()), 512);
    }

    void printsLatex_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("expected");
        QTest::newRow("fraction") << "a/b"
                                  << "\\frac{a}{b}";
        QTest::newRow("subscript and power") << "k_lh*x^2"
                                             << "k_{lh} \\cdot x^{2}";
        QTest::newRow("function") << "sin(x)"
                                  << "\\sin\\left(x\\right)";
        QTest::newRow("dotted name") << "C1.q"
                                     << "\\mathrm{C1.q}";
        QTest::newRow("dotted name with subscript") << "arm.k_lh"
                                                    << "\\mathrm{arm.k}_{lh}";
        QTest::newRow("dotted greek") << "arm.omega_0"
                                      << "\\mathrm{arm.}\\omega_{0}";
        QTest::newRow("greek") << "omega_0*t"
                               << "\\omega_{0} \\cdot t";
        QTest::newRow("bracketed base") << "(a+b)^2"
                                        << "\\left(a + b\\right)^{2}";
        QTest::newRow("fraction as base") << "(a/b)^2"
                                          << "\\left(\\frac{a}{b}\\right)^{2}";
        QTest::newRow("sqrt") << "sqrt(x)"
                              << "\\sqrt{x}";
        QTest::newRow("abs") << "abs(x)"
                             << "\\left|x\\right|";
        QTest::newRow("scientific") << "1e-6*x"
                                    << "10^{-6} \\cdot x";
        QTest::newRow("mantissa") << "2.5e-7*x"
                                  << "2.5 \\cdot 10^{-7} \\cdot x";
        QTest::newRow("long name") << "mass + 1"
                                   << "\\mathrm{mass} + 1";
        QTest::newRow("difference") << "a - (b + c)"
                                    << "a - \\left(b + c\\right)";
        QTest::newRow("associative sum") << "a + (b + c)"
                                         << "a + b + c";
        QTest::newRow("comparison") << "x <= 1"
                                    << "x \\le 1";
        QTest::newRow("cases")
            << "if(x > 0, x, 0 - x)"
            << "\\begin{cases} x & \\text{if } x > 0 \\\\ -x & \\text{otherwise} \\end{cases}";
    }
    void printsLatex()
    {
        QFETCH(QString, text);
        QFETCH(QString, expected);
        const Result<Expr> parsed = parse(text);
        QVERIFY2(parsed, qPrintable(parsed.errorText()));
        QCOMPARE(toLatex(*parsed), expected);
    }

    void namesLeavesThroughCallbacks()
    {
        const Expr e = add(mul(parameter(0), variable(1)), number(1));
        const LeafNames names { [](int i) { return QStringLiteral("C1.q%1").arg(i); },
            [](int i) { return QStringLiteral("k_%1").arg(i); } };
        QCOMPARE(toText(e, names), QStringLiteral("k_0*C1.q1 + 1"));
        QCOMPARE(toLatex(e, names), QStringLiteral("k_{0} \\cdot \\mathrm{C1.q1} + 1"));
        QCOMPARE(toText(e), QStringLiteral("p0*v1 + 1"));
    }
};

QTEST_APPLESS_MAIN(TestExpression)
#include "test_expression.moc"
