// Every input in tests/data/fuzz-regressions/<harness>/ goes through the same harness its
// fuzz target runs (fuzz/harness_*.h): the inputs that once crashed, hung or broke an
// oracle, and hand-written ones at the limits (deep nesting, long names, huge counts).
// A harness that finds a broken promise aborts, which fails this test like a crash.
#include "fuzz/harness_expression.h"
#include "fuzz/harness_measured_data.h"
#include "fuzz/harness_parameter_csv.h"
#include "fuzz/harness_parameter_table.h"
#include "fuzz/harness_project_reader.h"
#include "fuzz/harness_units.h"
#include "support/testsupport.h"

#include <QDir>
#include <QFile>
#include <QTest>

#include <functional>
#include <map>

using namespace paynter;

namespace {

using Harness = std::function<void(const std::uint8_t*, std::size_t)>;

const std::map<QString, Harness>& harnesses()
{
    static const std::map<QString, Harness> all = {
        { QStringLiteral("project_reader"), &fuzz::fuzzProjectReader },
        { QStringLiteral("expression"), &fuzz::fuzzExpression },
        { QStringLiteral("units"), &fuzz::fuzzUnits },
        { QStringLiteral("parameter_table"), &fuzz::fuzzParameterTable },
        { QStringLiteral("parameter_csv"), &fuzz::fuzzParameterCsv },
        { QStringLiteral("measured_data"), &fuzz::fuzzMeasuredData },
    };
    return all;
}

} // namespace

class TestFuzzRegressions : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void everyRegressionInputPasses()
    {
        const QDir root(test::sourcePath(QStringLiteral("tests/data/fuzz-regressions")));
        QVERIFY(root.exists());
        int inputs = 0;
        for (const QString& folder : root.entryList(QDir::Dirs | QDir::NoDotAndDotDot)) {
            const auto harness = harnesses().find(folder);
            QVERIFY2(harness != harnesses().end(),
                qPrintable(QStringLiteral("no harness for folder '%1'").arg(folder)));
            const QDir dir(root.filePath(folder));
            for (const QString& name : dir.entryList(QDir::Files)) {
                QFile file(dir.filePath(name));
                QVERIFY(file.open(QIODevice::ReadOnly));
                const QByteArray data = file.readAll();
                // Printed first: if the harness aborts, the log names the input.
                qInfo("%s/%s (%lld bytes)", qPrintable(folder), qPrintable(name),
                    static_cast<long long>(data.size()));
                harness->second(reinterpret_cast<const std::uint8_t*>(data.constData()),
                    static_cast<std::size_t>(data.size()));
                ++inputs;
            }
        }
        qInfo("%d regression inputs passed", inputs);
        QVERIFY(inputs > 0);
    }
};

QTEST_GUILESS_MAIN(TestFuzzRegressions)
#include "test_fuzz_regressions.moc"
