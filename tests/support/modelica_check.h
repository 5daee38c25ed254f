#pragma once
// A small Modelica reader of our own for the subset core/io/modelica_export writes (one flat
// model: Real parameters and variables with modifiers, equations of expressions), strict
// where Modelica is: a unary minus only at the start of a sum, `^` not chained, quoted
// identifiers 'C1.q', every statement ended by ';'. It checks the model is balanced (as many
// equations as unknowns), that every name used is declared, and evaluates the equations
// numerically (explicit ones by substitution, the rest by Newton's method) so a test can
// compare them with Paynter's own evaluation.
#include <Eigen/Dense>

#include <QHash>
#include <QRegularExpression>
#include <QSet>
#include <QString>
#include <QStringList>

#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

namespace paynter::test::modelica {

struct Node;
using NodePtr = std::shared_ptr<Node>;

struct Node {
    enum Kind { Number, Name, Call, Der, Neg, Not, Binary, If, Bool } kind = Number;
    double number = 0.0;
    QString text; // the name, function or operator
    std::vector<NodePtr> args; // If: cond1, then1, cond2, then2, ..., else
};

struct Declaration {
    QString name;
    bool parameter = false;
    NodePtr binding; // "= expr"
    NodePtr start; // start = expr
    bool fixed = false;
    QString unit;
};

struct Equation {
    NodePtr lhs, rhs;
};

struct Model {
    QString name;
    std::vector<Declaration> declarations;
    std::vector<Equation> equations;
};

struct ParseResult {
    std::optional<Model> model;
    QString error; // "line N: ..." when model is empty
};

namespace detail {

    struct Token {
        enum Kind { Ident, Number, String, Symbol, End } kind = End;
        QString text;
        double number = 0.0;
        int line = 1;
    };

    inline bool isKeyword(const QString& s)
    {
        static const QStringList words { QStringLiteral("model"), QStringLiteral("end"),
            QStringLiteral("equation"), QStringLiteral("parameter"), QStringLiteral("Real"),
            QStringLiteral("if"), QStringLiteral("then"), QStringLiteral("elseif"), QStringLiteral("else"),
            QStringLiteral("and"), QStringLiteral("or"), QStringLiteral("not"), QStringLiteral("der"),
            QStringLiteral("true"), QStringLiteral("false"), QStringLiteral("time") };
        return words.contains(s);
    }

    class Lexer {
    public:
        explicit Lexer(const QString& text)
            : m_text(text)
        {
        }

        std::optional<std::vector<Token>> tokens(QString& error)
        {
            std::vector<Token> out;
            while (true) {
                skipSpace();
                Token t;
                t.line = m_line;
                if (m_pos >= m_text.size()) {
                    out.push_back(t);
                    return out;
                }
                const QChar c = m_text[m_pos];
                if (c.isLetter() || c == QLatin1Char('_')) {
                    const qsizetype start = m_pos;
                    while (m_pos < m_text.size()
                        && (m_text[m_pos].isLetterOrNumber() || m_text[m_pos] == QLatin1Char('_')))
                        ++m_pos;
                    t.kind = Token::Ident;
                    t.text = m_text.mid(start, m_pos - start);
                } else if (c == QLatin1Char('\'')) { // Q-IDENT
                    const qsizetype end = m_text.indexOf(QLatin1Char('\''), m_pos + 1);
                    if (end < 0 || m_text.mid(m_pos, end - m_pos).contains(QLatin1Char('\n'))) {
                        error = QStringLiteral("line %1: unterminated quoted identifier").arg(m_line);
                        return std::nullopt;
                    }
                    t.kind = Token::Ident;
                    t.text = m_text.mid(m_pos, end - m_pos + 1);
                    m_pos = end + 1;
                } else if (c.isDigit()) {
                    const qsizetype start = m_pos;
                    while (m_pos < m_text.size() && m_text[m_pos].isDigit())
                        ++m_pos;
                    if (m_pos < m_text.size() && m_text[m_pos] == QLatin1Char('.'))
                        for (++m_pos; m_pos < m_text.size() && m_text[m_pos].isDigit();)
                            ++m_pos;
                    if (m_pos < m_text.size()
                        && (m_text[m_pos] == QLatin1Char('e') || m_text[m_pos] == QLatin1Char('E'))) {
                        ++m_pos;
                        if (m_pos < m_text.size()
                            && (m_text[m_pos] == QLatin1Char('+') || m_text[m_pos] == QLatin1Char('-')))
                            ++m_pos;
                        if (m_pos >= m_text.size() || !m_text[m_pos].isDigit()) {
                            error = QStringLiteral("line %1: bad number exponent").arg(m_line);
                            return std::nullopt;
                        }
                        while (m_pos < m_text.size() && m_text[m_pos].isDigit())
                            ++m_pos;
                    }
                    t.kind = Token::Number;
                    t.text = m_text.mid(start, m_pos - start);
                    t.number = t.text.toDouble();
                } else if (c == QLatin1Char('"')) {
                    QString s;
                    for (++m_pos; m_pos < m_text.size() && m_text[m_pos] != QLatin1Char('"'); ++m_pos) {
                        if (m_text[m_pos] == QLatin1Char('\\'))
                            ++m_pos;
                        if (m_pos < m_text.size())
                            s += m_text[m_pos];
                    }
                    if (m_pos >= m_text.size()) {
                        error = QStringLiteral("line %1: unterminated string").arg(t.line);
                        return std::nullopt;
                    }
                    ++m_pos;
                    t.kind = Token::String;
                    t.text = s;
                } else {
                    static const QStringList two { QStringLiteral("<="), QStringLiteral(">="),
                        QStringLiteral("=="), QStringLiteral("<>") };
                    const QString pair = m_text.mid(m_pos, 2);
                    t.kind = Token::Symbol;
                    if (two.contains(pair)) {
                        t.text = pair;
                        m_pos += 2;
                    } else if (QStringLiteral("()+-*/^=<>,;").contains(c)) {
                        t.text = c;
                        ++m_pos;
                    } else {
                        error = QStringLiteral("line %1: unexpected character '%2'").arg(m_line).arg(c);
                        return std::nullopt;
                    }
                }
                out.push_back(t);
            }
        }

    private:
        void skipSpace()
        {
            while (m_pos < m_text.size()) {
                if (m_text[m_pos] == QLatin1Char('\n')) {
                    ++m_line;
                    ++m_pos;
                } else if (m_text[m_pos].isSpace()) {
                    ++m_pos;
                } else if (m_text.mid(m_pos, 2) == QLatin1String("//")) {
                    while (m_pos < m_text.size() && m_text[m_pos] != QLatin1Char('\n'))
                        ++m_pos;
                } else {
                    return;
                }
            }
        }

        const QString& m_text;
        qsizetype m_pos = 0;
        int m_line = 1;
    };

    struct Failure {
        QString message;
    };

    class Parser {
    public:
        explicit Parser(std::vector<Token> tokens)
            : m_tokens(std::move(tokens))
        {
        }

        Model model()
        {
            Model m;
            expectWord(QStringLiteral("model"));
            m.name = identifier();
            if (peek().kind == Token::String)
                next();
            while (!isWord(QStringLiteral("equation")))
                m.declarations.push_back(declaration());
            next();
            while (!isWord(QStringLiteral("end"))) {
                Equation e;
                e.lhs = expression();
                expectSymbol(QStringLiteral("="));
                e.rhs = expression();
                expectSymbol(QStringLiteral(";"));
                m.equations.push_back(e);
            }
            next();
            if (identifier() != m.name)
                fail(QStringLiteral("'end' names another class than %1").arg(m.name));
            expectSymbol(QStringLiteral(";"));
            if (peek().kind != Token::End)
                fail(QStringLiteral("text after the end of the model"));
            return m;
        }

    private:
        const Token& peek() const { return m_tokens[m_pos]; }
        Token next() { return m_tokens[m_pos < m_tokens.size() - 1 ? m_pos++ : m_pos]; }
        [[noreturn]] void fail(const QString& message) const
        {
            throw Failure {
                QStringLiteral("line %1: %2 (at '%3')").arg(peek().line).arg(message, peek().text)
            };
        }
        bool isWord(const QString& w) const { return peek().kind == Token::Ident && peek().text == w; }
        bool isSymbol(const QString& s) const { return peek().kind == Token::Symbol && peek().text == s; }
        void expectWord(const QString& w)
        {
            if (!isWord(w))
                fail(QStringLiteral("expected '%1'").arg(w));
            next();
        }
        void expectSymbol(const QString& s)
        {
            if (!isSymbol(s))
                fail(QStringLiteral("expected '%1'").arg(s));
            next();
        }
        QString identifier()
        {
            if (peek().kind != Token::Ident || isKeyword(peek().text))
                fail(QStringLiteral("expected an identifier"));
            return next().text;
        }

        Declaration declaration()
        {
            Declaration d;
            if (isWord(QStringLiteral("parameter"))) {
                d.parameter = true;
                next();
            }
            expectWord(QStringLiteral("Real"));
            d.name = identifier();
            if (isSymbol(QStringLiteral("("))) {
                next();
                do {
                    const QString key = identifier();
                    expectSymbol(QStringLiteral("="));
                    if (key == QLatin1String("unit")) {
                        if (peek().kind != Token::String)
                            fail(QStringLiteral("unit needs a string"));
                        d.unit = next().text;
                    } else if (key == QLatin1String("start")) {
                        d.start = expression();
                    } else if (key == QLatin1String("fixed")) {
                        if (!isWord(QStringLiteral("true")) && !isWord(QStringLiteral("false")))
                            fail(QStringLiteral("fixed needs true or false"));
                        d.fixed = next().text == QLatin1String("true");
                    } else {
                        fail(QStringLiteral("unknown modifier %1").arg(key));
                    }
                } while (isSymbol(QStringLiteral(",")) && (next(), true));
                expectSymbol(QStringLiteral(")"));
            }
            if (isSymbol(QStringLiteral("="))) {
                next();
                d.binding = expression();
            }
            if (peek().kind == Token::String)
                next();
            expectSymbol(QStringLiteral(";"));
            return d;
        }

        NodePtr make(Node::Kind kind, QString text, std::vector<NodePtr> args)
        {
            auto n = std::make_shared<Node>();
            n->kind = kind;
            n->text = std::move(text);
            n->args = std::move(args);
            return n;
        }

        NodePtr expression()
        {
            if (!isWord(QStringLiteral("if")))
                return logical();
            next();
            std::vector<NodePtr> parts;
            parts.push_back(expression());
            expectWord(QStringLiteral("then"));
            parts.push_back(expression());
            while (isWord(QStringLiteral("elseif"))) {
                next();
                parts.push_back(expression());
                expectWord(QStringLiteral("then"));
                parts.push_back(expression());
            }
            expectWord(QStringLiteral("else"));
            parts.push_back(expression());
            return make(Node::If, {}, parts);
        }

        NodePtr logical()
        {
            NodePtr left = conjunction();
            while (isWord(QStringLiteral("or"))) {
                next();
                left = make(Node::Binary, QStringLiteral("or"), { left, conjunction() });
            }
            return left;
        }
        NodePtr conjunction()
        {
            NodePtr left = negation();
            while (isWord(QStringLiteral("and"))) {
                next();
                left = make(Node::Binary, QStringLiteral("and"), { left, negation() });
            }
            return left;
        }
        NodePtr negation()
        {
            if (isWord(QStringLiteral("not"))) {
                next();
                return make(Node::Not, {}, { relation() });
            }
            return relation();
        }
        NodePtr relation()
        {
            NodePtr left = arithmetic();
            static const QStringList ops { QStringLiteral("<"), QStringLiteral("<="), QStringLiteral(">"),
                QStringLiteral(">="), QStringLiteral("=="), QStringLiteral("<>") };
            if (peek().kind == Token::Symbol && ops.contains(peek().text)) {
                const QString op = next().text;
                return make(Node::Binary, op, { left, arithmetic() });
            }
            return left;
        }
        // Modelica: arithmetic_expression = [add_op] term { add_op term }.
        NodePtr arithmetic()
        {
            NodePtr left;
            if (isSymbol(QStringLiteral("-")) || isSymbol(QStringLiteral("+"))) {
                const bool minus = next().text == QLatin1String("-");
                left = term();
                if (minus)
                    left = make(Node::Neg, {}, { left });
            } else {
                left = term();
            }
            while (isSymbol(QStringLiteral("+")) || isSymbol(QStringLiteral("-"))) {
                const QString op = next().text;
                left = make(Node::Binary, op, { left, term() });
            }
            return left;
        }
        NodePtr term()
        {
            NodePtr left = factor();
            while (isSymbol(QStringLiteral("*")) || isSymbol(QStringLiteral("/"))) {
                const QString op = next().text;
                left = make(Node::Binary, op, { left, factor() });
            }
            return left;
        }
        // factor = primary [ "^" primary ]: no chains, no sign after ^.
        NodePtr factor()
        {
            NodePtr base = primary();
            if (isSymbol(QStringLiteral("^"))) {
                next();
                base = make(Node::Binary, QStringLiteral("^"), { base, primary() });
                if (isSymbol(QStringLiteral("^")))
                    fail(QStringLiteral("chained ^ needs parentheses"));
            }
            return base;
        }
        NodePtr primary()
        {
            const Token& t = peek();
            if (t.kind == Token::Number) {
                auto n = make(Node::Number, t.text, {});
                n->number = t.number;
                next();
                return n;
            }
            if (isSymbol(QStringLiteral("("))) {
                next();
                NodePtr inner = expression();
                expectSymbol(QStringLiteral(")"));
                return inner;
            }
            if (isWord(QStringLiteral("true")) || isWord(QStringLiteral("false")))
                return make(Node::Bool, next().text, {});
            if (isWord(QStringLiteral("time")))
                return make(Node::Name, next().text, {});
            if (isWord(QStringLiteral("der"))) {
                next();
                expectSymbol(QStringLiteral("("));
                NodePtr n = make(Node::Der, identifier(), {});
                expectSymbol(QStringLiteral(")"));
                return n;
            }
            const QString name = identifier();
            if (!isSymbol(QStringLiteral("(")))
                return make(Node::Name, name, {});
            next();
            std::vector<NodePtr> args;
            if (!isSymbol(QStringLiteral(")"))) {
                args.push_back(expression());
                while (isSymbol(QStringLiteral(","))) {
                    next();
                    args.push_back(expression());
                }
            }
            expectSymbol(QStringLiteral(")"));
            return make(Node::Call, name, args);
        }

        std::vector<Token> m_tokens;
        std::size_t m_pos = 0;
    };

} // namespace detail

inline ParseResult parse(const QString& text)
{
    QString error;
    detail::Lexer lexer(text);
    auto tokens = lexer.tokens(error);
    if (!tokens)
        return { std::nullopt, error };
    try {
        detail::Parser parser(std::move(*tokens));
        return { parser.model(), {} };
    } catch (const detail::Failure& f) {
        return { std::nullopt, f.message };
    }
}

// The functions Modelica has built in that the exporter may call, with their arity.
inline int builtinArity(const QString& name)
{
    static const QHash<QString, int> arity { { QStringLiteral("sin"), 1 }, { QStringLiteral("cos"), 1 },
        { QStringLiteral("tan"), 1 }, { QStringLiteral("asin"), 1 }, { QStringLiteral("acos"), 1 },
        { QStringLiteral("atan"), 1 }, { QStringLiteral("atan2"), 2 }, { QStringLiteral("sinh"), 1 },
        { QStringLiteral("cosh"), 1 }, { QStringLiteral("tanh"), 1 }, { QStringLiteral("exp"), 1 },
        { QStringLiteral("log"), 1 }, { QStringLiteral("log10"), 1 }, { QStringLiteral("sqrt"), 1 },
        { QStringLiteral("abs"), 1 }, { QStringLiteral("sign"), 1 }, { QStringLiteral("min"), 2 },
        { QStringLiteral("max"), 2 }, { QStringLiteral("floor"), 1 }, { QStringLiteral("ceil"), 1 } };
    return arity.value(name, -1);
}

// Modelica's unit grammar (the specification's unit_expression): "kg.m/s2", "m/(N.s)", "1/s", "Ohm".
inline bool isModelicaUnit(const QString& unit)
{
    static const QRegularExpression grammar(QStringLiteral(
        R"(^(1|[A-Za-z]+(-?[0-9]+)?(\.[A-Za-z]+(-?[0-9]+)?)*)(/([A-Za-z]+(-?[0-9]+)?|\([A-Za-z]+(-?[0-9]+)?(\.[A-Za-z]+(-?[0-9]+)?)*\)))?$)"));
    return grammar.match(unit).hasMatch();
}

// Semantic problems: undeclared names, unknown functions, der() of a non-state, unbalanced
// equations. Empty when the model is sound.
inline QStringList problems(const Model& m)
{
    QStringList out;
    QHash<QString, const Declaration*> declared;
    for (const auto& d : m.declarations) {
        if (declared.contains(d.name))
            out << QStringLiteral("%1 declared twice").arg(d.name);
        declared.insert(d.name, &d);
    }
    QSet<QString> derived;
    std::function<void(const NodePtr&, const QString&)> visit = [&](const NodePtr& n, const QString& where) {
        switch (n->kind) {
        case Node::Name:
            if (n->text != QLatin1String("time") && !declared.contains(n->text))
                out << QStringLiteral("%1: %2 is not declared").arg(where, n->text);
            break;
        case Node::Der: {
            const Declaration* d = declared.value(n->text);
            if (!d || d->parameter)
                out << QStringLiteral("%1: der(%2) of no variable").arg(where, n->text);
            derived.insert(n->text);
            break;
        }
        case Node::Call:
            if (builtinArity(n->text) != int(n->args.size()))
                out << QStringLiteral("%1: %2 with %3 arguments is no Modelica function")
                           .arg(where, n->text)
                           .arg(n->args.size());
            break;
        default:
            break;
        }
        for (const auto& a : n->args)
            visit(a, where);
    };
    int unknowns = 0;
    for (const auto& d : m.declarations) {
        if (d.parameter) {
            if (!d.binding)
                out << QStringLiteral("parameter %1 has no value").arg(d.name);
            else
                visit(d.binding, d.name);
        } else {
            ++unknowns;
            if (d.binding)
                out << QStringLiteral("variable %1 has a binding equation").arg(d.name);
        }
        if (d.start)
            visit(d.start, d.name);
        if (!d.unit.isEmpty() && !isModelicaUnit(d.unit))
            out << QStringLiteral("%1: unit \"%2\" is not Modelica unit syntax").arg(d.name, d.unit);
    }
    for (std::size_t i = 0; i < m.equations.size(); ++i) {
        const QString where = QStringLiteral("equation %1").arg(i + 1);
        visit(m.equations[i].lhs, where);
        visit(m.equations[i].rhs, where);
    }
    for (const auto& d : m.declarations)
        if (derived.contains(d.name) && (!d.start || !d.fixed))
            out << QStringLiteral("state %1 has no fixed start value").arg(d.name);
    if (int(m.equations.size()) != unknowns)
        out << QStringLiteral("unbalanced: %1 equations for %2 unknowns")
                   .arg(m.equations.size())
                   .arg(unknowns);
    return out;
}

// Values of names: parameters, time, states and der(states) as "der(x)", algebraics.
using Values = QHash<QString, double>;

inline std::optional<double> evaluate(const NodePtr& n, const Values& v)
{
    auto arg = [&](int i) { return evaluate(n->args[std::size_t(i)], v); };
    switch (n->kind) {
    case Node::Number:
        return n->number;
    case Node::Bool:
        return n->text == QLatin1String("true") ? 1.0 : 0.0;
    case Node::Name:
        if (auto it = v.find(n->text); it != v.end())
            return *it;
        return std::nullopt;
    case Node::Der:
        if (auto it = v.find(QStringLiteral("der(%1)").arg(n->text)); it != v.end())
            return *it;
        return std::nullopt;
    case Node::Neg: {
        const auto a = arg(0);
        return a ? std::optional(-*a) : std::nullopt;
    }
    case Node::Not: {
        const auto a = arg(0);
        return a ? std::optional(*a == 0.0 ? 1.0 : 0.0) : std::nullopt;
    }
    case Node::If: {
        for (std::size_t i = 0; i + 1 < n->args.size(); i += 2) {
            const auto c = evaluate(n->args[i], v);
            if (!c)
                return std::nullopt;
            if (*c != 0.0)
                return evaluate(n->args[i + 1], v);
        }
        return evaluate(n->args.back(), v);
    }
    case Node::Call: {
        std::vector<double> a;
        for (std::size_t i = 0; i < n->args.size(); ++i) {
            const auto x = arg(int(i));
            if (!x)
                return std::nullopt;
            a.push_back(*x);
        }
        const QString& f = n->text;
        if (f == QLatin1String("sin"))
            return std::sin(a[0]);
        if (f == QLatin1String("cos"))
            return std::cos(a[0]);
        if (f == QLatin1String("tan"))
            return std::tan(a[0]);
        if (f == QLatin1String("asin"))
            return std::asin(a[0]);
        if (f == QLatin1String("acos"))
            return std::acos(a[0]);
        if (f == QLatin1String("atan"))
            return std::atan(a[0]);
        if (f == QLatin1String("atan2"))
            return std::atan2(a[0], a[1]);
        if (f == QLatin1String("sinh"))
            return std::sinh(a[0]);
        if (f == QLatin1String("cosh"))
            return std::cosh(a[0]);
        if (f == QLatin1String("tanh"))
            return std::tanh(a[0]);
        if (f == QLatin1String("exp"))
            return std::exp(a[0]);
        if (f == QLatin1String("log"))
            return std::log(a[0]);
        if (f == QLatin1String("log10"))
            return std::log10(a[0]);
        if (f == QLatin1String("sqrt"))
            return std::sqrt(a[0]);
        if (f == QLatin1String("abs"))
            return std::abs(a[0]);
        if (f == QLatin1String("sign"))
            return double((a[0] > 0) - (a[0] < 0));
        if (f == QLatin1String("min"))
            return std::min(a[0], a[1]);
        if (f == QLatin1String("max"))
            return std::max(a[0], a[1]);
        if (f == QLatin1String("floor"))
            return std::floor(a[0]);
        if (f == QLatin1String("ceil"))
            return std::ceil(a[0]);
        return std::nullopt;
    }
    case Node::Binary: {
        const auto a = arg(0);
        const auto b = arg(1);
        if (!a || !b)
            return std::nullopt;
        const QString& op = n->text;
        if (op == QLatin1String("+"))
            return *a + *b;
        if (op == QLatin1String("-"))
            return *a - *b;
        if (op == QLatin1String("*"))
            return *a * *b;
        if (op == QLatin1String("/"))
            return *a / *b;
        if (op == QLatin1String("^"))
            return std::pow(*a, *b);
        if (op == QLatin1String("<"))
            return double(*a < *b);
        if (op == QLatin1String("<="))
            return double(*a <= *b);
        if (op == QLatin1String(">"))
            return double(*a > *b);
        if (op == QLatin1String(">="))
            return double(*a >= *b);
        if (op == QLatin1String("=="))
            return double(*a == *b);
        if (op == QLatin1String("<>"))
            return double(*a != *b);
        if (op == QLatin1String("and"))
            return double(*a != 0.0 && *b != 0.0);
        if (op == QLatin1String("or"))
            return double(*a != 0.0 || *b != 0.0);
        return std::nullopt;
    }
    }
    return std::nullopt;
}

// The name an equation `x = ...` or `der(x) = ...` defines, "" for any other left side.
inline QString definedName(const Equation& e)
{
    if (e.lhs->kind == Node::Name)
        return e.lhs->text;
    if (e.lhs->kind == Node::Der)
        return QStringLiteral("der(%1)").arg(e.lhs->text);
    return {};
}

// Parameters from their bindings (in any order), then, with the states and time given in
// `known`, the unknowns: explicit equations by substitution while any can be evaluated,
// the remaining ones (algebraic loops, `0 = residual`) together by Newton's method with a
// difference Jacobian. Returns the values, or an error.
// The parameters' values from their bindings, in any order (added to `known`).
inline void solveParameters(const Model& m, Values& known)
{
    for (bool progress = true; progress;) {
        progress = false;
        for (const auto& d : m.declarations)
            if (d.parameter && !known.contains(d.name))
                if (const auto x = evaluate(d.binding, known)) {
                    known.insert(d.name, *x);
                    progress = true;
                }
    }
}

inline std::optional<Values> solve(const Model& m, Values known, QString& error)
{
    solveParameters(m, known);
    std::vector<bool> used(m.equations.size(), false);
    for (bool progress = true; progress;) {
        progress = false;
        for (std::size_t i = 0; i < m.equations.size(); ++i) {
            const QString target = definedName(m.equations[i]);
            if (used[i] || target.isEmpty() || known.contains(target))
                continue;
            if (const auto x = evaluate(m.equations[i].rhs, known)) {
                known.insert(target, *x);
                used[i] = true;
                progress = true;
            }
        }
    }
    QStringList unknowns;
    for (const auto& d : m.declarations) {
        if (d.parameter && !known.contains(d.name)) {
            error = QStringLiteral("parameter %1 cannot be evaluated").arg(d.name);
            return std::nullopt;
        }
        if (!d.parameter && !known.contains(d.name))
            unknowns << d.name;
        if (!d.parameter && d.start && !known.contains(QStringLiteral("der(%1)").arg(d.name)))
            unknowns << QStringLiteral("der(%1)").arg(d.name);
    }
    std::vector<std::size_t> rest;
    for (std::size_t i = 0; i < m.equations.size(); ++i)
        if (!used[i])
            rest.push_back(i);
    if (rest.size() != std::size_t(unknowns.size())) {
        error = QStringLiteral("%1 equations left for %2 unknowns (%3)")
                    .arg(rest.size())
                    .arg(unknowns.size())
                    .arg(unknowns.join(QStringLiteral(", ")));
        return std::nullopt;
    }
    const Eigen::Index n = Eigen::Index(rest.size());
    if (n == 0)
        return known;
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    auto residual = [&](const Eigen::VectorXd& guess, Eigen::VectorXd& r) {
        Values v = known;
        for (Eigen::Index k = 0; k < n; ++k)
            v.insert(unknowns[k], guess[k]);
        r.resize(n);
        for (Eigen::Index k = 0; k < n; ++k) {
            const auto l = evaluate(m.equations[rest[std::size_t(k)]].lhs, v);
            const auto rr = evaluate(m.equations[rest[std::size_t(k)]].rhs, v);
            if (!l || !rr)
                return false;
            r[k] = *l - *rr;
        }
        return true;
    };
    Eigen::VectorXd r;
    for (int iteration = 0; iteration < 50; ++iteration) {
        if (!residual(x, r)) {
            error = QStringLiteral("an equation of the loop cannot be evaluated");
            return std::nullopt;
        }
        Eigen::MatrixXd jacobian(n, n);
        for (Eigen::Index k = 0; k < n; ++k) {
            const double h = 1e-7 * std::max(1.0, std::abs(x[k]));
            Eigen::VectorXd shifted = x;
            shifted[k] += h;
            Eigen::VectorXd rk;
            residual(shifted, rk);
            jacobian.col(k) = (rk - r) / h;
        }
        const Eigen::VectorXd step = jacobian.fullPivLu().solve(r);
        x -= step;
        if (step.norm() <= 1e-14 * std::max(1.0, x.norm()))
            break;
    }
    for (Eigen::Index k = 0; k < n; ++k)
        known.insert(unknowns[k], x[k]);
    return known;
}

} // namespace paynter::test::modelica
