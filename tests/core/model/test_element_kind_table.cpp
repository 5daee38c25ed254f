// The element kind table: one row per kind, in the enum's order (kindInfo() indexes it by the
// enum's value), with distinct type names that read back as their kinds.
#include "core/model/element_kind.h"

#include <QSet>
#include <QTest>

using namespace paynter;

class TestElementKindTable : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void everyKindHasItsOwnRow()
    {
        for (std::size_t i = 0; i < kAllElementKinds.size(); ++i) {
            const ElementKind kind = kAllElementKinds[i];
            QCOMPARE(static_cast<std::size_t>(kind), i);
            QVERIFY2(kindInfo(kind).kind == kind, qPrintable(kindInfo(kind).typeName));
        }
    }

    void typeNamesAreDistinctAndReadBack()
    {
        const QStringList names = allTypeNames();
        QCOMPARE(static_cast<std::size_t>(names.size()), kAllElementKinds.size());
        QCOMPARE(static_cast<std::size_t>(QSet<QString>(names.begin(), names.end()).size()),
            kAllElementKinds.size());
        for (const ElementKind kind : kAllElementKinds) {
            QVERIFY(!kindInfo(kind).typeName.isEmpty());
            QVERIFY(kindFromTypeName(kindInfo(kind).typeName) == kind);
        }
        QVERIFY(!kindFromTypeName(QStringLiteral("no such kind")));
    }

    void theLastKindIsTheSubmodel()
    {
        QVERIFY(kAllElementKinds.back() == ElementKind::Submodel);
        QCOMPARE(kindInfo(ElementKind::Submodel).typeName, QStringLiteral("submodel"));
        QCOMPARE(kindInfo(ElementKind::Se).typeName, QStringLiteral("Se"));
    }
};

QTEST_GUILESS_MAIN(TestElementKindTable)
#include "test_element_kind_table.moc"
