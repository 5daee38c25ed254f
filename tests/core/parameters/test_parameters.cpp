// The parameter table: derived formulas, units, scoped names, errors and incremental updates.
#include "core/parameters/parameter_table.h"
#include "support/testsupport.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace paynter;
using namespace paynter::params;

namespace {

Parameter entry(const QString& name, const QString& expression, const QString& unit = QString())
{
    return Parameter { name, expression, unit, QString() };
}

double valueOf(const ParameterTable& table, const QString& name)
{
    const int index = table.indexOf(name);
    return index < 0 ? std::nan("") : table.value(index);
}

QString buildError(std::vector<Parameter> parameters)
{
    const Result<ParameterTable> table = ParameterTable::build(std::move(parameters));
    return table ? QString() : table.errorText();
}

} // namespace

class TestParameters : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void evaluatesDerivedFlexureStiffness()
    {
        // Listed out of dependency order on purpose.
        const Result<ParameterTable> table = ParameterTable::build({
            entry("k_out", "6*E*I_h/(l_h*(l_h^2 + 3*(l_h+l_l)^2))", "N/m"),
            entry("I_h", "d*t_h^3/12"),
            entry("E", "45", "GPa"),
            entry("d", "8", "mm"),
            entry("t_h", "0.8", "mm"),
            entry("l_h", "4", "mm"),
            entry("l_l", "20", "mm"),
        });
        QVERIFY2(table, qPrintable(table.errorText()));
        // By hand: I_h = 8e-3 * (0.8e-3)^3 / 12 = 3.41333e-13 m^4;
        // k_out = 6 * 45e9 * I_h / (4e-3 * (16e-6 + 3 * 576e-6)) = 0.09216 / 6.976e-6 = 13211.009 N/m.
        const double E = 45e9, d = 8e-3, t = 0.8e-3, lh = 4e-3, ll = 20e-3;
        const double I = d * t * t * t / 12;
        const double expected = 6 * E * I / (lh * (lh * lh + 3 * (lh + ll) * (lh + ll)));
        QVERIFY(test::closeRelative(valueOf(*table, "I_h"), 3.413333333333333e-13, 1e-12));
        QVERIFY(test::closeRelative(expected, 13211.00917431193, 1e-12));
        QVERIFY2(test::closeRelative(valueOf(*table, "k_out"), expected, 1e-12),
            qPrintable(QString::number(valueOf(*table, "k_out"), 'g', 17)));
        const int kOut = table->indexOf("k_out");
        QCOMPARE(table->parameter(kOut).name, QStringLiteral("k_out"));
        QCOMPARE(table->scale(kOut), 1.0);
        QVERIFY(!table->resolvedExpression(kOut)->args.empty());
        const std::vector<int>& usersOfLh = table->dependents(table->indexOf("l_h"));
        QVERIFY(std::find(usersOfLh.begin(), usersOfLh.end(), kOut) != usersOfLh.end());
        QCOMPARE(table->size(), 7);
        QCOMPARE(table->indexOf("missing"), -1);
    }

    void appliesUnitsToTheEntrysOwnNumber()
    {
        const Result<ParameterTable> table = ParameterTable::build({
            entry("E", "45", "GPa"),
            entry("k", "3", "N/mm"),
            entry("twice_k", "2*k"),
            entry("angle", "90", "deg"),
            entry("ratio", "50", "%"),
        });
        QVERIFY2(table, qPrintable(table.errorText()));
        QCOMPARE(valueOf(*table, "E"), 45e9);
        QVERIFY(test::closeRelative(valueOf(*table, "k"), 3000.0, 1e-14));
        QVERIFY(test::closeRelative(table->scale(table->indexOf("k")), 1000.0, 1e-14));
        QVERIFY(test::closeRelative(valueOf(*table, "twice_k"), 6000.0, 1e-14));
        QVERIFY(test::closeRelative(valueOf(*table, "angle"), std::numbers::pi / 2, 1e-14));
        QCOMPARE(valueOf(*table, "ratio"), 0.5);
    }

    void reportsCycles()
    {
        QCOMPARE(buildError({ entry("a", "b + 1"), entry("b", "2*a") }),
            QStringLiteral("parameter 'a': cycle a -> b -> a"));
        QCOMPARE(buildError({ entry("z", "1"), entry("c", "a"), entry("a", "b"), entry("b", "c*z") }),
            QStringLiteral("parameter 'c': cycle c -> a -> b -> c"));
        // An entry never refers to itself: the name looks further out and finds nothing.
        QCOMPARE(buildError({ entry("x", "x + 1") }), QStringLiteral("parameter 'x': unknown name 'x'"));
        // An entry merely downstream of a cycle is not reported as one.
        QCOMPARE(buildError({ entry("user", "a"), entry("a", "b"), entry("b", "a") }),
            QStringLiteral("parameter 'a': cycle a -> b -> a"));
    }

    void reportsUnknownNames()
    {
        QCOMPARE(buildError({ entry("k_l", "1"), entry("k_lb", "2*k_lh") }),
            QStringLiteral("parameter 'k_lb': unknown name 'k_lh'"));
        const QString scoped = buildError({ entry("arm.k", "stiff") });
        QVERIFY2(
            scoped.startsWith(QStringLiteral("parameter 'arm.k': unknown name 'stiff'")), qPrintable(scoped));
        QVERIFY2(scoped.contains(QStringLiteral("'arm.stiff'")), qPrintable(scoped));
    }

    void reportsDivisionByZero()
    {
        QCOMPARE(buildError({ entry("l_h", "4", "mm"), entry("x", "1/(l_h-l_h)") }),
            QStringLiteral("parameter 'x': division by zero or non-finite value in '1/(l_h-l_h)'"));
        QCOMPARE(buildError({ entry("y", "sqrt(-1)") }),
            QStringLiteral("parameter 'y': division by zero or non-finite value in 'sqrt(-1)'"));
        // Only the first failure is reported, not everything downstream of it.
        const QString downstream = buildError({ entry("a", "1/0"), entry("b", "a*2"), entry("c", "b + 1") });
        QCOMPARE(downstream, QStringLiteral("parameter 'a': division by zero or non-finite value in '1/0'"));
    }

    void reportsParseUnitAndNameErrors()
    {
        const QString parseError = buildError({ entry("p", "(1 + 2") });
        QVERIFY2(parseError.startsWith(QStringLiteral("parameter 'p': column 7: expected ')'")),
            qPrintable(parseError));
        QCOMPARE(buildError({ entry("k", "1", "N/xyz") }),
            QStringLiteral("parameter 'k': unknown unit 'xyz' in 'N/xyz'"));
        QCOMPARE(buildError({ entry("a", "1"), entry("a", "2") }),
            QStringLiteral("parameter 'a': defined more than once"));
        QVERIFY(buildError({ entry("pi", "3") }).contains(QStringLiteral("reserved")));
        // All such errors are collected in one pass.
        const Result<ParameterTable> many
            = ParameterTable::build({ entry("a", "("), entry("b", "c"), entry("d", "1", "q") });
        QVERIFY(!many);
        QCOMPARE(many.errors().size(), std::size_t(3));
        QCOMPARE(many.errors().items()[0].location, QStringLiteral("parameter 'a'"));
    }

    void elementParameterSeesTheOuterName()
    {
        // "R1.R = R": the element's own parameter named like a global one reads the global.
        auto table
            = ParameterTable::build({ entry("R", "10"), entry("R1.R", "R"), entry("R1.Rtwice", "2*R") });
        QVERIFY2(table.ok(), qPrintable(table.errorText()));
        QCOMPARE(table->value(table->indexOf(QStringLiteral("R1.R"))), 10.0);
        // Other entries of the element's scope still see its own entries first.
        QCOMPARE(table->value(table->indexOf(QStringLiteral("R1.Rtwice"))), 20.0);
    }

    void resolvesNamesByScope()
    {
        const Result<ParameterTable> table = ParameterTable::build({
            entry("y", "100"),
            entry("a.y", "2"),
            entry("a.b.x", "y*10"), // a.b.y does not exist, so a.y
            entry("a.c.w", "5"),
            entry("c.w", "7"),
            entry("a.b.z", "c.w"), // dotted names are scoped the same way: a.c.w
            entry("a.b.g", "c.w + a.y + pi*0"),
            entry("top", "c.w"),
            entry("circle", "2*pi"),
        });
        QVERIFY2(table, qPrintable(table.errorText()));
        QCOMPARE(valueOf(*table, "a.b.x"), 20.0);
        QCOMPARE(valueOf(*table, "a.b.z"), 5.0);
        QCOMPARE(valueOf(*table, "a.b.g"), 7.0);
        QCOMPARE(valueOf(*table, "top"), 7.0);
        QCOMPARE(valueOf(*table, "circle"), 2 * std::numbers::pi);
        QCOMPARE(table->resolve("y", "a.b"), table->indexOf("a.y"));
        QCOMPARE(table->resolve("y", ""), table->indexOf("y"));
        QCOMPARE(table->resolve("y", "q.r"), table->indexOf("y"));
        QCOMPARE(table->resolve("c.w", "a.b"), table->indexOf("a.c.w"));
        QCOMPARE(table->resolve("nothing", "a.b"), -1);
        QCOMPARE(table->resolve("pi", ""), -1);
    }

    void setExpressionUpdatesDependents()
    {
        Result<ParameterTable> built = ParameterTable::build({
            entry("a", "1"),
            entry("b", "2*a"),
            entry("c", "b + a"),
            entry("d", "5"),
            entry("e", "1/a"),
            entry("m", "3", "mm"),
        });
        QVERIFY2(built, qPrintable(built.errorText()));
        ParameterTable& table = *built;
        const int a = table.indexOf("a"), b = table.indexOf("b"), c = table.indexOf("c"),
                  d = table.indexOf("d"), m = table.indexOf("m");
        QVERIFY((table.dependents(a) == std::vector<int> { b, c, table.indexOf("e") }));

        QVERIFY(table.setExpression(a, "3").empty());
        QCOMPARE(table.value(b), 6.0);
        QCOMPARE(table.value(c), 9.0);
        QCOMPARE(valueOf(table, "e"), 1.0 / 3.0);
        QCOMPARE(table.value(d), 5.0);
        QCOMPARE(table.parameter(a).expression, QStringLiteral("3"));

        // b now depends on d, which comes after it in the list.
        QVERIFY(table.setExpression(b, "d*10").empty());
        QCOMPARE(table.value(b), 50.0);
        QCOMPARE(table.value(c), 53.0);
        QVERIFY((table.dependents(a) == std::vector<int> { c, table.indexOf("e") }));
        QVERIFY((table.dependents(d) == std::vector<int> { b }));
        QVERIFY(table.setExpression(d, "7").empty());
        QCOMPARE(table.value(b), 70.0);
        QCOMPARE(table.value(c), 73.0);

        // The entry's unit applies to the new expression too.
        QVERIFY(table.setExpression(m, "4").empty());
        QCOMPARE(table.value(m), 4e-3);
    }

    void setExpressionIsAtomicOnError()
    {
        Result<ParameterTable> built = ParameterTable::build({
            entry("a", "1"),
            entry("b", "2*a"),
            entry("c", "b + a"),
            entry("d", "5"),
            entry("e", "1/a"),
            entry("x", "1"),
            entry("y", "x"),
            entry("z", "y"),
        });
        QVERIFY2(built, qPrintable(built.errorText()));
        ParameterTable& table = *built;
        const int a = table.indexOf("a"), x = table.indexOf("x");
        const std::vector<double> valuesBefore = table.values();
        std::vector<std::vector<int>> dependentsBefore;
        std::vector<QString> expressionsBefore;
        for (int i = 0; i < table.size(); ++i) {
            dependentsBefore.push_back(table.dependents(i));
            expressionsBefore.push_back(table.parameter(i).expression);
        }
        const auto unchanged = [&] {
            if (table.values() != valuesBefore)
                return false;
            for (int i = 0; i < table.size(); ++i)
                if (table.dependents(i) != dependentsBefore[i]
                    || table.parameter(i).expression != expressionsBefore[i])
                    return false;
            return true;
        };

        Diagnostics errors = table.setExpression(x, "z*2");
        QCOMPARE(errors.toString(), QStringLiteral("parameter 'x': cycle x -> z -> y -> x"));
        QVERIFY(unchanged());

        errors = table.setExpression(a, "c + 1");
        QCOMPARE(errors.toString(), QStringLiteral("parameter 'a': cycle a -> c -> a"));
        QVERIFY(unchanged());

        errors = table.setExpression(a, "a + 1");
        QCOMPARE(errors.toString(), QStringLiteral("parameter 'a': unknown name 'a'"));
        QVERIFY(unchanged());

        // A value that breaks a dependent: the dependent is named and nothing changes.
        errors = table.setExpression(a, "0");
        QCOMPARE(errors.toString(),
            QStringLiteral("parameter 'e': division by zero or non-finite value in '1/a'"));
        QVERIFY(unchanged());

        errors = table.setExpression(a, "1/(d - 5)");
        QCOMPARE(errors.toString(),
            QStringLiteral("parameter 'a': division by zero or non-finite value in '1/(d - 5)'"));
        QVERIFY(unchanged());

        errors = table.setExpression(a, "nowhere*2");
        QCOMPARE(errors.toString(), QStringLiteral("parameter 'a': unknown name 'nowhere'"));
        QVERIFY(unchanged());

        errors = table.setExpression(a, "2 +");
        QVERIFY2(errors.toString().startsWith(QStringLiteral("parameter 'a': column 4")),
            qPrintable(errors.toString()));
        QVERIFY(unchanged());

        QVERIFY(table.setExpression(99, "1").hasErrors());
        QVERIFY(unchanged());
    }

    void buildsALongChain()
    {
        // 100,000 entries, each using the previous one, listed last-first so that the
        // order has to come from the dependency sort.
        constexpr int kCount = 100000;
        std::vector<Parameter> parameters;
        parameters.reserve(kCount);
        for (int i = kCount - 1; i >= 1; --i)
            parameters.push_back(
                entry(QStringLiteral("chain.p%1").arg(i), QStringLiteral("p%1 + 1").arg(i - 1)));
        parameters.push_back(entry(QStringLiteral("chain.p0"), QStringLiteral("1")));
        Result<ParameterTable> built = ParameterTable::build(std::move(parameters));
        QVERIFY2(built, qPrintable(built.errorText().left(500)));
        ParameterTable& table = *built;
        const QString last = QStringLiteral("chain.p%1").arg(kCount - 1);
        QCOMPARE(valueOf(table, last), double(kCount));
        // Changing the head re-evaluates the whole chain behind it.
        QVERIFY(table.setExpression(table.indexOf("chain.p0"), "2").empty());
        QCOMPARE(valueOf(table, last), double(kCount + 1));
        // Closing the loop is refused without touching anything.
        const Diagnostics errors = table.setExpression(table.indexOf("chain.p0"), last);
        QVERIFY(errors.hasErrors());
        QVERIFY(
            errors.toString().startsWith(QStringLiteral("parameter 'chain.p0': cycle chain.p0 -> ") + last));
        QCOMPARE(valueOf(table, last), double(kCount + 1));
    }
};

QTEST_APPLESS_MAIN(TestParameters)
#include "test_parameters.moc"
