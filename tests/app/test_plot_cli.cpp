// `paynter-cli run --experiment bode --plot png` end to end: exit code, CSV, JSON, the
// modes table and a PNG of the expected size; a bad format is a usage error.
#include "support/testsupport.h"

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <numbers>

using namespace paynter;

namespace {

int runCli(const QStringList& arguments, QString* errors = nullptr)
{
    QProcess process;
    process.start(QStringLiteral(PAYNTER_CLI_PATH), arguments);
    if (!process.waitForFinished(120000))
        return -1;
    if (errors)
        *errors = QString::fromUtf8(process.readAllStandardError());
    return process.exitCode();
}

QByteArray contents(const QString& path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

quint32 bigEndian(const QByteArray& bytes, int offset)
{
    quint32 v = 0;
    for (int i = 0; i < 4; ++i)
        v = (v << 8) | static_cast<unsigned char>(bytes[offset + i]);
    return v;
}

} // namespace

class TestPlotCli : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void bodeWithPlot()
    {
        QTemporaryDir dir;
        QString errors;
        const int code = runCli({ QStringLiteral("run"), test::sourcePath(QStringLiteral("projects/examples/mass-spring-damper.bgproj")),
                                    QStringLiteral("--experiment"), QStringLiteral("bode"), QStringLiteral("--out"), dir.path(),
                                    QStringLiteral("--plot"), QStringLiteral("png") },
            &errors);
        QVERIFY2(code == 0, qPrintable(errors));
        const QByteArray csv = contents(dir.filePath(QStringLiteral("bode.csv")));
        QVERIFY(csv.startsWith("frequency [Hz],displacement |H| [mm/N],displacement dB [dB],displacement phase [deg]"));
        QCOMPARE(csv.count('\n'), 301); // header and 300 frequencies
        const QJsonObject json = QJsonDocument::fromJson(contents(dir.filePath(QStringLiteral("bode.json")))).object();
        const QJsonObject fn = json.value(QStringLiteral("metrics")).toObject().value(QStringLiteral("natural_frequency")).toObject();
        QVERIFY(std::abs(fn.value(QStringLiteral("value")).toDouble() - 10 / (2 * std::numbers::pi)) < 1e-12);
        QCOMPARE(fn.value(QStringLiteral("unit")).toString(), QStringLiteral("Hz"));
        QVERIFY(contents(dir.filePath(QStringLiteral("bode_modes.csv"))).startsWith("real part [1/s],imaginary part [rad/s]"));
        const QByteArray png = contents(dir.filePath(QStringLiteral("bode.png")));
        QVERIFY(png.startsWith("\x89PNG\r\n\x1a\n"));
        QCOMPARE(bigEndian(png, 16), quint32(900)); // IHDR width and height: two panels
        QCOMPARE(bigEndian(png, 20), quint32(640));
        QVERIFY2(png.size() > 20000, qPrintable(QString::number(png.size())));
    }

    void badPlotFormatIsAUsageError()
    {
        QTemporaryDir dir;
        QString errors;
        QCOMPARE(runCli({ QStringLiteral("run"), test::sourcePath(QStringLiteral("projects/examples/mass-spring-damper.bgproj")),
                             QStringLiteral("--experiment"), QStringLiteral("bode"), QStringLiteral("--out"), dir.path(),
                             QStringLiteral("--plot"), QStringLiteral("gif") },
                     &errors),
            2);
        QVERIFY(errors.contains(QStringLiteral("--plot must be png, svg or pdf")));
        QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("bode.csv"))));
    }
};

QTEST_GUILESS_MAIN(TestPlotCli)
#include "test_plot_cli.moc"
