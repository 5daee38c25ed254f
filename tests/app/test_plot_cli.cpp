// `paynter-cli run --experiment bode --plot png` end to end: exit code, CSV, JSON, the
// modes table and a PNG of the expected size; a bad format is a usage error. Every kind's
// plot as PNG and SVG of its size; `merge --plot` draws the same plot as the whole run.
#include "support/plot_studies.h"
#include "support/testsupport.h"

#include <QDir>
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

// The studies' project and measured data in `directory`; returns the project file.
QString writeStudies(const QString& directory)
{
    const QString path = QDir(directory).filePath(QStringLiteral("studies.bgproj"));
    QFile file(path);
    const QByteArray json = test::springProjectJson(test::plotStudiesJson());
    if (!file.open(QIODevice::WriteOnly) || file.write(json) != json.size())
        qFatal("cannot write %s", qPrintable(path));
    file.close();
    test::writeMeasuredData(test::plotStudiesProject(), directory);
    return path;
}

QSize pngSize(const QByteArray& png)
{
    if (!png.startsWith("\x89PNG\r\n\x1a\n") || png.size() < 24)
        return {};
    return QSize(static_cast<int>(bigEndian(png, 16)), static_cast<int>(bigEndian(png, 20)));
}

} // namespace

class TestPlotCli : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void bodeWithPlot()
    {
        QTemporaryDir dir;
        QString errors;
        const int code
            = runCli({ QStringLiteral("run"),
                         test::sourcePath(QStringLiteral("projects/examples/mass-spring-damper.bgproj")),
                         QStringLiteral("--experiment"), QStringLiteral("bode"), QStringLiteral("--out"),
                         dir.path(), QStringLiteral("--plot"), QStringLiteral("png") },
                &errors);
        QVERIFY2(code == 0, qPrintable(errors));
        const QByteArray csv = contents(dir.filePath(QStringLiteral("bode.csv")));
        QVERIFY(csv.startsWith(
            "frequency [Hz],displacement |H| [mm/N],displacement dB [dB],displacement phase [deg]"));
        QCOMPARE(csv.count('\n'), 301); // header and 300 frequencies
        const QJsonObject json
            = QJsonDocument::fromJson(contents(dir.filePath(QStringLiteral("bode.json")))).object();
        const QJsonObject fn = json.value(QStringLiteral("metrics"))
                                   .toObject()
                                   .value(QStringLiteral("natural_frequency"))
                                   .toObject();
        QVERIFY(std::abs(fn.value(QStringLiteral("value")).toDouble() - 10 / (2 * std::numbers::pi)) < 1e-12);
        QCOMPARE(fn.value(QStringLiteral("unit")).toString(), QStringLiteral("Hz"));
        QVERIFY(contents(dir.filePath(QStringLiteral("bode_modes.csv")))
                    .startsWith("real part [1/s],imaginary part [rad/s]"));
        const QByteArray png = contents(dir.filePath(QStringLiteral("bode.png")));
        QVERIFY(png.startsWith("\x89PNG\r\n\x1a\n"));
        QCOMPARE(bigEndian(png, 16), quint32(900)); // IHDR width and height: two panels
        QCOMPARE(bigEndian(png, 20), quint32(640));
        QVERIFY2(png.size() > 20000, qPrintable(QString::number(png.size())));
    }

    void everyKindAsPngAndSvg()
    {
        QTemporaryDir dir;
        const QString project = writeStudies(dir.path());
        // 900 wide (420 per column beyond two), 120 + 260 per row of panels high.
        const QMap<QString, QSize> sizes { { QStringLiteral("static"), { 900, 380 } },
            { QStringLiteral("sweep_k"), { 900, 380 } }, { QStringLiteral("sweep_kF"), { 900, 380 } },
            { QStringLiteral("tolerance"), { 900, 640 } }, { QStringLiteral("push_y"), { 900, 380 } },
            { QStringLiteral("push_z"), { 900, 380 } }, { QStringLiteral("reach"), { 1260, 380 } },
            { QStringLiteral("reach_xy"), { 900, 380 } }, { QStringLiteral("tornado"), { 900, 380 } },
            { QStringLiteral("identify"), { 900, 640 } } };
        for (const QString& format : { QStringLiteral("png"), QStringLiteral("svg") }) {
            const QString out = dir.filePath(QStringLiteral("out-") + format);
            QString errors;
            const int code = runCli({ QStringLiteral("run"), project, QStringLiteral("--all"),
                                        QStringLiteral("--out"), out, QStringLiteral("--plot"), format },
                &errors);
            QVERIFY2(code == 0, qPrintable(errors));
            for (auto it = sizes.begin(); it != sizes.end(); ++it) {
                const QByteArray bytes = contents(QDir(out).filePath(it.key() + QLatin1Char('.') + format));
                QVERIFY2(bytes.size() > 10000, qPrintable(it.key()));
                if (format == QLatin1String("png"))
                    QCOMPARE(pngSize(bytes), it.value());
                else
                    QVERIFY2(bytes.contains(QStringLiteral("viewBox=\"0 0 %1 %2\"")
                                                .arg(it.value().width())
                                                .arg(it.value().height())
                                                .toUtf8()),
                        qPrintable(it.key()));
            }
        }
    }

    void mergeDrawsTheWholeRunsPlot()
    {
        QTemporaryDir dir;
        const QString project = writeStudies(dir.path());
        const QString experiment = QStringLiteral("tolerance");
        QString errors;
        QCOMPARE(runCli({ QStringLiteral("run"), project, QStringLiteral("--experiment"), experiment,
                     QStringLiteral("--out"), dir.filePath(QStringLiteral("whole")), QStringLiteral("--plot"),
                     QStringLiteral("png") }),
            0);
        for (const char* shard : { "1/2", "2/2" })
            QCOMPARE(runCli({ QStringLiteral("run"), project, QStringLiteral("--experiment"), experiment,
                         QStringLiteral("--shard"), QLatin1String(shard), QStringLiteral("--out"),
                         dir.filePath(QStringLiteral("shards")) }),
                0);
        const int code = runCli(
            { QStringLiteral("merge"), project, QStringLiteral("--experiment"), experiment,
                dir.filePath(QStringLiteral("shards")), QStringLiteral("--out"),
                dir.filePath(QStringLiteral("merged")), QStringLiteral("--plot"), QStringLiteral("png") },
            &errors);
        QVERIFY2(code == 0, qPrintable(errors));
        const QByteArray merged = contents(dir.filePath(QStringLiteral("merged/tolerance.png")));
        QCOMPARE(pngSize(merged), QSize(900, 640));
        // Drawn from the same data, so the same picture.
        QVERIFY(merged == contents(dir.filePath(QStringLiteral("whole/tolerance.png"))));
        QCOMPARE(
            runCli({ QStringLiteral("merge"), project, QStringLiteral("--experiment"), experiment,
                       dir.filePath(QStringLiteral("shards")), QStringLiteral("--out"),
                       dir.filePath(QStringLiteral("bad")), QStringLiteral("--plot"), QStringLiteral("gif") },
                &errors),
            2);
        QVERIFY(errors.contains(QStringLiteral("--plot must be png, svg or pdf")));
    }

    void badPlotFormatIsAUsageError()
    {
        QTemporaryDir dir;
        QString errors;
        QCOMPARE(runCli({ QStringLiteral("run"),
                            test::sourcePath(QStringLiteral("projects/examples/mass-spring-damper.bgproj")),
                            QStringLiteral("--experiment"), QStringLiteral("bode"), QStringLiteral("--out"),
                            dir.path(), QStringLiteral("--plot"), QStringLiteral("gif") },
                     &errors),
            2);
        QVERIFY(errors.contains(QStringLiteral("--plot must be png, svg or pdf")));
        QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("bode.csv"))));
    }
};

QTEST_GUILESS_MAIN(TestPlotCli)
#include "test_plot_cli.moc"
