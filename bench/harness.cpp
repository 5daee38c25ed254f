#include "harness.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTextStream>

#include <algorithm>
#include <cmath>
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

extern char** environ;

namespace paynter::bench {

double median(std::vector<double> values)
{
    if (values.empty())
        return std::nan("");
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

Timing summarise(std::vector<double> samples)
{
    Timing t;
    t.samples = std::move(samples);
    if (t.samples.empty())
        return t;
    t.median = median(t.samples);
    t.min = *std::min_element(t.samples.begin(), t.samples.end());
    t.max = *std::max_element(t.samples.begin(), t.samples.end());
    return t;
}

QJsonObject toJson(const Timing& timing)
{
    QJsonArray samples;
    for (double s : timing.samples)
        samples.append(s);
    return QJsonObject { { QStringLiteral("median_s"), timing.median },
        { QStringLiteral("min_s"), timing.min }, { QStringLiteral("max_s"), timing.max },
        { QStringLiteral("repeats"), static_cast<int>(timing.samples.size()) },
        { QStringLiteral("samples_s"), samples } };
}

Timing measure(int repeats, const std::function<double()>& once)
{
    std::vector<double> samples;
    for (int i = 0; i < repeats; ++i)
        samples.push_back(once());
    return summarise(std::move(samples));
}

double logLogSlope(const std::vector<double>& x, const std::vector<double>& y)
{
    const std::size_t n = std::min(x.size(), y.size());
    if (n < 2)
        return std::nan("");
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double lx = std::log(x[i]), ly = std::log(y[i]);
        sx += lx;
        sy += ly;
        sxx += lx * lx;
        sxy += lx * ly;
    }
    const double dn = static_cast<double>(n);
    return (dn * sxy - sx * sy) / (dn * sxx - sx * sx);
}

double threadCpuSeconds()
{
    timespec t {};
    if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t) != 0)
        return std::nan("");
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double processCpuSeconds()
{
    rusage usage {};
    if (getrusage(RUSAGE_SELF, &usage) != 0)
        return std::nan("");
    const auto seconds = [](const timeval& t) {
        return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
    };
    return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

long long peakRssBytes()
{
    QFile status(QStringLiteral("/proc/self/status"));
    if (!status.open(QIODevice::ReadOnly))
        return -1;
    for (const QByteArray& line : status.readAll().split('\n'))
        if (line.startsWith("VmHWM:")) {
            const QList<QByteArray> parts = line.simplified().split(' ');
            if (parts.size() >= 2)
                return parts[1].toLongLong() * 1024; // kB
        }
    return -1;
}

ProcessResult runProcess(const QStringList& argv, const QStringList& extraEnvironment)
{
    ProcessResult result;
    QTemporaryDir dir;
    if (!dir.isValid() || argv.isEmpty())
        return result;
    const QByteArray outPath = QFile::encodeName(dir.filePath(QStringLiteral("stdout")));
    const QByteArray errPath = QFile::encodeName(dir.filePath(QStringLiteral("stderr")));

    std::vector<QByteArray> argStorage;
    for (const QString& a : argv)
        argStorage.push_back(QFile::encodeName(a));
    std::vector<char*> args;
    for (auto& a : argStorage)
        args.push_back(a.data());
    args.push_back(nullptr);

    std::vector<QByteArray> envStorage;
    for (char** e = environ; *e; ++e)
        envStorage.emplace_back(*e);
    for (const QString& e : extraEnvironment)
        envStorage.push_back(e.toLocal8Bit());
    std::vector<char*> env;
    for (auto& e : envStorage)
        env.push_back(e.data());
    env.push_back(nullptr);

    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(
        &actions, STDOUT_FILENO, outPath.constData(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    posix_spawn_file_actions_addopen(
        &actions, STDERR_FILENO, errPath.constData(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    pid_t pid = 0;
    const auto start = Clock::now();
    const int spawned = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), env.data());
    posix_spawn_file_actions_destroy(&actions);
    if (spawned != 0)
        return result;
    result.started = true;
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) { }
    result.seconds = secondsSince(start);
    result.exitCode
        = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    QFile out(dir.filePath(QStringLiteral("stdout")));
    if (out.open(QIODevice::ReadOnly))
        result.output = QString::fromUtf8(out.readAll());
    QFile err(dir.filePath(QStringLiteral("stderr")));
    if (err.open(QIODevice::ReadOnly))
        result.errors = QString::fromUtf8(err.readAll());
    return result;
}

QString Report::table() const
{
    const QStringList headers { QStringLiteral("row"), QStringLiteral("measurement"),
        QStringLiteral("medians"), QStringLiteral("ratio (same run)"), QStringLiteral("goal"),
        QStringLiteral("status") };
    std::vector<QStringList> cells;
    for (const Row& r : m_rows)
        cells.push_back({ r.id, r.what, r.value, r.ratio, r.goal, r.status });
    std::vector<qsizetype> width(headers.size());
    for (int c = 0; c < headers.size(); ++c) {
        width[c] = headers[c].size();
        for (const auto& row : cells)
            width[c] = std::max(width[c], row[c].size());
    }
    QString out;
    const auto line = [&](const QStringList& fields) {
        QStringList padded;
        for (int c = 0; c < fields.size(); ++c)
            padded << fields[c].leftJustified(width[c]);
        out += QStringLiteral("| ") + padded.join(QStringLiteral(" | ")) + QStringLiteral(" |\n");
    };
    line(headers);
    QStringList rule;
    for (int c = 0; c < headers.size(); ++c)
        rule << QString(width[c], QLatin1Char('-'));
    out += QStringLiteral("|-") + rule.join(QStringLiteral("-|-")) + QStringLiteral("-|\n");
    for (const auto& row : cells)
        line(row);
    return out;
}

QJsonObject Report::json() const
{
    QJsonObject root = m_json;
    QJsonArray rows;
    for (const Row& r : m_rows)
        rows.append(QJsonObject { { QStringLiteral("row"), r.id }, { QStringLiteral("measurement"), r.what },
            { QStringLiteral("medians"), r.value }, { QStringLiteral("ratio"), r.ratio },
            { QStringLiteral("goal"), r.goal }, { QStringLiteral("status"), r.status } });
    root.insert(QStringLiteral("table"), rows);
    return root;
}

QString formatSeconds(double seconds)
{
    if (!std::isfinite(seconds))
        return QStringLiteral("-");
    const double a = std::abs(seconds);
    if (a < 1e-3)
        return QStringLiteral("%1 us").arg(seconds * 1e6, 0, 'f', a < 1e-5 ? 2 : 1);
    if (a < 1.0)
        return QStringLiteral("%1 ms").arg(seconds * 1e3, 0, 'f', a < 1e-2 ? 2 : 1);
    return QStringLiteral("%1 s").arg(seconds, 0, 'f', 2);
}

QString formatRatio(double ratio)
{
    if (!std::isfinite(ratio))
        return QStringLiteral("-");
    return QStringLiteral("%1x").arg(ratio, 0, 'f', ratio < 10 ? 2 : 1);
}

QString formatNumber(double value, int precision)
{
    if (!std::isfinite(value))
        return QStringLiteral("-");
    return QString::number(value, 'g', precision);
}

} // namespace paynter::bench
