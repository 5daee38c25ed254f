// Rows 3 and 4: how the cost of model processing and of simulation grows with the size of
// the model, on chains of N mass-spring-damper modules.
#include "bench_context.h"
#include "chain_model.h"

#include "core/causality/causality.h"
#include "core/equations/system_builder.h"
#include "core/equations/tape.h"
#include "core/experiment/compiled_model.h"
#include "core/io/project_file.h"
#include "core/io/project_format.h"
#include "core/model/domain_check.h"
#include "core/model/validation.h"
#include "core/solve/simulation.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTextStream>

namespace paynter::bench {

namespace {

    std::vector<int> sizes(const BenchContext& context, int largest)
    {
        std::vector<int> n;
        for (int s = 10; s <= largest; s *= 10)
            n.push_back(s);
        if (context.quick)
            n.resize(std::min<std::size_t>(n.size(), 3));
        return n;
    }

    // Fewer repetitions where one takes long, so the whole run stays within minutes.
    int repeatsFor(const BenchContext& context, int modules)
    {
        return modules >= 100000 ? std::min(context.repeats, 2)
            : modules >= 10000   ? std::min(context.repeats, 5)
                                 : context.repeats;
    }

    QString status(bool met)
    {
        return met ? QStringLiteral("met") : QStringLiteral("MISSED");
    }

} // namespace

void benchModelScaling(BenchContext& context)
{
    Report& report = *context.report;
    std::vector<double> ns, totals, totalsCpu;
    QJsonArray entries;
    double at10k = std::nan(""), at10kCpu = std::nan("");
    for (int n : sizes(context, 100000)) {
        const Project project = chainProject(n);
        const QString path = QDir(context.workDir).filePath(QStringLiteral("chain-%1.bgproj").arg(n));
        const QByteArray bytes = io::writeProject(project);
        {
            QFile file(path);
            if (file.open(QIODevice::WriteOnly))
                file.write(bytes);
        }
        const bool tooLarge = bytes.size() > io::kMaxProjectFileSize;
        // The goal's measure, load + CompiledModel::build, is repeated; the phases that
        // show where the time goes are timed on their own (once at the largest size).
        std::vector<double> load, build, total, loadCpu, buildCpu, totalCpu;
        QString error;
        for (int r = 0; r < repeatsFor(context, n) && error.isEmpty(); ++r) {
            const Stopwatch loading;
            // The file reader refuses files over 64 MiB; those are timed from the bytes.
            auto loaded = tooLarge ? io::readProject(bytes, path) : io::loadProjectFile(path);
            load.push_back(loading.wall());
            loadCpu.push_back(loading.cpu());
            if (!loaded || !(loaded.value() == project)) {
                error = loaded ? QStringLiteral("the loaded project differs") : loaded.errorText();
                break;
            }
            const Stopwatch building;
            auto whole = CompiledModel::build(loaded.value());
            build.push_back(building.wall());
            buildCpu.push_back(building.cpu());
            if (!whole) {
                error = whole.errorText();
                break;
            }
            total.push_back(load.back() + build.back());
            totalCpu.push_back(loadCpu.back() + buildCpu.back());
        }
        std::vector<double> validate, causal, equations, tape, dimensions;
        const int phaseRepeats = n >= 100000 ? 1 : repeatsFor(context, n);
        for (int r = 0; r < phaseRepeats && error.isEmpty(); ++r) {
            Stopwatch watch;
            const Diagnostics structure = validateStructure(project.graph);
            validate.push_back(watch.cpu());
            watch = Stopwatch();
            auto assignment = causality::assign(project.graph);
            causal.push_back(watch.cpu());
            if (structure.hasErrors() || !assignment) {
                error = structure.hasErrors() ? structure.toString() : assignment.errorText();
                break;
            }
            watch = Stopwatch();
            auto system = equations::buildSystem(project, assignment.value());
            equations.push_back(watch.cpu());
            if (!system) {
                error = system.errorText();
                break;
            }
            watch = Stopwatch();
            auto compiled = equations::Tape::compile(system.value());
            tape.push_back(watch.cpu());
            watch = Stopwatch();
            [[maybe_unused]] const ModelDimensions checked = checkDimensions(project, system->parameters);
            dimensions.push_back(watch.cpu());
        }
        if (!error.isEmpty()) {
            report.addRow({ QStringLiteral("3"), QStringLiteral("model processing, N = %1").arg(n),
                error.left(200), {}, {}, QStringLiteral("error") });
            continue;
        }
        const Timing tTotal = summarise(total), tBuild = summarise(build), tLoad = summarise(load);
        const Timing tTotalCpu = summarise(totalCpu), tBuildCpu = summarise(buildCpu),
                     tLoadCpu = summarise(loadCpu);
        ns.push_back(n);
        totals.push_back(tTotal.median);
        totalsCpu.push_back(tTotalCpu.median);
        if (n == 10000) {
            at10k = tTotal.median;
            at10kCpu = tTotalCpu.median;
        }
        report.addRow({ QStringLiteral("3"),
            QStringLiteral("  N = %1 modules (%2 elements, %3 states, file %4 MB%5)")
                .arg(n)
                .arg(project.graph.elements.size())
                .arg(2 * n)
                .arg(bytes.size() / 1e6, 0, 'f', 2)
                .arg(tooLarge ? QStringLiteral(", over the 64 MiB file limit: read from memory") : QString()),
            QStringLiteral("wall %1 (CPU %2 = load %3 + build %4; build's phases in CPU: check %5, causality "
                           "%6, equations %7, tape %8, units %9)")
                .arg(formatSeconds(tTotal.median), formatSeconds(tTotalCpu.median),
                    formatSeconds(tLoadCpu.median), formatSeconds(tBuildCpu.median),
                    formatSeconds(median(validate)), formatSeconds(median(causal)),
                    formatSeconds(median(equations)), formatSeconds(median(tape)),
                    formatSeconds(median(dimensions))),
            QStringLiteral("CPU %1 per module").arg(formatSeconds(tTotalCpu.median / n)), QStringLiteral("-"),
            QStringLiteral("n/a") });
        entries.append(QJsonObject { { QStringLiteral("modules"), n },
            { QStringLiteral("elements"), static_cast<int>(project.graph.elements.size()) },
            { QStringLiteral("fileBytes"), static_cast<double>(bytes.size()) },
            { QStringLiteral("loadFromMemory"), tooLarge }, { QStringLiteral("total"), toJson(tTotal) },
            { QStringLiteral("load"), toJson(tLoad) }, { QStringLiteral("build"), toJson(tBuild) },
            { QStringLiteral("totalCpu"), toJson(tTotalCpu) },
            { QStringLiteral("loadCpu"), toJson(tLoadCpu) },
            { QStringLiteral("buildCpu"), toJson(tBuildCpu) },
            { QStringLiteral("validateCpu"), toJson(summarise(validate)) },
            { QStringLiteral("causalityCpu"), toJson(summarise(causal)) },
            { QStringLiteral("equationsCpu"), toJson(summarise(equations)) },
            { QStringLiteral("tapeCpu"), toJson(summarise(tape)) },
            { QStringLiteral("dimensionsCpu"), toJson(summarise(dimensions)) } });
    }
    const double exponent = logLogSlope(ns, totals);
    const double exponentCpu = logLogSlope(ns, totalsCpu);
    std::vector<double> nsLarge, cpuLarge;
    for (std::size_t i = 0; i < ns.size(); ++i)
        if (ns[i] >= 1000) {
            nsLarge.push_back(ns[i]);
            cpuLarge.push_back(totalsCpu[i]);
        }
    const double exponentLarge = logLogSlope(nsLarge, cpuLarge);
    report.addRow({ QStringLiteral("3a"),
        QStringLiteral("model processing (load + check + causality + equations + tape + units): fitted "
                       "exponent, N = 10 .. %1")
            .arg(ns.empty() ? 0 : ns.back()),
        QStringLiteral("wall %1, CPU %2 (CPU, N >= 1,000: %3)")
            .arg(formatNumber(exponent, 3), formatNumber(exponentCpu, 3), formatNumber(exponentLarge, 3)),
        formatNumber(exponent, 3), QStringLiteral("<= 1.1"), status(exponent <= 1.1) });
    report.addRow({ QStringLiteral("3b"),
        QStringLiteral("model processing at N = 10,000 (50,002 elements, 20,000 states)"),
        QStringLiteral("wall %1, CPU %2").arg(formatSeconds(at10k), formatSeconds(at10kCpu)),
        QStringLiteral("-"), QStringLiteral("< 100 ms"),
        std::isfinite(at10k) ? status(at10k < 0.1) : QStringLiteral("not run") });
    report.set(QStringLiteral("modelScaling"),
        QJsonObject { { QStringLiteral("sizes"), entries }, { QStringLiteral("exponent"), exponent },
            { QStringLiteral("exponentCpu"), exponentCpu },
            { QStringLiteral("exponentCpuLarge"), exponentLarge }, { QStringLiteral("at10000_s"), at10k },
            { QStringLiteral("at10000_cpu_s"), at10kCpu } });
}

int simulateChainChild(int modules, int repeats)
{
    QTextStream out(stdout);
    const Project project = chainProject(modules);
    const auto start = Clock::now();
    auto compiled = CompiledModel::build(project);
    const double compileSeconds = secondsSince(start);
    if (!compiled) {
        out << QJsonDocument(QJsonObject { { QStringLiteral("error"), compiled.errorText() } })
                   .toJson(QJsonDocument::Compact);
        return 1;
    }
    const long long rssAfterBuild = peakRssBytes();
    const Experiment& e = project.experiments.front();
    solve::SimulationRequest request;
    request.start = e.start;
    request.stop = e.stop;
    request.outputInterval = e.outputInterval;
    request.settings = e.solver;
    request.record = { compiled->resolveQuantity(project.outputs.back().quantity) };
    std::vector<double> samples, cpu;
    solve::SimulationResult last;
    for (int r = 0; r < repeats; ++r) {
        const Stopwatch watch;
        auto simulated = solve::simulate(compiled->system, compiled->tape, request);
        samples.push_back(watch.wall());
        cpu.push_back(watch.cpu());
        if (!simulated) {
            out << QJsonDocument(QJsonObject { { QStringLiteral("error"), simulated.errorText() } })
                       .toJson(QJsonDocument::Compact);
            return 1;
        }
        last = std::move(simulated.value());
    }
    out << QJsonDocument(
        QJsonObject {
            { QStringLiteral("modules"), modules },
            { QStringLiteral("states"), compiled->tape.stateCount() },
            { QStringLiteral("compile_s"), compileSeconds },
            { QStringLiteral("simulate"), toJson(summarise(samples)) },
            { QStringLiteral("simulateCpu"), toJson(summarise(cpu)) },
            { QStringLiteral("linearSolver"), last.statistics.linearSolver },
            { QStringLiteral("method"), last.statistics.method },
            { QStringLiteral("steps"), static_cast<double>(last.statistics.steps) },
            { QStringLiteral("rhsEvaluations"), static_cast<double>(last.statistics.rhsEvaluations) },
            { QStringLiteral("jacobianEvaluations"),
                static_cast<double>(last.statistics.jacobianEvaluations) },
            { QStringLiteral("finalValue"), last.columns.front().back() },
            { QStringLiteral("rssAfterBuildBytes"), static_cast<double>(rssAfterBuild) },
            { QStringLiteral("peakRssBytes"), static_cast<double>(peakRssBytes()) },
        })
               .toJson(QJsonDocument::Compact);
    return 0;
}

void benchSimulationScaling(BenchContext& context)
{
    Report& report = *context.report;
    std::vector<double> ns, times, cpuTimes;
    QJsonArray entries;
    for (int n : sizes(context, 100000)) {
        const auto child = runProcess({ context.selfPath, QStringLiteral("--child-simulate"),
            QString::number(n), QStringLiteral("--repeats"), QString::number(repeatsFor(context, n)) });
        const QJsonObject r = QJsonDocument::fromJson(child.output.toUtf8()).object();
        if (child.exitCode != 0 || r.contains(QStringLiteral("error")) || r.isEmpty()) {
            report.addRow({ QStringLiteral("4"), QStringLiteral("simulation, N = %1").arg(n),
                (r.value(QStringLiteral("error")).toString() + child.errors).trimmed().left(200), {}, {},
                QStringLiteral("error") });
            continue;
        }
        const double seconds
            = r.value(QStringLiteral("simulate")).toObject().value(QStringLiteral("median_s")).toDouble();
        const double cpu
            = r.value(QStringLiteral("simulateCpu")).toObject().value(QStringLiteral("median_s")).toDouble();
        const int states = r.value(QStringLiteral("states")).toInt();
        if (n <= 10000) {
            ns.push_back(n);
            times.push_back(seconds);
            cpuTimes.push_back(cpu);
        }
        report.addRow({ QStringLiteral("4"),
            QStringLiteral("  N = %1 (%2 states), 1 s simulated, %3, linear solver %4, %5 steps")
                .arg(n)
                .arg(states)
                .arg(r.value(QStringLiteral("method")).toString(),
                    r.value(QStringLiteral("linearSolver")).toString())
                .arg(r.value(QStringLiteral("steps")).toDouble()),
            QStringLiteral("wall %1 per simulated s (CPU %2), CPU %3 per state, peak RSS %4 MB")
                .arg(formatSeconds(seconds), formatSeconds(cpu), formatSeconds(cpu / states))
                .arg(r.value(QStringLiteral("peakRssBytes")).toDouble() / 1e6, 0, 'f', 1),
            QStringLiteral("-"), QStringLiteral("-"), QStringLiteral("n/a") });
        entries.append(r);
    }
    const double exponent = logLogSlope(ns, times);
    const double exponentCpu = logLogSlope(ns, cpuTimes);
    report.addRow({ QStringLiteral("4a"),
        QStringLiteral("simulation time per simulated second: fitted exponent, N = 10 .. %1")
            .arg(ns.empty() ? 0 : static_cast<int>(ns.back())),
        QStringLiteral("wall %1, CPU %2").arg(formatNumber(exponent, 3), formatNumber(exponentCpu, 3)),
        formatNumber(exponent, 3), QStringLiteral("<= 1.2"), status(exponent <= 1.2) });
    report.set(QStringLiteral("simulationScaling"),
        QJsonObject { { QStringLiteral("sizes"), entries }, { QStringLiteral("exponent"), exponent },
            { QStringLiteral("exponentCpu"), exponentCpu } });
}

} // namespace paynter::bench
