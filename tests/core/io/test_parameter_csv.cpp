// Parameter tables as text: tolerances in the project file (round trip), CSV export and
// import with an error per bad row, and merging an import into a table.
#include "core/io/parameter_csv.h"
#include "core/io/project_format.h"
#include "support/testsupport.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>

using namespace paynter;
using params::Distribution;
using params::Parameter;

namespace {

Parameter entry(const char* name, const char* expression, const char* unit, const char* description,
    double tolerance = 0.0, bool relative = true, Distribution distribution = Distribution::Uniform)
{
    Parameter p;
    p.name = QString::fromUtf8(name);
    p.expression = QString::fromUtf8(expression);
    p.unit = QString::fromUtf8(unit);
    p.description = QString::fromUtf8(description);
    p.tolerance = tolerance;
    p.toleranceIsRelative = relative;
    p.distribution = distribution;
    return p;
}

std::vector<Parameter> sampleTable()
{
    return {
        entry("K_p", "60", "N/um", "PZT stiffness", 0.2, true, Distribution::Normal),
        entry("m_p", "0.0123", "kg", "PZT mass, \"effective\"", 0.5e-3, false),
        entry("b_p", "1.5e3", "N*s/m", "damping, from the data sheet,\nsecond line"),
        entry("k_lb", "1/(2/k_lh + 1/k_ll)", "N/m", "series springs", 0.05),
        entry("odd", "1", "", "", 0.0, false),
        entry("tiny", "3", "mm", "", 0.1 + 0.2, true),
    };
}

Project projectWith(std::vector<Parameter> parameters)
{
    Project project;
    project.name = QStringLiteral("tolerances");
    project.parameters = std::move(parameters);
    return project;
}

QString csvError(const QByteArray& csv)
{
    const auto result = io::parametersFromCsv(csv, QStringLiteral("t.csv"));
    return result ? QString() : result.errorText();
}

} // namespace

class TestParameterCsv : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void parsesToleranceNotations()
    {
        QString error;
        const auto percent = io::parseTolerance(QStringLiteral("20%"), &error);
        QVERIFY(percent && percent->relative);
        QCOMPARE(percent->tolerance, 0.2);
        const auto plusMinus = io::parseTolerance(QStringLiteral("\u00b1 5 %"), &error);
        QVERIFY(plusMinus && plusMinus->relative);
        QCOMPARE(plusMinus->tolerance, 0.05);
        const auto ascii = io::parseTolerance(QStringLiteral("+-0.5"), &error);
        QVERIFY(ascii && !ascii->relative);
        QCOMPARE(ascii->tolerance, 0.5);
        const auto none = io::parseTolerance(QString(), &error);
        QVERIFY(none && none->tolerance == 0.0);
        QVERIFY(!io::parseTolerance(QStringLiteral("-3%"), &error));
        QVERIFY(error.contains(QStringLiteral("'-3%'")));
        QVERIFY(!io::parseTolerance(QStringLiteral("lots"), &error));
    }

    void toleranceTextReadsBackExactly()
    {
        // Including fractions whose percentage has no short decimal form.
        for (double fraction : { 0.2, 0.05, 0.1 + 0.2, 1.0 / 3.0, 1e-9, 0.123456789 }) {
            Parameter p = entry("x", "1", "", "", fraction, true);
            const QString text = io::formatTolerance(p);
            QVERIFY(text.endsWith(QLatin1Char('%')));
            QString error;
            const auto back = io::parseTolerance(text, &error);
            QVERIFY2(back && back->tolerance == fraction, qPrintable(text));
        }
        QCOMPARE(io::formatTolerance(entry("x", "1", "", "", 0.2)), QStringLiteral("20%"));
        QCOMPARE(io::formatTolerance(entry("x", "1", "", "", 0.5, false)), QStringLiteral("0.5"));
        QCOMPARE(io::formatTolerance(entry("x", "1", "", "")), QString());
    }

    void projectFileRoundTripsTolerances()
    {
        const Project project = projectWith(sampleTable());
        const QByteArray bytes = io::writeProject(project);
        const auto read = io::readProject(bytes, QStringLiteral("t.bgproj"));
        QVERIFY2(read, qPrintable(read.errorText()));
        QVERIFY(read->parameters == project.parameters);
        QCOMPARE(io::writeProject(*read), bytes);

        const QJsonArray written
            = QJsonDocument::fromJson(bytes).object().value(QStringLiteral("parameters")).toArray();
        QCOMPARE(
            written.at(0).toObject().value(QStringLiteral("tolerance")).toString(), QStringLiteral("20%"));
        QCOMPARE(written.at(0).toObject().value(QStringLiteral("distribution")).toString(),
            QStringLiteral("normal"));
        QCOMPARE(written.at(1).toObject().value(QStringLiteral("tolerance")).toDouble(), 0.5e-3);
        // Defaults are not written, so files without tolerances keep their bytes.
        QVERIFY(!written.at(2).toObject().contains(QStringLiteral("tolerance")));
        QVERIFY(!written.at(2).toObject().contains(QStringLiteral("distribution")));
    }

    void projectReaderRefusesBadTolerances()
    {
        const auto read = [](const char* parameter) {
            const QByteArray json = QByteArray(R"({"formatVersion": 1, "parameters": [)") + parameter + "]}";
            const auto result = io::readProject(json, QStringLiteral("t.bgproj"));
            return result ? QString() : result.errorText();
        };
        QCOMPARE(read(R"({"name": "a", "expression": "1", "tolerance": "much"})"),
            QStringLiteral(
                "parameters[0].tolerance: tolerance 'much' is not a non-negative number or percentage "
                "(e.g. \"20%\" or \"0.5\")"));
        QCOMPARE(read(R"({"name": "a", "expression": "1", "tolerance": true})"),
            QStringLiteral(
                "parameters[0].tolerance: expected a tolerance such as \"20%\" or 0.5, found true"));
        QCOMPARE(read(R"({"name": "a", "expression": "1", "tolerance": "5%", "distribution": "gauss"})"),
            QStringLiteral(
                "parameters[0].distribution: unknown distribution 'gauss'; expected uniform or normal"));
        QCOMPARE(read(R"({"name": "a", "expression": "1", "tolerance": 0.5, "distribution": "Normal"})"),
            QString());
    }

    void csvRoundTrips()
    {
        const std::vector<Parameter> table = sampleTable();
        const QByteArray csv = io::parametersToCsv(table);
        QVERIFY(csv.startsWith("name,expression,unit,description,tolerance,distribution\n"));
        QVERIFY(csv.contains("K_p,60,N/um,PZT stiffness,20%,normal\n"));
        QVERIFY(csv.contains("\"PZT mass, \"\"effective\"\"\""));
        const auto back = io::parametersFromCsv(csv, QStringLiteral("t.csv"));
        QVERIFY2(back, qPrintable(back.errorText()));
        QVERIFY(*back == table);
        QCOMPARE(io::parametersToCsv(*back), csv);
    }

    void descriptionsKeepTheirWhiteSpace()
    {
        // The reader trims unquoted fields, so the writer quotes padded ones (fuzz_parameter_csv).
        std::vector<Parameter> table = sampleTable();
        table[0].description = QStringLiteral("a ");
        table[1].description = QStringLiteral(" leading");
        const QByteArray csv = io::parametersToCsv(table);
        QVERIFY2(csv.contains(",\"a \",") && csv.contains(",\" leading\","), csv.constData());
        const auto back = io::parametersFromCsv(csv, QStringLiteral("t.csv"));
        QVERIFY2(back, qPrintable(back.errorText()));
        QCOMPARE(back->at(0).description, QStringLiteral("a "));
        QCOMPARE(back->at(1).description, QStringLiteral(" leading"));
    }

    void csvImportAcceptsSpreadsheetForms()
    {
        // Columns in any order and case, CRLF line ends, a byte order mark, optional columns
        // left out, blank lines.
        const QByteArray csv
            = "\xef\xbb\xbfUnit,Name,Expression,Tolerance\r\nN/m,k,100,10%\r\n\r\nkg,m,2,\r\n";
        const auto read = io::parametersFromCsv(csv, QStringLiteral("t.csv"));
        QVERIFY2(read, qPrintable(read.errorText()));
        QCOMPARE(read->size(), std::size_t(2));
        QCOMPARE(read->at(0).name, QStringLiteral("k"));
        QCOMPARE(read->at(0).unit, QStringLiteral("N/m"));
        QCOMPARE(read->at(0).tolerance, 0.1);
        QCOMPARE(read->at(1).expression, QStringLiteral("2"));
        QCOMPARE(read->at(1).tolerance, 0.0);
    }

    void csvImportReportsEveryBadRow()
    {
        const QByteArray csv = "name,expression,unit,tolerance,distribution\n"
                               "k,100,N/m,10%,\n"
                               ",1,,,\n"
                               "k,2,,,\n"
                               "c,(1+,,,\n"
                               "d,1,N/xyz,,\n"
                               "e,1,,-2,\n"
                               "f,1,,,gauss\n"
                               "g,1\n";
        const QString errors = csvError(csv);
        const QStringList lines = errors.split(QLatin1Char('\n'));
        QCOMPARE(lines.size(), 7);
        QCOMPARE(lines[0], QStringLiteral("t.csv: row 3: name: empty"));
        QCOMPARE(lines[1], QStringLiteral("t.csv: row 4: name: 'k' is already defined in row 2"));
        QVERIFY2(
            lines[2].startsWith(QStringLiteral("t.csv: row 5: expression '(1+': ")), qPrintable(lines[2]));
        QCOMPARE(lines[3], QStringLiteral("t.csv: row 6: unit: unknown unit 'xyz' in 'N/xyz'"));
        QVERIFY2(lines[4].startsWith(QStringLiteral("t.csv: row 7: tolerance: tolerance '-2'")),
            qPrintable(lines[4]));
        QCOMPARE(lines[5], QStringLiteral("t.csv: row 8: distribution: 'gauss' is not uniform or normal"));
        QCOMPARE(lines[6], QStringLiteral("t.csv: row 9: has 2 fields; the header has 5"));
    }

    void csvImportChecksTheHeaderAndQuotes()
    {
        QCOMPARE(csvError(""),
            QStringLiteral("t.csv: empty; expected a header row with the columns name, expression, "
                           "unit, description, tolerance, distribution"));
        QCOMPARE(csvError("name,value\nk,1\n"),
            QStringLiteral(
                "t.csv: row 1: unknown column 'value'; expected name, expression, unit, description, "
                "tolerance, distribution\nt.csv: row 1: missing the column 'expression'"));
        QCOMPARE(
            csvError("name,expression\nk,\"1\n"), QStringLiteral("t.csv: row 2: unterminated quoted field"));
        QCOMPARE(csvError("name,expression\nk,1\"2\"\n"),
            QStringLiteral("t.csv: row 2: a quote inside an unquoted field; quote the whole field"));
    }

    void mergeReplacesByNameAndAppendsNewOnes()
    {
        const std::vector<Parameter> table { entry("a", "1", "", ""), entry("b", "2", "m", "") };
        const std::vector<Parameter> imported { entry("b", "3", "mm", "new"), entry("c", "4", "", "") };
        const auto merged = io::mergeParameters(table, imported);
        QCOMPARE(merged.size(), std::size_t(3));
        QCOMPARE(merged[0].expression, QStringLiteral("1"));
        QCOMPARE(merged[1].expression, QStringLiteral("3"));
        QCOMPARE(merged[1].unit, QStringLiteral("mm"));
        QCOMPARE(merged[2].name, QStringLiteral("c"));
    }
};

QTEST_GUILESS_MAIN(TestParameterCsv)
#include "test_parameter_csv.moc"
