// Hard limits (core/model/limits.h and the parser's) turn hostile or corrupted input into a
// clear message at its JSON path instead of a stack overflow or a blow-up.
#include "core/expression/parser.h"
#include "core/io/project_format.h"
#include "core/model/document.h"
#include "core/model/limits.h"
#include "core/units/unit.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>

using namespace paynter;

namespace {

Result<Project> read(const QJsonObject& root)
{
    return io::readProject(
        QJsonDocument(root).toJson(QJsonDocument::Compact), QStringLiteral("limits.bgproj"));
}

bool hasError(const Result<Project>& r, const QString& location, const QString& text)
{
    return std::any_of(r.errors().begin(), r.errors().end(),
        [&](const Diagnostic& d) { return d.location == location && d.message.contains(text); });
}

QJsonObject withElement(QJsonObject element)
{
    return { { QStringLiteral("formatVersion"), 1 }, { QStringLiteral("elements"), QJsonArray { element } } };
}

} // namespace

class TestLimits : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void namesLongerThanTheLimitAreRefused()
    {
        const QString ok(limits::kMaxNameLength, QLatin1Char('n'));
        const QString tooLong(limits::kMaxNameLength + 1, QLatin1Char('n'));
        const auto element = [](const QString& name) {
            return QJsonObject { { QStringLiteral("id"), 1 }, { QStringLiteral("type"), QStringLiteral("C") },
                { QStringLiteral("name"), name } };
        };
        QVERIFY(read(withElement(element(ok))).ok());
        const auto refused = read(withElement(element(tooLong)));
        QVERIFY(!refused.ok());
        QVERIFY2(hasError(refused, QStringLiteral("elements[0].name"),
                     QStringLiteral("element name is 257 characters long; the limit is 256")),
            qPrintable(refused.errorText()));
        QCOMPARE(refused.errors().size(), std::size_t(1)); // no second complaint quoting the name

        const QJsonObject parameters { { QStringLiteral("formatVersion"), 1 },
            { QStringLiteral("parameters"),
                QJsonArray { QJsonObject { { QStringLiteral("name"), tooLong },
                    { QStringLiteral("expression"), QStringLiteral("1") } } } } };
        QVERIFY(hasError(read(parameters), QStringLiteral("parameters[0].name"),
            QStringLiteral("parameter name is 257 characters long")));

        // The editor refuses what the reader would refuse, so a document always saves loadable.
        Document document;
        Element e;
        e.kind = ElementKind::C;
        e.name = tooLong;
        QVERIFY(!document.addElement(e).valid());
        e.name = ok;
        QVERIFY(document.addElement(e).valid());
        QVERIFY(document.addParameter({ tooLong, QStringLiteral("1"), QString(), QString() }) < 0);
    }

    void expressionsLongerThanTheLimitAreRefused()
    {
        const QString tooLong = QStringLiteral("1") + QString(limits::kMaxExpressionLength, QLatin1Char('0'));
        const QJsonObject root { { QStringLiteral("formatVersion"), 1 },
            { QStringLiteral("parameters"),
                QJsonArray { QJsonObject { { QStringLiteral("name"), QStringLiteral("k") },
                    { QStringLiteral("expression"), tooLong } } } } };
        const auto refused = read(root);
        QVERIFY2(hasError(refused, QStringLiteral("parameters[0].expression"),
                     QStringLiteral("expression is 100001 characters long; the limit is 100000")),
            qPrintable(refused.errorText()));
        const auto law = read(withElement({ { QStringLiteral("id"), 1 },
            { QStringLiteral("type"), QStringLiteral("C") }, { QStringLiteral("name"), QStringLiteral("c") },
            { QStringLiteral("law"), QStringLiteral("e = ") + tooLong } }));
        QVERIFY2(
            hasError(law, QStringLiteral("elements[0].law"), QStringLiteral("law is 100005 characters long")),
            qPrintable(law.errorText()));
        QVERIFY(expr::parse(tooLong).errorText().contains(QStringLiteral("the limit is 100000")));
    }

    void notesLongerThanTheLimitAreRefused()
    {
        const QString ok(limits::kMaxNotesLength, QLatin1Char('n'));
        const auto element = [](const QString& notes) {
            return QJsonObject { { QStringLiteral("id"), 1 }, { QStringLiteral("type"), QStringLiteral("C") },
                { QStringLiteral("name"), QStringLiteral("c") }, { QStringLiteral("notes"), notes } };
        };
        const auto read100k = read(withElement(element(ok)));
        QVERIFY2(read100k.ok(), qPrintable(read100k.errorText()));
        QCOMPARE(read100k.value().graph.elementByName(QStringLiteral("c"))->notes, ok);
        const auto refused = read(withElement(element(ok + QLatin1Char('n'))));
        QVERIFY2(hasError(refused, QStringLiteral("elements[0].notes"),
                     QStringLiteral("notes are 100001 characters long; the limit is 100000")),
            qPrintable(refused.errorText()));

        Document document;
        Element e;
        e.kind = ElementKind::C;
        e.name = QStringLiteral("c");
        const ElementId id = document.addElement(e);
        QVERIFY(!document.setElementNotes(id, ok + QLatin1Char('n')));
        QVERIFY(document.setElementNotes(id, ok));
    }

    void tooManyElementsAreRefusedBeforeReadingThem()
    {
        // Minimal entries keep the file small; the count is checked before any is read.
        QByteArray json = "{\"formatVersion\": 1, \"elements\": [";
        json.reserve(3 * (limits::kMaxItems + 1) + 64);
        for (qsizetype i = 0; i <= limits::kMaxItems; ++i)
            json += i == 0 ? "{}" : ",{}";
        json += "]}";
        const auto refused = io::readProject(json, QStringLiteral("many.bgproj"));
        QVERIFY(!refused.ok());
        QVERIFY2(hasError(refused, QStringLiteral("elements"),
                     QStringLiteral("1000001 entries; at most 1000000 are supported")),
            qPrintable(refused.errorText().left(500)));
        QCOMPARE(refused.errors().size(), std::size_t(1));
    }

    void deepNestingIsRefusedNotOverflowed()
    {
        const QByteArray deepJson
            = "{\"formatVersion\": 1, \"ui\": " + QByteArray(100000, '[') + QByteArray(100000, ']') + "}";
        const auto json = io::readProject(deepJson, QStringLiteral("deep.bgproj"));
        QVERIFY(!json.ok());
        QVERIFY2(
            json.errorText().contains(QStringLiteral("is not valid JSON")), qPrintable(json.errorText()));

        const auto parens = expr::parse(
            QString(5000, QLatin1Char('(')) + QStringLiteral("1") + QString(5000, QLatin1Char(')')));
        QVERIFY2(
            parens.errorText().contains(QStringLiteral("nested deeper than %1 levels").arg(expr::kMaxDepth)),
            qPrintable(parens.errorText()));
        const auto chain = expr::parse(QStringLiteral("a") + QStringLiteral("+a").repeated(30000));
        QVERIFY2(!chain.ok() && chain.errorText().contains(QString::number(expr::kMaxTreeDepth)),
            qPrintable(chain.errorText()));
        QVERIFY(expr::parse(QStringLiteral("a") + QStringLiteral("+a").repeated(1000)).ok());

        const auto unit = units::parse(
            QString(10000, QLatin1Char('(')) + QStringLiteral("m") + QString(10000, QLatin1Char(')')));
        QVERIFY(!unit.ok());
        QVERIFY(!unit.errorText().isEmpty());
        const auto exponent = units::parse(QStringLiteral("kg^-2147483648"));
        QVERIFY2(
            exponent.errorText().contains(QStringLiteral("out of range")), qPrintable(exponent.errorText()));
    }
};

QTEST_GUILESS_MAIN(TestLimits)
#include "test_limits.moc"
