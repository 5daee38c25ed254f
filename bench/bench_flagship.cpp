// Rows 1 and 2: the flagship transient against the hand-written limit and SciPy, with
// the accuracy of all three against the exact solution; the frequency response against
// scipy.signal.freqresp.
#include "bench_context.h"
#include "flagship_model.h"
#include "frequency_bench.h"
#include "handwritten_cvode.h"

#include "core/experiment/transient.h"
#include "core/io/project_file.h"
#include "core/io/result_files.h"
#include "core/kinds/run_experiment.h"
#include "core/units/unit.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>

namespace paynter::bench {

namespace {

    struct PipelineRun {
        double total = 0.0;
        double cpu = 0.0;
        std::vector<double> output; // SI
        solve::SolverStatistics statistics;
        QString error;
    };

    // load, check, causality, equations, tape, solve, metrics, CSV + JSON: what `run` does.
    PipelineRun runPipeline(const FlagshipModel& f, const QString& outDir)
    {
        PipelineRun run;
        const Stopwatch watch;
        auto project = io::loadProjectFile(f.path);
        if (!project) {
            run.error = project.errorText();
            return run;
        }
        const Experiment* experiment = project->experiment(f.experiment);
        auto result
            = runExperiment(project.value(), *experiment, {}, nullptr, QFileInfo(f.path).absolutePath());
        if (!result) {
            run.error = result.errorText();
            return run;
        }
        if (auto written = io::writeResultFiles(result.value(), outDir); !written) {
            run.error = written.errorText();
            return run;
        }
        run.total = watch.wall();
        run.cpu = watch.cpu();
        for (double v : result->columns.front().values)
            run.output.push_back(v * result->columns.front().scale);
        run.statistics = result->statistics;
        return run;
    }

    struct Breakdown {
        double load = 0.0, compile = 0.0, solve = 0.0, write = 0.0;
        double format = 0.0; // CSV and JSON text alone, without the files
        bool ok = false;
    };

    // The same pipeline in its pieces, each timed on its own.
    Breakdown runPieces(const FlagshipModel& f, const QString& outDir)
    {
        Breakdown b;
        auto start = Clock::now();
        auto project = io::loadProjectFile(f.path);
        b.load = secondsSince(start);
        if (!project)
            return b;
        const Experiment* experiment = project->experiment(f.experiment);
        start = Clock::now();
        auto compiled = CompiledModel::build(project.value(), experiment->parameters);
        b.compile = secondsSince(start);
        if (!compiled)
            return b;
        solve::SimulationRequest request;
        request.start = experiment->start;
        request.stop = experiment->stop;
        request.outputInterval = experiment->outputInterval;
        request.settings = experiment->solver;
        const OutputSpec* output = project->output(f.model.outputName);
        request.record = { compiled->resolveQuantity(output->quantity) };
        start = Clock::now();
        auto simulated = solve::simulate(compiled->system, compiled->tape, request);
        b.solve = secondsSince(start);
        if (!simulated)
            return b;
        ExperimentResult result;
        result.experiment = f.experiment;
        result.independent = simulated->times;
        OutputColumn column { output->name, output->unit, f.model.outputScale, simulated->columns.front() };
        for (double& v : column.values)
            v /= column.scale;
        result.columns.push_back(std::move(column));
        start = Clock::now();
        const QByteArray text = io::resultCsv(result) + io::resultJson(result);
        b.format = secondsSince(start);
        start = Clock::now();
        b.ok = static_cast<bool>(io::writeResultFiles(result, outDir)) && !text.isEmpty();
        b.write = secondsSince(start);
        return b;
    }

    bool writeExactCsv(const QString& path, const std::vector<double>& times, const std::vector<double>& y)
    {
        QByteArray bytes = "time [s],y [SI]\n";
        for (std::size_t i = 0; i < times.size(); ++i)
            bytes += QByteArray::number(times[i], 'g', 17) + ',' + QByteArray::number(y[i], 'g', 17) + '\n';
        QFile file(path);
        return file.open(QIODevice::WriteOnly) && file.write(bytes) == bytes.size();
    }

    QString status(bool met)
    {
        return met ? QStringLiteral("met") : QStringLiteral("MISSED");
    }

} // namespace

void benchFlagship(BenchContext& context)
{
    Report& report = *context.report;
    auto prepared = prepareFlagship(context);
    if (!prepared) {
        report.addRow({ QStringLiteral("1"), QStringLiteral("flagship transient"), prepared.errorText(), {},
            {}, QStringLiteral("error") });
        return;
    }
    const FlagshipModel& f = prepared.value();
    const StateSpace& ss = f.model;
    const QDir work(context.workDir);
    const QString modelJson = work.filePath(QStringLiteral("flagship-state-space.json"));
    {
        QFile file(modelJson);
        if (file.open(QIODevice::WriteOnly))
            file.write(QJsonDocument(stateSpaceJson(ss)).toJson());
    }
    const std::vector<double> times = outputTimes(ss.start, ss.stop, ss.outputInterval);
    const std::vector<double> exact = exactOutput(ss, times);
    const std::vector<double> augmented = exactOutputAugmented(ss, times);
    const double exactSelfCheck = maxRelativeError(augmented, exact);
    const QString exactCsv = work.filePath(QStringLiteral("flagship-exact.csv"));
    writeExactCsv(exactCsv, times, exact);

    // Row 1: the three C++ measurements interleaved, so that load from the other builds
    // on the machine hits them alike.
    const std::vector<HandwrittenVariant> variants { { false, false }, { true, false }, { false, true } };
    std::vector<double> pipeline, pipelineCpu, cli, load, compile, solveOnly, write, format;
    std::vector<std::vector<double>> handTimes(variants.size()), handCpu(variants.size());
    std::vector<HandwrittenRun> handRuns(variants.size());
    PipelineRun lastPipeline;
    QString cliError;
    for (int r = 0; r < context.repeats; ++r) {
        lastPipeline = runPipeline(f, work.filePath(QStringLiteral("flagship-inprocess")));
        pipeline.push_back(lastPipeline.total);
        pipelineCpu.push_back(lastPipeline.cpu);
        const Breakdown b = runPieces(f, work.filePath(QStringLiteral("flagship-pieces")));
        load.push_back(b.load);
        compile.push_back(b.compile);
        solveOnly.push_back(b.solve);
        write.push_back(b.write);
        format.push_back(b.format);
        const auto process
            = runProcess({ context.cliPath, QStringLiteral("run"), f.path, QStringLiteral("--experiment"),
                f.experiment, QStringLiteral("--out"), work.filePath(QStringLiteral("flagship-cli")) });
        if (process.exitCode != 0)
            cliError = process.errors.trimmed();
        cli.push_back(process.seconds);
        for (std::size_t v = 0; v < variants.size(); ++v) {
            handRuns[v] = solveHandwritten(ss, variants[v]);
            handTimes[v].push_back(handRuns[v].seconds);
            handCpu[v].push_back(handRuns[v].cpuSeconds);
        }
    }
    // The limit: the faster of the two summation orders with CVODE's own Jacobian, as
    // Paynter uses it.
    std::vector<Timing> tHands;
    for (const auto& samples : handTimes)
        tHands.push_back(summarise(samples));
    const std::size_t best = tHands[1].median < tHands[0].median ? 1 : 0;
    const HandwrittenRun& lastHand = handRuns[best];
    const Timing tPipeline = summarise(pipeline), tCli = summarise(cli), tHand = tHands[best];
    const Timing tPipelineCpu = summarise(pipelineCpu), tHandCpu = summarise(handCpu[best]);
    const Timing tLoad = summarise(load), tCompile = summarise(compile), tSolve = summarise(solveOnly),
                 tWrite = summarise(write);
    const Timing tFormat = summarise(format);
    const double outside = tLoad.median + tCompile.median + tWrite.median;
    const double share = outside / (outside + tSolve.median);
    const double errPaynter = maxRelativeError(lastPipeline.output, exact);
    const double errHand = maxRelativeError(lastHand.output, exact);

    // Row 2 in C++, then the SciPy peer for both rows in one Python process.
    const FrequencyBench frequency = benchFrequency(context, f);
    const QString scipyJson = work.filePath(QStringLiteral("scipy.json"));
    QFile::remove(scipyJson);
    const QString script = QDir(context.sourceDir).filePath(QStringLiteral("bench/scipy_peer.py"));
    const auto python = runProcess({ context.python, script, QStringLiteral("--model"), modelJson,
        QStringLiteral("--exact"), exactCsv, QStringLiteral("--frequency"), frequency.responseJson,
        QStringLiteral("--repeats"), QString::number(context.quick ? 1 : std::min(context.repeats, 5)),
        QStringLiteral("--out"), scipyJson });
    QJsonObject scipy;
    {
        QFile file(scipyJson);
        if (python.exitCode == 0 && file.open(QIODevice::ReadOnly))
            scipy = QJsonDocument::fromJson(file.readAll()).object();
    }

    const QString tolerances = QStringLiteral("%1, rtol %2, atol %3, %4 outputs")
                                   .arg(ss.method)
                                   .arg(ss.relTol, 0, 'g', 3)
                                   .arg(ss.absTol, 0, 'g', 3)
                                   .arg(times.size());
    const QString model = QStringLiteral("%1, %2 states").arg(f.label).arg(ss.a.rows());
    const double ratio = tPipeline.median / tHand.median;
    report.addRow({ QStringLiteral("1a"),
        QStringLiteral("%1 (%2): Paynter whole pipeline in-process vs hand-written CVODE")
            .arg(model, tolerances),
        QStringLiteral("%1 vs %2 (CPU %3 vs %4: %5)")
            .arg(formatSeconds(tPipeline.median), formatSeconds(tHand.median),
                formatSeconds(tPipelineCpu.median), formatSeconds(tHandCpu.median),
                formatRatio(tPipelineCpu.median / tHandCpu.median)),
        formatRatio(ratio), QStringLiteral("<= 1.2x"), status(ratio <= 1.2) });
    report.addRow(
        { QStringLiteral("1b"), QStringLiteral("  Paynter solve only (solve::simulate) vs hand-written"),
            QStringLiteral("%1 vs %2").arg(formatSeconds(tSolve.median), formatSeconds(tHand.median)),
            formatRatio(tSolve.median / tHand.median), QStringLiteral("-"), QStringLiteral("n/a") });
    const double perStep = (tSolve.median / static_cast<double>(lastPipeline.statistics.steps))
        / (tHand.median / static_cast<double>(lastHand.steps));
    report.addRow({ QStringLiteral("1b'"),
        QStringLiteral(
            "  solve time per CVODE step, Paynter vs hand-written (independent of how many steps each took)"),
        QStringLiteral("%1 vs %2 per step (%3 vs %4 steps)")
            .arg(formatSeconds(tSolve.median / static_cast<double>(lastPipeline.statistics.steps)),
                formatSeconds(tHand.median / static_cast<double>(lastHand.steps)))
            .arg(lastPipeline.statistics.steps)
            .arg(lastHand.steps),
        formatRatio(perStep), QStringLiteral("-"), QStringLiteral("n/a") });
    QJsonArray handJson;
    for (std::size_t v = 0; v < variants.size(); ++v) {
        const HandwrittenRun& h = handRuns[v];
        report.addRow({ QStringLiteral("1a.%1").arg(v + 1),
            QStringLiteral("  hand-written variant: %1%2")
                .arg(variants[v].name(), v == best ? QStringLiteral(" (the limit above)") : QString()),
            h.ok ? QStringLiteral("%1, %2 steps, %3 f-evals, error %4")
                       .arg(formatSeconds(tHands[v].median))
                       .arg(h.steps)
                       .arg(h.rhsEvaluations)
                       .arg(formatNumber(maxRelativeError(h.output, exact), 2))
                 : h.error,
            formatRatio(tPipeline.median / tHands[v].median), QStringLiteral("-"), QStringLiteral("n/a") });
        handJson.append(QJsonObject { { QStringLiteral("variant"), variants[v].name() },
            { QStringLiteral("time"), toJson(tHands[v]) },
            { QStringLiteral("steps"), static_cast<double>(h.steps) },
            { QStringLiteral("rhsEvaluations"), static_cast<double>(h.rhsEvaluations) },
            { QStringLiteral("errorTestFailures"), static_cast<double>(h.errorTestFailures) },
            { QStringLiteral("jacobianEvaluations"), static_cast<double>(h.jacobianEvaluations) },
            { QStringLiteral("error"), maxRelativeError(h.output, exact) } });
    }
    report.addRow({ QStringLiteral("1c"),
        QStringLiteral("  time outside the solver: load %1, check+causality+equations+tape %2, CSV+JSON "
                       "files %3 (of which text %4)")
            .arg(formatSeconds(tLoad.median), formatSeconds(tCompile.median), formatSeconds(tWrite.median),
                formatSeconds(tFormat.median)),
        QStringLiteral("%1 of %2").arg(formatSeconds(outside), formatSeconds(outside + tSolve.median)),
        QStringLiteral("%1 %").arg(100.0 * share, 0, 'f', 1), QStringLiteral("<= 10 %"),
        status(share <= 0.10) });
    const double cliRatio = tCli.median / tHand.median;
    report.addRow({ QStringLiteral("1d"),
        QStringLiteral("  paynter-cli run (a process: start, load, ..., CSV) vs hand-written"),
        cliError.isEmpty()
            ? QStringLiteral("%1 vs %2").arg(formatSeconds(tCli.median), formatSeconds(tHand.median))
            : cliError,
        formatRatio(cliRatio), QStringLiteral("<= 1.2x"), status(cliError.isEmpty() && cliRatio <= 1.2) });

    QJsonObject scipyTransient = scipy.value(QStringLiteral("transient")).toObject();
    double fastest = std::numeric_limits<double>::infinity();
    QString fastestName;
    int letter = 0;
    for (const QString& method :
        { QStringLiteral("LSODA"), QStringLiteral("BDF"), QStringLiteral("DOP853") }) {
        const QJsonObject m = scipyTransient.value(method).toObject();
        const double seconds = m.value(QStringLiteral("median_s")).toDouble(std::nan(""));
        const bool ok = m.value(QStringLiteral("success")).toBool();
        if (ok && seconds < fastest) {
            fastest = seconds;
            fastestName = method;
        }
        report.addRow({ QStringLiteral("1%1").arg(QChar(u'e' + letter++)),
            QStringLiteral("  SciPy solve_ivp %1 (same A, B, tolerances, output times; jac=%2; %3 runs)")
                .arg(method, m.value(QStringLiteral("jacobian")).toString(QStringLiteral("?")))
                .arg(m.value(QStringLiteral("repeats")).toInt()),
            m.isEmpty() ? QStringLiteral("not run: %1").arg(python.errors.trimmed().right(200))
                        : QStringLiteral("%1, %2 f-evals, error %3")
                              .arg(formatSeconds(seconds))
                              .arg(m.value(QStringLiteral("nfev")).toInt())
                              .arg(formatNumber(
                                  m.value(QStringLiteral("max_relative_error")).toDouble(std::nan("")), 2)),
            QStringLiteral("Paynter %1 faster").arg(formatRatio(seconds / tPipeline.median)),
            QStringLiteral("-"), ok ? QStringLiteral("n/a") : QStringLiteral("failed") });
    }
    const double sameTolerance = fastest / tPipeline.median;
    report.addRow({ QStringLiteral("1h"),
        QStringLiteral("  Paynter vs SciPy's fastest at the same tolerances (%1)").arg(fastestName),
        QStringLiteral("%1 vs %2").arg(formatSeconds(tPipeline.median), formatSeconds(fastest)),
        QStringLiteral("%1 faster").arg(formatRatio(sameTolerance)), QStringLiteral("-"),
        QStringLiteral("n/a") });
    // At equal accuracy: the fastest SciPy run (the three methods, and the fastest one at
    // 10, 100 and 1000 times looser tolerances) whose error is no larger than Paynter's.
    double equalSeconds = std::numeric_limits<double>::infinity();
    QString equalName;
    const auto consider = [&](const QJsonObject& m, const QString& name) {
        const double error = m.value(QStringLiteral("max_relative_error")).toDouble(std::nan(""));
        const double seconds = m.value(QStringLiteral("median_s")).toDouble(std::nan(""));
        if (m.value(QStringLiteral("success")).toBool() && error <= errPaynter && seconds < equalSeconds) {
            equalSeconds = seconds;
            equalName = QStringLiteral("%1, error %2").arg(name, formatNumber(error, 2));
        }
    };
    for (auto it = scipyTransient.begin(); it != scipyTransient.end(); ++it)
        consider(
            it.value().toObject(), QStringLiteral("%1 at rtol %2").arg(it.key()).arg(ss.relTol, 0, 'g', 2));
    for (const auto& v : scipy.value(QStringLiteral("fastest_loosened")).toArray()) {
        const QJsonObject m = v.toObject();
        consider(m,
            QStringLiteral("%1 at rtol %2")
                .arg(scipy.value(QStringLiteral("fastest")).toString())
                .arg(m.value(QStringLiteral("rtol")).toDouble(), 0, 'g', 2));
    }
    const double speedup = equalSeconds / tPipeline.median;
    report.addRow({ QStringLiteral("1h'"),
        QStringLiteral("  Paynter vs SciPy's fastest at equal or better accuracy than Paynter's %1 (%2)")
            .arg(formatNumber(errPaynter, 2),
                equalName.isEmpty() ? QStringLiteral("none as accurate") : equalName),
        QStringLiteral("%1 vs %2").arg(formatSeconds(tPipeline.median), formatSeconds(equalSeconds)),
        QStringLiteral("%1 faster").arg(formatRatio(speedup)), QStringLiteral(">= 14x"),
        status(std::isfinite(speedup) && speedup >= 14.0) });
    report.addRow({ QStringLiteral("1i"),
        QStringLiteral("  accuracy: max |y - exact| / max |exact| (exact: exp(A t) + steady state; check vs "
                       "augmented expm %1)")
            .arg(formatNumber(exactSelfCheck, 2)),
        QStringLiteral("Paynter %1, hand-written %2, LSODA %3, BDF %4, DOP853 %5")
            .arg(formatNumber(errPaynter, 2), formatNumber(errHand, 2),
                formatNumber(scipyTransient.value(QStringLiteral("LSODA"))
                                 .toObject()
                                 .value(QStringLiteral("max_relative_error"))
                                 .toDouble(std::nan("")),
                    2),
                formatNumber(scipyTransient.value(QStringLiteral("BDF"))
                                 .toObject()
                                 .value(QStringLiteral("max_relative_error"))
                                 .toDouble(std::nan("")),
                    2),
                formatNumber(scipyTransient.value(QStringLiteral("DOP853"))
                                 .toObject()
                                 .value(QStringLiteral("max_relative_error"))
                                 .toDouble(std::nan("")),
                    2)),
        QStringLiteral("-"), QStringLiteral("-"), QStringLiteral("n/a") });
    addFrequencyRows(context, frequency, scipy.value(QStringLiteral("frequency")).toObject());

    report.set(QStringLiteral("flagship"),
        QJsonObject {
            { QStringLiteral("model"), f.path },
            { QStringLiteral("experiment"), f.experiment },
            { QStringLiteral("standIn"), f.standIn },
            { QStringLiteral("standInReason"), f.note },
            { QStringLiteral("matrices"), f.matrixSource },
            { QStringLiteral("states"), static_cast<int>(ss.a.rows()) },
            { QStringLiteral("solver"), tolerances },
            { QStringLiteral("pipeline"), toJson(tPipeline) },
            { QStringLiteral("pipelineCpu"), toJson(tPipelineCpu) },
            { QStringLiteral("handwrittenCpu"), toJson(tHandCpu) },
            { QStringLiteral("cli"), toJson(tCli) },
            { QStringLiteral("handwritten"), toJson(tHand) },
            { QStringLiteral("handwrittenVariants"), handJson },
            { QStringLiteral("ratio_per_step"), perStep },
            { QStringLiteral("load"), toJson(tLoad) },
            { QStringLiteral("compile"), toJson(tCompile) },
            { QStringLiteral("solve"), toJson(tSolve) },
            { QStringLiteral("write"), toJson(tWrite) },
            { QStringLiteral("formatText"), toJson(tFormat) },
            { QStringLiteral("ratio_pipeline_vs_handwritten"), ratio },
            { QStringLiteral("ratio_cli_vs_handwritten"), cliRatio },
            { QStringLiteral("outside_solver_share"), share },
            { QStringLiteral("paynter_steps"), static_cast<double>(lastPipeline.statistics.steps) },
            { QStringLiteral("paynter_rhs_evaluations"),
                static_cast<double>(lastPipeline.statistics.rhsEvaluations) },
            { QStringLiteral("handwritten_steps"), static_cast<double>(lastHand.steps) },
            { QStringLiteral("handwritten_rhs_evaluations"), static_cast<double>(lastHand.rhsEvaluations) },
            { QStringLiteral("paynter_error_test_failures"),
                static_cast<double>(lastPipeline.statistics.errorTestFailures) },
            { QStringLiteral("paynter_convergence_failures"),
                static_cast<double>(lastPipeline.statistics.convergenceFailures) },
            { QStringLiteral("paynter_jacobian_evaluations"),
                static_cast<double>(lastPipeline.statistics.jacobianEvaluations) },
            { QStringLiteral("handwritten_error_test_failures"),
                static_cast<double>(lastHand.errorTestFailures) },
            { QStringLiteral("handwritten_convergence_failures"),
                static_cast<double>(lastHand.convergenceFailures) },
            { QStringLiteral("handwritten_jacobian_evaluations"),
                static_cast<double>(lastHand.jacobianEvaluations) },
            { QStringLiteral("paynter_linear_solver"), lastPipeline.statistics.linearSolver },
            { QStringLiteral("error_paynter"), errPaynter },
            { QStringLiteral("error_handwritten"), errHand },
            { QStringLiteral("exact_self_check"), exactSelfCheck },
            { QStringLiteral("scipy"), scipy },
            { QStringLiteral("speedup_vs_scipy_same_tolerances"), sameTolerance },
            { QStringLiteral("speedup_vs_scipy_equal_accuracy"), speedup },
            { QStringLiteral("scipy_equal_accuracy_run"), equalName },
        });
}

} // namespace paynter::bench
