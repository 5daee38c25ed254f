// Row 5: a 64-point parameter sweep of the flagship on 1 and on 2 threads: the speed-up
// and whether the two give the same bytes.
#include "bench_context.h"
#include "flagship_model.h"

#include "core/analysis/parallel_for.h"
#include "core/experiment/transient.h"
#include "core/io/metric_json.h"
#include "core/io/result_files.h"
#include "core/kinds/run_experiment.h"

#include <QJsonArray>
#include <QJsonDocument>

#include <thread>

namespace paynter::bench {

namespace {

    constexpr int kPoints = 64;

    // The swept parameter: the stand-in's load stiffness, else the first global parameter
    // given as a plain number; +-10 % around its nominal value.
    std::optional<std::pair<QString, double>> sweptParameter(const Project& project)
    {
        for (const auto& p : project.parameters)
            if (p.name == QLatin1String("k_loadx"))
                return std::make_pair(p.name, p.expression.toDouble());
        for (const auto& p : project.parameters) {
            bool ok = false;
            const double v = p.expression.toDouble(&ok);
            if (ok && v != 0.0)
                return std::make_pair(p.name, v);
        }
        return std::nullopt;
    }

    QByteArray resultBytes(const ExperimentResult& r)
    {
        return io::resultCsv(r) + QJsonDocument(r.details).toJson(QJsonDocument::Compact)
            + QJsonDocument(io::resultMetricsJson(r.metrics)).toJson(QJsonDocument::Compact);
    }

    QString status(bool met)
    {
        return met ? QStringLiteral("met") : QStringLiteral("MISSED");
    }

} // namespace

void benchParallelSweep(BenchContext& context)
{
    Report& report = *context.report;
    auto prepared = prepareFlagship(context);
    if (!prepared) {
        report.addRow({ QStringLiteral("5"), QStringLiteral("parallel sweep"), prepared.errorText(), {}, {},
            QStringLiteral("error") });
        return;
    }
    const FlagshipModel& f = prepared.value();
    const auto parameter = sweptParameter(f.project);
    if (!parameter) {
        report.addRow({ QStringLiteral("5"), QStringLiteral("parallel sweep"),
            QStringLiteral("no numeric parameter to sweep"), {}, {}, QStringLiteral("error") });
        return;
    }
    const int points = context.quick ? 8 : kPoints;
    Project project = f.project;
    Experiment sweep;
    sweep.name = QStringLiteral("bench-sweep");
    sweep.kind = QStringLiteral("parameter_sweep");
    sweep.analysis = QJsonObject {
        { QStringLiteral("experiment"), f.experiment },
        { QStringLiteral("parameters"),
            QJsonArray { QJsonObject { { QStringLiteral("name"), parameter->first },
                { QStringLiteral("from"), 0.9 * parameter->second },
                { QStringLiteral("to"), 1.1 * parameter->second }, { QStringLiteral("points"), points } } } }
    };
    project.experiments.push_back(sweep);
    const auto runWith = [&](int threads, QByteArray& bytes, QString& error) {
        Experiment e = project.experiments.back();
        e.analysis.insert(QStringLiteral("threads"), threads);
        const auto start = Clock::now();
        auto result = runExperiment(project, e);
        const double seconds = secondsSince(start);
        if (!result)
            error = result.errorText();
        else
            bytes = resultBytes(result.value());
        return seconds;
    };

    // The first run tells whether this build has the kind; without it, the same points run
    // as independent transient experiments on plain std::threads (labelled so).
    QByteArray probe;
    QString probeError;
    runWith(1, probe, probeError);
    const bool kind = probeError.isEmpty();
    QString label = QStringLiteral("`parameter_sweep` kind, threads = 1 vs 2");
    std::function<double(int, QByteArray&, QString&)> run = runWith;
    if (!kind) {
        label
            = QStringLiteral("%1 runExperiment calls on 1 vs 2 std::threads (no `parameter_sweep` kind: %2)")
                  .arg(points)
                  .arg(probeError.left(120));
        run = [&](int threads, QByteArray& bytes, QString& error) {
            const Experiment* child = f.project.experiment(f.experiment);
            std::vector<QByteArray> slots(static_cast<std::size_t>(points));
            std::vector<QString> errors(static_cast<std::size_t>(points));
            const auto start = Clock::now();
            analysis::parallelFor(points, threads, [&](int i) {
                const double value = parameter->second * (0.9 + 0.2 * i / (points - 1));
                auto r = runExperiment(
                    f.project, *child, { { parameter->first, QString::number(value, 'g', 17) } });
                if (r)
                    slots[static_cast<std::size_t>(i)] = resultBytes(r.value());
                else
                    errors[static_cast<std::size_t>(i)] = r.errorText();
            });
            const double seconds = secondsSince(start);
            for (std::size_t i = 0; i < slots.size(); ++i) {
                bytes += slots[i];
                if (!errors[i].isEmpty())
                    error = errors[i];
            }
            return seconds;
        };
    }
    std::vector<double> one, two, busyOne, busyTwo;
    QByteArray bytesOne, bytesTwo;
    QString error;
    bool identical = true;
    const int repeats = std::min(context.repeats, 5);
    // CPU time over wall time says whether two threads really ran at once: near 2 with
    // little speed-up means the cores were busy with something else (or the threads
    // contend for memory), near 1 means the work did not run in parallel.
    for (int r = 0; r < repeats && error.isEmpty(); ++r) {
        QByteArray a, b;
        double cpu = processCpuSeconds();
        one.push_back(run(1, a, error));
        busyOne.push_back((processCpuSeconds() - cpu) / one.back());
        cpu = processCpuSeconds();
        two.push_back(run(2, b, error));
        busyTwo.push_back((processCpuSeconds() - cpu) / two.back());
        identical = identical && a == b && !a.isEmpty();
        bytesOne = a;
        bytesTwo = b;
    }
    const Timing tOne = summarise(one), tTwo = summarise(two);
    const double speedup = tOne.median / tTwo.median;
    // Work done (CPU seconds) on 1 thread over work on 2: 1.0 means the threads add no
    // overhead, so on two idle cores the speed-up would be the ideal 2x.
    const double cpuOne = median(busyOne) * tOne.median, cpuTwo = median(busyTwo) * tTwo.median;
    const int cores = static_cast<int>(std::thread::hardware_concurrency());
    report.addRow({ QStringLiteral("5"),
        QStringLiteral("%1-point sweep of %2 over %3 +-10 %: %4 (%5 logical CPUs)")
            .arg(points)
            .arg(f.label, parameter->first, label)
            .arg(cores),
        error.isEmpty()
            ? QStringLiteral("%1 vs %2; results %3 (%4 bytes); CPUs busy %5 vs %6; CPU time %7 vs %8")
                  .arg(formatSeconds(tOne.median), formatSeconds(tTwo.median),
                      identical ? QStringLiteral("identical") : QStringLiteral("DIFFER"))
                  .arg(bytesOne.size())
                  .arg(median(busyOne), 0, 'f', 2)
                  .arg(median(busyTwo), 0, 'f', 2)
                  .arg(formatSeconds(cpuOne), formatSeconds(cpuTwo))
            : error.left(200),
        formatRatio(speedup), QStringLiteral(">= 1.8x, identical"),
        status(error.isEmpty() && identical && speedup >= 1.8) });
    report.set(QStringLiteral("parallelSweep"),
        QJsonObject { { QStringLiteral("label"), label }, { QStringLiteral("points"), points },
            { QStringLiteral("parameter"), parameter->first }, { QStringLiteral("threads1"), toJson(tOne) },
            { QStringLiteral("threads2"), toJson(tTwo) }, { QStringLiteral("speedup"), speedup },
            { QStringLiteral("identical"), identical }, { QStringLiteral("cpuPerWall1"), median(busyOne) },
            { QStringLiteral("cpuPerWall2"), median(busyTwo) }, { QStringLiteral("cpuSeconds1"), cpuOne },
            { QStringLiteral("cpuSeconds2"), cpuTwo },
            { QStringLiteral("bytes"), static_cast<double>(bytesOne.size()) },
            { QStringLiteral("logicalCpus"), cores }, { QStringLiteral("error"), error } });
}

} // namespace paynter::bench
