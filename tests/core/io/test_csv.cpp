// The one CSV module: fields quoted exactly when a reader would otherwise misread them, a
// split that gives back what was joined, and numbers that read back as the same double.
#include "core/io/csv.h"

#include <QTest>

#include <cfloat>
#include <cmath>
#include <cstring>

using namespace paynter;
using namespace paynter::io;

namespace {

QString rowLocation(int line)
{
    return QStringLiteral("t.csv: row %1").arg(line);
}

// The same bits: -0 is not 0 and a NaN would not equal itself.
bool sameBits(double a, double b)
{
    return std::memcmp(&a, &b, sizeof a) == 0;
}

} // namespace

class TestCsv : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void quotesOnlyWhatAReaderWouldMisread()
    {
        QCOMPARE(csv::field(QStringLiteral("spring.k [N/m]")), QStringLiteral("spring.k [N/m]"));
        QCOMPARE(csv::field(QString()), QString());
        QCOMPARE(csv::field(QStringLiteral("a,b")), QStringLiteral("\"a,b\""));
        QCOMPARE(csv::field(QStringLiteral("say \"hi\"")), QStringLiteral("\"say \"\"hi\"\"\""));
        QCOMPARE(csv::field(QStringLiteral("two\nlines")), QStringLiteral("\"two\nlines\""));
        QCOMPARE(csv::field(QStringLiteral("cr\rlf")), QStringLiteral("\"cr\rlf\""));
        QCOMPARE(csv::field(QStringLiteral(" padded")), QStringLiteral("\" padded\""));
        QCOMPARE(csv::field(QStringLiteral("padded ")), QStringLiteral("\"padded \""));
        QCOMPARE(csv::row({ QStringLiteral("a"), QStringLiteral("b,c"), QString() }),
            QStringLiteral("a,\"b,c\","));
    }

    void splitGivesBackWhatWasJoined()
    {
        const QStringList tricky = { QStringLiteral("plain"), QStringLiteral("a,b"),
            QStringLiteral("\"quoted\""), QStringLiteral("line\nbreak"), QStringLiteral("crlf\r\ninside"),
            QStringLiteral(" padded "), QString() };
        const QString text
            = csv::row(tricky) + QStringLiteral("\r\n") + csv::row({ QStringLiteral("next") }) + '\n';
        auto records = csv::split(text, rowLocation);
        QVERIFY2(records.ok(), qPrintable(records.errorText()));
        QCOMPARE(records->size(), std::size_t(2));
        QCOMPARE(records->at(0).fields, tricky);
        QCOMPARE(records->at(0).line, 1);
        // The two line breaks inside quotes are lines of the text: the next record starts on line 4.
        QCOMPARE(records->at(1).fields, QStringList { QStringLiteral("next") });
        QCOMPARE(records->at(1).line, 4);
    }

    void unquotedFieldsAreTrimmedAndBlankLinesSkipped()
    {
        auto records = csv::split(QStringLiteral(" a , b\n\n  \nc,\" d \"\n"), rowLocation);
        QVERIFY2(records.ok(), qPrintable(records.errorText()));
        QCOMPARE(records->size(), std::size_t(2));
        QCOMPARE(records->at(0).fields, (QStringList { QStringLiteral("a"), QStringLiteral("b") }));
        QCOMPARE(records->at(1).fields, (QStringList { QStringLiteral("c"), QStringLiteral(" d ") }));
        QCOMPARE(records->at(1).line, 4);
    }

    void malformedQuotesAreLocatedErrors()
    {
        auto inside = csv::split(QStringLiteral("a,b\nab\"c\",d\n"), rowLocation);
        QVERIFY(!inside.ok());
        QCOMPARE(inside.errors().items()[0].location, QStringLiteral("t.csv: row 2"));
        QVERIFY(inside.errorText().contains(QStringLiteral("a quote inside an unquoted field")));

        auto open = csv::split(QStringLiteral("a\n\"never\nclosed\n"), rowLocation);
        QVERIFY(!open.ok());
        QCOMPARE(open.errors().items()[0].location, QStringLiteral("t.csv: row 2"));
        QVERIFY(open.errorText().contains(QStringLiteral("unterminated quoted field")));
    }

    void exactNumbersReadBackBitForBit()
    {
        for (const double value :
            { 0.1, 1e-300, -0.0, 0.1 + 0.2, 5e-324, DBL_MIN, DBL_MAX, -123.456, 1.0 / 3.0 }) {
            const QString text = csv::exactNumber(value);
            const auto read = csv::parseNumber(text);
            QVERIFY2(read && sameBits(*read, value), qPrintable(text));
        }
        QCOMPARE(csv::exactNumber(0.1), QStringLiteral("0.1"));
        QCOMPARE(csv::exactNumber(-0.0), QStringLiteral("-0"));
        QCOMPARE(csv::exactNumber(0.1 + 0.2), QStringLiteral("0.30000000000000004"));
    }

    void resultNumbersHaveFifteenDigits()
    {
        // Decimals of up to 15 digits read back as the same double ...
        for (const double value : { 0.1, 1e-300, -123.456, 2.5e17, 0.0 }) {
            const QByteArray text = csv::number(value);
            const auto read = csv::parseNumber(QString::fromLatin1(text));
            QVERIFY2(read && sameBits(*read, value), text.constData());
        }
        QCOMPARE(csv::number(-0.0), QByteArray("0"));
        QCOMPARE(csv::number(1e-300), QByteArray("1e-300"));
        // ... and a computed value's round-off beyond them is not shown.
        QCOMPARE(csv::number(0.1 + 0.2), QByteArray("0.3"));
        QCOMPARE(csv::number(1.0 / 3.0), QByteArray("0.333333333333333"));
        QCOMPARE(csv::number(std::nan("")), QByteArray("nan"));
    }

    void numbersAreReadInCNotationOnly()
    {
        QCOMPARE(csv::parseNumber(QStringLiteral(" +2 ")), std::optional<double>(2.0));
        QCOMPARE(csv::parseNumber(QStringLiteral("-1.5e-3")), std::optional<double>(-1.5e-3));
        for (const char* bad : { "", " ", "1,5", "1.5x", "nan", "inf", "1e999", "++1", "0x10" })
            QVERIFY2(!csv::parseNumber(QString::fromLatin1(bad)), bad);
    }
};

QTEST_GUILESS_MAIN(TestCsv)
#include "test_csv.moc"
