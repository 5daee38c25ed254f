// paynter-bench: every benchmark of issue 6, one table, one JSON file. `bench/run` builds
// this in Release and runs it; see bench/README.md.
#include "bench_context.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QSysInfo>
#include <QTextStream>

#include <cstdio>
#include <thread>

namespace {

using namespace paynter::bench;

QString firstLine(const QString& path, const QString& prefix)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return {};
    for (const QByteArray& line : file.readAll().split('\n'))
        if (line.startsWith(prefix.toLatin1())) {
            const int colon = line.indexOf(':');
            return QString::fromUtf8(colon >= 0 ? line.mid(colon + 1) : line).trimmed();
        }
    return {};
}

QString fileText(const QString& path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? QString::fromUtf8(file.readAll()).trimmed() : QString();
}

QJsonObject machine()
{
    return QJsonObject {
        { QStringLiteral("date"), QDateTime::currentDateTimeUtc().toString(Qt::ISODate) },
        { QStringLiteral("cpu"), firstLine(QStringLiteral("/proc/cpuinfo"), QStringLiteral("model name")) },
        { QStringLiteral("logicalCpus"), static_cast<int>(std::thread::hardware_concurrency()) },
        { QStringLiteral("memory"), firstLine(QStringLiteral("/proc/meminfo"), QStringLiteral("MemTotal")) },
        { QStringLiteral("loadAverageAtStart"), fileText(QStringLiteral("/proc/loadavg")) },
        { QStringLiteral("os"), QSysInfo::prettyProductName() },
        { QStringLiteral("kernel"), QSysInfo::kernelVersion() },
        { QStringLiteral("compiler"), QStringLiteral(PAYNTER_COMPILER) },
        { QStringLiteral("buildType"), QStringLiteral(PAYNTER_BUILD_TYPE) },
        { QStringLiteral("qt"), QString::fromLatin1(qVersion()) },
    };
}

} // namespace

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("paynter-bench"));
    QCommandLineParser parser;
    parser.setApplicationDescription(
        QStringLiteral("Paynter's benchmarks (issue 6): prints one table, writes JSON."));
    parser.addHelpOption();
    const QCommandLineOption repeats(QStringLiteral("repeats"),
        QStringLiteral("timed repetitions per measurement (default 7)"), QStringLiteral("N"),
        QStringLiteral("7"));
    const QCommandLineOption quick(
        QStringLiteral("quick"), QStringLiteral("small sizes and few repetitions, to try the harness"));
    const QCommandLineOption rows(QStringLiteral("rows"),
        QStringLiteral("comma-separated rows to run (1,3,4,5,6,7,8; 1 includes 2); default all"),
        QStringLiteral("LIST"));
    const QCommandLineOption out(QStringLiteral("out"),
        QStringLiteral("results JSON (default bench/results.json)"), QStringLiteral("FILE"));
    const QCommandLineOption work(QStringLiteral("work"),
        QStringLiteral("scratch directory (default: bench-work next to this program)"),
        QStringLiteral("DIR"));
    const QCommandLineOption source(QStringLiteral("source"), QStringLiteral("repository root"),
        QStringLiteral("DIR"), QStringLiteral(PAYNTER_SOURCE_DIR));
    const QCommandLineOption cli(QStringLiteral("cli"), QStringLiteral("paynter-cli to time"),
        QStringLiteral("PATH"), QStringLiteral(PAYNTER_CLI_PATH));
    const QCommandLineOption python(QStringLiteral("python"), QStringLiteral("Python with SciPy"),
        QStringLiteral("PATH"), QStringLiteral("/usr/bin/python3"));
    const QCommandLineOption child(QStringLiteral("child-simulate"),
        QStringLiteral("internal: simulate a chain of N modules, print JSON"), QStringLiteral("N"));
    for (const auto& o : { repeats, quick, rows, out, work, source, cli, python, child })
        parser.addOption(o);
    parser.process(app);

    // Every thread count in this program is explicit; an inherited PAYNTER_THREADS would
    // silently change row 5.
    qunsetenv("PAYNTER_THREADS");

    const int repeatCount = std::max(1, parser.value(repeats).toInt());
    if (parser.isSet(child))
        return simulateChainChild(parser.value(child).toInt(), repeatCount);

    BenchContext context;
    Report report;
    context.report = &report;
    context.sourceDir = QDir(parser.value(source)).absolutePath();
    context.workDir = parser.isSet(work)
        ? parser.value(work)
        : QDir(QCoreApplication::applicationDirPath()).filePath(QStringLiteral("bench-work"));
    QDir().mkpath(context.workDir);
    context.selfPath = QCoreApplication::applicationFilePath();
    context.cliPath = parser.value(cli);
    context.python = parser.value(python);
    context.quick = parser.isSet(quick);
    context.repeats = context.quick ? std::min(repeatCount, 3) : repeatCount;
    const QStringList selected = parser.isSet(rows)
        ? parser.value(rows).split(QLatin1Char(','))
        : QStringList { QStringLiteral("1"), QStringLiteral("3"), QStringLiteral("4"), QStringLiteral("5"),
              QStringLiteral("6"), QStringLiteral("7"), QStringLiteral("8") };
    const QString outPath = parser.isSet(out)
        ? parser.value(out)
        : QDir(context.sourceDir).filePath(QStringLiteral("bench/results.json"));

    QTextStream console(stdout);
    const QJsonObject machineInfo = machine();
    console << "paynter-bench " << machineInfo.value(QStringLiteral("date")).toString() << " on "
            << machineInfo.value(QStringLiteral("cpu")).toString() << " x"
            << machineInfo.value(QStringLiteral("logicalCpus")).toInt() << ", load "
            << machineInfo.value(QStringLiteral("loadAverageAtStart")).toString() << "; " << context.repeats
            << " repeats per measurement, medians\n";
    console.flush();
    const auto start = Clock::now();
    const auto runRow = [&](const QString& id, void (*bench)(BenchContext&)) {
        if (!selected.contains(id))
            return;
        const auto rowStart = Clock::now();
        bench(context);
        std::fprintf(stderr, "row %s done in %.1f s\n", qPrintable(id), secondsSince(rowStart));
    };
    runRow(QStringLiteral("1"), benchFlagship);
    runRow(QStringLiteral("3"), benchModelScaling);
    runRow(QStringLiteral("4"), benchSimulationScaling);
    runRow(QStringLiteral("5"), benchParallelSweep);
    runRow(QStringLiteral("6"), benchEditing);
    runRow(QStringLiteral("7"), benchExactSolver);
    runRow(QStringLiteral("8"), benchArkode);

    QJsonObject info = machineInfo;
    info.insert(QStringLiteral("loadAverageAtEnd"), fileText(QStringLiteral("/proc/loadavg")));
    info.insert(QStringLiteral("repeats"), context.repeats);
    info.insert(QStringLiteral("quick"), context.quick);
    info.insert(QStringLiteral("seconds"), secondsSince(start));
    report.set(QStringLiteral("machine"), info);
    console << "\n" << report.table();
    console << "load average at the end: " << info.value(QStringLiteral("loadAverageAtEnd")).toString()
            << "\n";
    QFile file(outPath);
    if (!file.open(QIODevice::WriteOnly) || file.write(QJsonDocument(report.json()).toJson()) < 0) {
        console << "cannot write " << outPath << "\n";
        return 1;
    }
    console << "wrote " << outPath << "\n";
    return 0;
}
