// Element and bond names: identifiers (letters, digits and '_', not starting with a digit,
// ASCII only) and, after flattening, dot-separated identifiers.
#include "core/model/limits.h"
#include "core/model/validation.h"

#include <QTest>

using namespace paynter;

class TestNames : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void identifiers_data()
    {
        QTest::addColumn<QString>("name");
        QTest::addColumn<bool>("valid");
        QTest::addColumn<bool>("hierarchical");
        QTest::newRow("letter") << "C" << true << true;
        QTest::newRow("letters digits") << "C12" << true << true;
        QTest::newRow("underscore first") << "_x9" << true << true;
        QTest::newRow("mixed case") << "v_Mass_2" << true << true;
        QTest::newRow("empty") << "" << false << false;
        QTest::newRow("digit first") << "1C" << false << false;
        QTest::newRow("dash") << "a-b" << false << false;
        QTest::newRow("space") << "a b" << false << false;
        QTest::newRow("non-ASCII letter") << QString::fromUtf8("\xc3\xa9t\xc3\xa9") << false << false;
        QTest::newRow("Greek") << QString::fromUtf8("\xce\xbc") << false << false;
        QTest::newRow("dotted") << "pzt.Kp" << false << true;
        QTest::newRow("deep") << "a.b_2.c" << false << true;
        QTest::newRow("empty segment") << "a..b" << false << false;
        QTest::newRow("leading dot") << ".a" << false << false;
        QTest::newRow("trailing dot") << "a." << false << false;
        QTest::newRow("digit segment") << "a.1b" << false << false;
    }

    void identifiers()
    {
        QFETCH(QString, name);
        QFETCH(bool, valid);
        QFETCH(bool, hierarchical);
        QCOMPARE(isValidName(name), valid);
        QCOMPARE(isValidHierarchicalName(name), hierarchical);
    }

    void lengthLimit()
    {
        const QString longest(limits::kMaxNameLength, QLatin1Char('a'));
        QVERIFY(isValidName(longest));
        QVERIFY(!isValidName(longest + QLatin1Char('a')));
        QVERIFY(!isValidHierarchicalName(QStringLiteral("b.") + longest + QLatin1Char('a')));
    }
};

QTEST_GUILESS_MAIN(TestNames)
#include "test_names.moc"
