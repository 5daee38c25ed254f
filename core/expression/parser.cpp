#include "core/expression/parser.h"

#include "core/expression/calculus.h"
#include "core/expression/printer.h"

#include <algorithm>
#include <charconv>
#include <string>

namespace paynter::expr {

namespace {

    bool isNameStart(QChar c)
    {
        return (c >= u'a' && c <= u'z') || (c >= u'A' && c <= u'Z') || c == u'_';
    }
    bool isNameChar(QChar c)
    {
        return isNameStart(c) || (c >= u'0' && c <= u'9');
    }
    bool isDigit(QChar c)
    {
        return c >= u'0' && c <= u'9';
    }

    // Recursive descent over the grammar in parser.h. Each parse function returns nullptr
    // after recording the first error; callers check failed() and unwind. Recursion depth is
    // counted where the grammar recurses (sub-expressions, prefix operators, exponents) so
    // pathological input is refused long before the stack is at risk.
    class Parser {
    public:
        explicit Parser(QStringView text)
            : m_text(text)
        {
        }

        Result<Expr> run()
        {
            Expr result = parseOr();
            if (!failed()) {
                skipSpace();
                if (!atEnd())
                    fail(m_pos,
                        QStringLiteral("unexpected %1 after '%2' (missing operator?)")
                            .arg(describeHere(), contextBefore(m_pos)));
            }
            if (failed())
                return Result<Expr>::failure(QString(), m_error);
            return result;
        }

        // The deepest nesting the text reached (levels counted as against kMaxDepth).
        int deepest() const { return m_deepest; }

    private:
        // RAII depth counter; the guard that pushes past kMaxDepth records the error.
        class DepthGuard {
        public:
            explicit DepthGuard(Parser& parser)
                : m_parser(parser)
            {
                m_parser.m_deepest = std::max(m_parser.m_deepest, ++m_parser.m_depth);
                if (m_parser.m_depth > kMaxDepth && !m_parser.failed())
                    m_parser.fail(m_parser.m_pos,
                        QStringLiteral("expression nested deeper than %1 levels").arg(kMaxDepth));
            }
            ~DepthGuard() { --m_parser.m_depth; }
            DepthGuard(const DepthGuard&) = delete;
            DepthGuard& operator=(const DepthGuard&) = delete;
            bool ok() const { return !m_parser.failed(); }

        private:
            Parser& m_parser;
        };

        bool failed() const { return !m_error.isEmpty(); }
        bool atEnd() const { return m_pos >= m_text.size(); }
        QChar charAt(qsizetype at) const { return at < m_text.size() ? m_text[at] : QChar(); }
        QChar peek(qsizetype offset = 0) const { return charAt(m_pos + offset); }

        void skipSpace()
        {
            while (!atEnd() && peek().isSpace())
                ++m_pos;
        }

        // Consumes the token if it is next (after spaces).
        bool accept(QStringView token)
        {
            skipSpace();
            if (m_text.mid(m_pos).startsWith(token)) {
                m_pos += token.size();
                return true;
            }
            return false;
        }

        std::nullptr_t fail(qsizetype position, const QString& message)
        {
            if (!failed())
                m_error = QStringLiteral("column %1: %2").arg(position + 1).arg(message);
            return nullptr;
        }

        // The text just before a position, for "after '...'" in messages.
        QString contextBefore(qsizetype position) const
        {
            constexpr qsizetype kContext = 24;
            QString before = m_text.left(position).trimmed().toString();
            if (before.size() > kContext)
                before = QStringLiteral("...") + before.right(kContext);
            return before;
        }

        QString describeHere() const
        {
            if (atEnd())
                return QStringLiteral("end of expression");
            return QStringLiteral("'%1'").arg(peek());
        }

        Expr expectedOperand()
        {
            skipSpace();
            if (atEnd())
                return fail(m_pos,
                    QStringLiteral("expression ends after '%1'; expected a number, name or '('")
                        .arg(contextBefore(m_pos)));
            if (m_pos == 0)
                return fail(m_pos,
                    QStringLiteral("unexpected %1; expected a number, name or '('").arg(describeHere()));
            return fail(m_pos,
                QStringLiteral("unexpected %1 after '%2'; expected a number, name or '('")
                    .arg(describeHere(), contextBefore(m_pos)));
        }

        Expr parseOr()
        {
            DepthGuard guard(*this);
            if (!guard.ok())
                return nullptr;
            Expr left = parseAnd();
            while (left) {
                skipSpace();
                if (peek() == u'|' && peek(1) != u'|')
                    return fail(m_pos, QStringLiteral("'|' is not an operator; use '||' for 'or'"));
                if (!accept(u"||"))
                    break;
                Expr right = parseAnd();
                if (!right)
                    return nullptr;
                left = binary(Op::Or, left, right);
            }
            return left;
        }

        Expr parseAnd()
        {
            Expr left = parseComparison();
            while (left) {
                skipSpace();
                if (peek() == u'&' && peek(1) != u'&')
                    return fail(m_pos, QStringLiteral("'&' is not an operator; use '&&' for 'and'"));
                if (!accept(u"&&"))
                    break;
                Expr right = parseComparison();
                if (!right)
                    return nullptr;
                left = binary(Op::And, left, right);
            }
            return left;
        }

        // Recognises a comparison operator at the current position without consuming it.
        bool peekComparison(Op& op, int& length)
        {
            skipSpace();
            const QChar c = peek(), next = peek(1);
            length = next == u'=' ? 2 : 1;
            if (c == u'<')
                op = next == u'=' ? Op::LessEqual : Op::Less;
            else if (c == u'>')
                op = next == u'=' ? Op::GreaterEqual : Op::Greater;
            else if (c == u'=' && next == u'=')
                op = Op::Equal;
            else if (c == u'!' && next == u'=')
                op = Op::NotEqual;
            else
                return false;
            return true;
        }

        Expr parseComparison()
        {
            Expr left = parseSum();
            if (!left)
                return nullptr;
            skipSpace();
            if (peek() == u'=' && peek(1) != u'=')
                return fail(m_pos, QStringLiteral("'=' is not an operator; use '==' to compare"));
            Op op;
            int length;
            if (!peekComparison(op, length))
                return left;
            m_pos += length;
            Expr right = parseSum();
            if (!right)
                return nullptr;
            if (peekComparison(op, length))
                return fail(m_pos, QStringLiteral("comparisons cannot be chained; combine them with '&&'"));
            return binary(op, left, right);
        }

        Expr parseSum()
        {
            Expr left = parseProduct();
            while (left) {
                skipSpace();
                const QChar c = peek();
                if (c != u'+' && c != u'-')
                    break;
                ++m_pos;
                Expr right = parseProduct();
                if (!right)
                    return nullptr;
                left = c == u'+' ? add(left, right) : sub(left, right);
            }
            return left;
        }

        Expr parseProduct()
        {
            Expr left = parseUnary();
            while (left) {
                skipSpace();
                const QChar c = peek();
                if (c != u'*' && c != u'/')
                    break;
                if (c == u'*' && peek(1) == u'*')
                    return fail(m_pos, QStringLiteral("'**' is not an operator; use '^' for powers"));
                ++m_pos;
                Expr right = parseUnary();
                if (!right)
                    return nullptr;
                left = c == u'*' ? mul(left, right) : div(left, right);
            }
            return left;
        }

        Expr parseUnary()
        {
            skipSpace();
            const QChar c = peek();
            if ((c == u'-' || c == u'+' || c == u'!') && !(c == u'!' && peek(1) == u'=')) {
                ++m_pos;
                DepthGuard guard(*this);
                if (!guard.ok())
                    return nullptr;
                Expr operand = parseUnary();
                if (!operand)
                    return nullptr;
                if (c == u'-')
                    return neg(operand);
                if (c == u'!')
                    return logicalNot(operand);
                return operand;
            }
            return parsePower();
        }

        Expr parsePower()
        {
            Expr base = parseAtom();
            if (!base || !accept(u"^"))
                return base;
            DepthGuard guard(*this);
            if (!guard.ok())
                return nullptr;
            Expr exponent = parseUnary(); // right-associative: a^b^c = a^(b^c)
            if (!exponent)
                return nullptr;
            return pow(base, exponent);
        }

        Expr parseAtom()
        {
            skipSpace();
            const QChar c = peek();
            if (isDigit(c) || (c == u'.' && isDigit(peek(1))))
                return parseNumber();
            if (isNameStart(c))
                return parseNameOrCall();
            if (c == u'(') {
                const qsizetype open = m_pos;
                ++m_pos;
                Expr inner = parseOr();
                if (!inner)
                    return nullptr;
                if (!accept(u")")) {
                    skipSpace();
                    return fail(m_pos,
                        QStringLiteral("expected ')' after '%1' to close the '(' at column %2")
                            .arg(contextBefore(m_pos))
                            .arg(open + 1));
                }
                return inner;
            }
            return expectedOperand();
        }

        Expr parseNumber()
        {
            const qsizetype start = m_pos;
            while (isDigit(peek()))
                ++m_pos;
            if (peek() == u'.') {
                ++m_pos;
                while (isDigit(peek()))
                    ++m_pos;
            }
            if (peek() == u'e' || peek() == u'E') {
                qsizetype exponentStart = m_pos + 1;
                if (charAt(exponentStart) == u'+' || charAt(exponentStart) == u'-')
                    ++exponentStart;
                if (!isDigit(charAt(exponentStart)))
                    return fail(m_pos,
                        QStringLiteral("malformed number '%1': expected digits after the exponent")
                            .arg(m_text.mid(start, exponentStart - start)));
                m_pos = exponentStart;
                while (isDigit(peek()))
                    ++m_pos;
            }
            if (peek() == u'.' && isDigit(peek(1)))
                return fail(m_pos,
                    QStringLiteral("malformed number: a second '.' in '%1'")
                        .arg(m_text.mid(start, m_pos - start + 2)));
            // from_chars is locale independent, unlike strtod.
            const std::string digits = m_text.mid(start, m_pos - start).toLatin1().toStdString();
            double value = 0.0;
            const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
            if (error == std::errc::result_out_of_range)
                return fail(
                    start, QStringLiteral("number '%1' is out of range").arg(QString::fromStdString(digits)));
            if (error != std::errc() || end != digits.data() + digits.size())
                return fail(
                    start, QStringLiteral("malformed number '%1'").arg(QString::fromStdString(digits)));
            return number(value);
        }

        Expr parseNameOrCall()
        {
            const qsizetype start = m_pos;
            while (true) {
                while (isNameChar(peek()))
                    ++m_pos;
                if (peek() != u'.')
                    break;
                if (!isNameStart(peek(1)))
                    return fail(m_pos + 1,
                        QStringLiteral("expected a name after '.' in '%1'")
                            .arg(m_text.mid(start, m_pos + 1 - start)));
                ++m_pos;
            }
            const QString name = m_text.mid(start, m_pos - start).toString();
            skipSpace();
            if (peek() != u'(')
                return symbol(name);
            return parseCall(name, start);
        }

        Expr parseCall(const QString& name, qsizetype nameStart)
        {
            Func func = Func::Sin;
            int arity = 3;
            const bool isIf = name == QLatin1String("if");
            if (!isIf && !functionByName(name, func, arity))
                return fail(nameStart, QStringLiteral("unknown function '%1'").arg(name));
            ++m_pos; // '('
            std::vector<Expr> args;
            skipSpace();
            if (peek() != u')') {
                while (true) {
                    Expr arg = parseOr();
                    if (!arg)
                        return nullptr;
                    args.push_back(std::move(arg));
                    if (accept(u","))
                        continue;
                    if (accept(u")"))
                        break;
                    skipSpace();
                    return fail(m_pos,
                        QStringLiteral("expected ',' or ')' in the arguments of '%1' after '%2'")
                            .arg(name, contextBefore(m_pos)));
                }
            } else {
                ++m_pos;
            }
            if (static_cast<int>(args.size()) != arity)
                return fail(nameStart,
                    QStringLiteral("'%1' takes %2 argument%3, not %4")
                        .arg(name)
                        .arg(arity)
                        .arg(arity == 1 ? QString() : QStringLiteral("s"))
                        .arg(static_cast<int>(args.size())));
            if (isIf)
                return ifThenElse(args[0], args[1], args[2]);
            return call(func, std::move(args));
        }

        QStringView m_text;
        qsizetype m_pos = 0;
        int m_depth = 0;
        int m_deepest = 0;
        QString m_error;
    };

} // namespace

Result<Expr> parse(QStringView text)
{
    if (text.size() > kMaxLength)
        return Result<Expr>::failure(QString(),
            QStringLiteral("expression is %1 characters long; the limit is %2")
                .arg(text.size())
                .arg(kMaxLength));
    if (text.trimmed().isEmpty())
        return Result<Expr>::failure(QString(), QStringLiteral("column 1: empty expression"));
    Parser parser(text);
    Result<Expr> parsed = parser.run();
    if (parsed) {
        const int treeDepth = depth(*parsed);
        if (treeDepth > kMaxTreeDepth)
            return Result<Expr>::failure(QString(),
                QStringLiteral(
                    "expression has %1 levels of operators; the limit is %2 (split it into parameters)")
                    .arg(treeDepth)
                    .arg(kMaxTreeDepth));
    }
    // The printer's promise, that its text parses to the same expression, must hold up to
    // the limits. Its brackets for clarity ("a^(-b)", "-(-x)") add at most one level per
    // operator and its spaces lengthen the text, so an expression near a limit is printed
    // and refused if the printed text would pass one (found by fuzz_expression). After the
    // tree depth check: the printer recurses.
    if (parsed && (parser.deepest() > kMaxDepth / 2 || text.size() > kMaxLength / 4)) {
        const QString printed = toText(*parsed);
        if (printed.size() > kMaxLength)
            return Result<Expr>::failure(QString(),
                QStringLiteral("expression prints to %1 characters; the limit is %2")
                    .arg(printed.size())
                    .arg(kMaxLength));
        if (const auto again = Parser(printed).run(); !again)
            return Result<Expr>::failure(
                QString(), again.errorText() + QStringLiteral(" (as printed: %1...)").arg(printed.left(40)));
    }
    return parsed;
}

} // namespace paynter::expr
