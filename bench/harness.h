#pragma once
// The small measuring harness of bench/: repeated wall-clock timings summarised by their
// median (the machines here are shared and noisy, so a single run means little), the
// rows of the one table `bench/run` prints, and child processes for the peers.
#include <QJsonArray>
#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <chrono>
#include <functional>
#include <vector>

namespace paynter::bench {

using Clock = std::chrono::steady_clock;

inline double secondsSince(Clock::time_point start)
{
    return std::chrono::duration<double>(Clock::now() - start).count();
}

// CPU time of the calling thread, in seconds. Other processes competing for the cores
// stretch wall-clock time but hardly this, so single-threaded rows report both.
double threadCpuSeconds();

// Wall-clock and thread CPU time from construction.
class Stopwatch {
public:
    Stopwatch()
        : m_wall(Clock::now())
        , m_cpu(threadCpuSeconds())
    {
    }
    double wall() const { return secondsSince(m_wall); }
    double cpu() const { return threadCpuSeconds() - m_cpu; }

private:
    Clock::time_point m_wall;
    double m_cpu;
};

struct Timing {
    std::vector<double> samples; // seconds, in the order measured
    double median = 0.0;
    double min = 0.0;
    double max = 0.0;
};

Timing summarise(std::vector<double> samples);
double median(std::vector<double> values);
QJsonObject toJson(const Timing& timing);

// Runs `once` (which returns the seconds it measured, so it can leave set-up out)
// `repeats` times.
Timing measure(int repeats, const std::function<double()>& once);

// Least-squares slope of log(y) against log(x): the growth exponent.
double logLogSlope(const std::vector<double>& x, const std::vector<double>& y);

// CPU time (user + system) this process has used so far, all threads, in seconds.
double processCpuSeconds();

// Peak resident set size of this process so far, in bytes (VmHWM).
long long peakRssBytes();

struct ProcessResult {
    bool started = false;
    int exitCode = -1;
    double seconds = 0.0; // wall time from spawn to exit
    QString output; // stdout
    QString errors; // stderr
};

// Runs a program (found on PATH if not a path) and waits; stdout and stderr are collected
// through temporary files so a chatty child never blocks on a full pipe.
ProcessResult runProcess(const QStringList& argv, const QStringList& extraEnvironment = {});

// One line of the printed table.
struct Row {
    QString id; // "1a", "3", ...
    QString what; // what was measured
    QString value; // medians
    QString ratio; // the ratio measured in the same run, or "-"
    QString goal; // the goal of issue 6, or "-"
    QString status; // "met", "MISSED", "n/a"
};

class Report {
public:
    void addRow(Row row) { m_rows.push_back(std::move(row)); }
    void set(const QString& key, const QJsonValue& value) { m_json.insert(key, value); }
    QString table() const;
    QJsonObject json() const;

private:
    std::vector<Row> m_rows;
    QJsonObject m_json;
};

QString formatSeconds(double seconds); // "12.3 ms", "1.52 s", "85 us"
QString formatRatio(double ratio); // "1.08x"
QString formatNumber(double value, int precision = 3);

} // namespace paynter::bench
