// Row 7: the exact solver for linear models (core/solve/exact_linear) on the flagship's
// experiments, against CVODE BDF with the project's tolerances where CVODE takes seconds,
// and against the goals of issue 14.
#include "bench_context.h"
#include "state_space.h"

#include "core/analysis/parallel_children.h"
#include "core/experiment/compiled_model.h"
#include "core/experiment/repeated_transient.h"
#include "core/experiment/transient.h"
#include "core/io/project_file.h"
#include "core/kinds/run_experiment.h"
#include "core/solve/simulation.h"

#include <QDir>
#include <QFileInfo>

namespace paynter::bench {

namespace {

    struct Timed {
        Timing timing;
        ExperimentResult result;
        QString error;
    };

    Timed timeRun(const Project& project, const Experiment& experiment, const QString& folder, int repeats)
    {
        Timed t;
        t.timing = measure(repeats, [&] {
            const Stopwatch watch;
            auto r = runExperiment(project, experiment, {}, nullptr, folder);
            const double seconds = watch.wall();
            if (r)
                t.result = std::move(r.value());
            else
                t.error = r.errorText();
            return seconds;
        });
        return t;
    }

    std::vector<double> firstOutput(const ExperimentResult& r)
    {
        std::vector<double> y;
        if (r.columns.empty())
            return y;
        for (double v : r.columns.front().values)
            y.push_back(v * r.columns.front().scale);
        return y;
    }

    QString status(bool met)
    {
        return met ? QStringLiteral("met") : QStringLiteral("MISSED");
    }

    Experiment forced(Experiment e, SolverMethod method)
    {
        e.solver.method = method;
        return e;
    }

    // The project with every experiment's solver forced to `method`: a study's children
    // take their own solver settings, not the study's.
    Project allForced(Project p, SolverMethod method)
    {
        for (auto& e : p.experiments)
            e.solver.method = method;
        return p;
    }

} // namespace

void benchExactSolver(BenchContext& context)
{
    Report& report = *context.report;
    const QString path = QDir(context.sourceDir).filePath(QStringLiteral("projects/piezo-platform.bgproj"));
    const QString folder = QFileInfo(path).absolutePath();
    auto loaded = io::loadProjectFile(path);
    if (!loaded) {
        report.addRow({ QStringLiteral("7"), QStringLiteral("exact solver"), loaded.errorText(), {}, {},
            QStringLiteral("error") });
        return;
    }
    const Project& project = loaded.value();
    const auto experiment
        = [&](const char* name) -> const Experiment* { return project.experiment(QLatin1String(name)); };
    const Experiment* travel = experiment("travel-x");
    if (!travel) {
        report.addRow({ QStringLiteral("7"), QStringLiteral("exact solver"),
            QStringLiteral("no experiment travel-x"), {}, {}, QStringLiteral("error") });
        return;
    }

    // 7a: travel-x, exact vs CVODE BDF at the project's tolerances, interleaved; both
    // against the long-double solution of row 1.
    std::vector<double> exactSamples, cvodeSamples;
    ExperimentResult exactRun, cvodeRun;
    const Experiment bdf = forced(*travel, SolverMethod::Bdf);
    for (int r = 0; r < context.repeats; ++r) {
        Timed e = timeRun(project, *travel, folder, 1);
        Timed c = timeRun(project, bdf, folder, 1);
        if (!e.error.isEmpty() || !c.error.isEmpty()) {
            report.addRow({ QStringLiteral("7a"), QStringLiteral("flagship travel-x exact"),
                e.error + c.error, {}, {}, QStringLiteral("error") });
            return;
        }
        exactSamples.push_back(e.timing.median);
        cvodeSamples.push_back(c.timing.median);
        exactRun = std::move(e.result);
        cvodeRun = std::move(c.result);
    }
    double exactError = std::nan(""), cvodeError = std::nan("");
    if (auto ss = exportStateSpace(project, *travel)) {
        const std::vector<double> reference = exactOutput(ss.value(), exactRun.independent);
        exactError = maxRelativeError(firstOutput(exactRun), reference);
        cvodeError = maxRelativeError(firstOutput(cvodeRun), reference);
    }
    const Timing tExact = summarise(exactSamples), tCvode = summarise(cvodeSamples);
    const double speedUp = tCvode.median / tExact.median;
    report.addRow({ QStringLiteral("7a"),
        QStringLiteral("flagship travel-x: exact solver vs CVODE BDF (rtol %1), runExperiment in-process; "
                       "error vs the long-double solution")
            .arg(travel->solver.relTol, 0, 'g', 3),
        QStringLiteral("%1 (%2 steps, error %3) vs %4 (%5 steps, error %6)")
            .arg(formatSeconds(tExact.median))
            .arg(exactRun.statistics.steps)
            .arg(exactError, 0, 'g', 2)
            .arg(formatSeconds(tCvode.median))
            .arg(cvodeRun.statistics.steps)
            .arg(cvodeError, 0, 'g', 2),
        formatRatio(speedUp), QStringLiteral(">= 20x at error <= 1e-10"),
        status(speedUp >= 20 && exactError <= 1e-10) });
    // 7a': the solvers alone (solve::simulate on one compiled model), which is what the
    // goal compares; 7a includes flattening the four library components and compiling.
    Timing solveExact, solveCvode;
    auto model = CompiledModel::build(project, travel->parameters, travel->model, folder);
    const OutputSpec* output = project.output(travel->outputs.value(0, QStringLiteral("x")));
    if (model && output && model->resolveQuantity(output->quantity) >= 0) {
        solve::SimulationRequest request;
        request.start = travel->start;
        request.stop = travel->stop;
        request.outputInterval = travel->outputInterval;
        request.record = { model->resolveQuantity(output->quantity) };
        std::vector<double> exactSolve, cvodeSolve;
        for (int r = 0; r < context.repeats; ++r)
            for (SolverMethod method : { SolverMethod::Auto, SolverMethod::Bdf }) {
                request.settings = forced(*travel, method).solver;
                const Stopwatch watch;
                const auto simulated = solve::simulate(model->system, model->tape, request);
                (method == SolverMethod::Auto ? exactSolve : cvodeSolve)
                    .push_back(simulated ? watch.wall() : std::nan(""));
            }
        solveExact = summarise(exactSolve);
        solveCvode = summarise(cvodeSolve);
        const double solveSpeedUp = solveCvode.median / solveExact.median;
        report.addRow({ QStringLiteral("7a'"),
            QStringLiteral("  the solvers alone: solve::simulate on the compiled model, exact vs CVODE BDF"),
            QStringLiteral("%1 vs %2")
                .arg(formatSeconds(solveExact.median), formatSeconds(solveCvode.median)),
            formatRatio(solveSpeedUp), QStringLiteral(">= 20x at error <= 1e-10"),
            status(solveSpeedUp >= 20 && exactError <= 1e-10) });
    }
    QJsonObject json { { QStringLiteral("travelExact"), toJson(tExact) },
        { QStringLiteral("travelCvode"), toJson(tCvode) },
        { QStringLiteral("travelSolveExact"), toJson(solveExact) },
        { QStringLiteral("travelSolveCvode"), toJson(solveCvode) },
        { QStringLiteral("travelExactError"), exactError },
        { QStringLiteral("travelCvodeError"), cvodeError },
        { QStringLiteral("travelExactReason"), exactRun.statistics.reason } };

    // 7b-7e: the slow experiments of issue 14 with the exact solver; step-x also once with
    // CVODE for the agreement (load-z and sweep-x took 12.7 s and 54 s with it).
    struct Case {
        const char* id;
        const char* name;
        double goal; // seconds
        bool compareWithCvode;
    };
    const Case cases[] = { { "7b", "step-x", 0.020, true }, { "7c", "load-z", 0.2, false },
        { "7d", "sweep-x", 1.0, false }, { "7e", "tolerance-kp", 0.1, false } };
    for (const Case& c : cases) {
        const Experiment* e = experiment(c.name);
        if (!e) {
            report.addRow({ QLatin1String(c.id), QLatin1String(c.name), QStringLiteral("no such experiment"),
                {}, {}, QStringLiteral("error") });
            continue;
        }
        const Timed t = timeRun(project, *e, folder, context.quick ? 1 : std::min(context.repeats, 5));
        if (!t.error.isEmpty()) {
            report.addRow(
                { QLatin1String(c.id), QLatin1String(c.name), t.error, {}, {}, QStringLiteral("error") });
            continue;
        }
        QString agreement;
        if (c.compareWithCvode) {
            auto cvode = runExperiment(project, forced(*e, SolverMethod::Bdf), {}, nullptr, folder);
            if (cvode)
                agreement = QStringLiteral(", vs CVODE BDF rtol %1: %2")
                                .arg(e->solver.relTol, 0, 'g', 3)
                                .arg(maxRelativeError(firstOutput(t.result), firstOutput(cvode.value())), 0,
                                    'g', 2);
        }
        report.addRow({ QLatin1String(c.id),
            QStringLiteral("flagship %1 (%2), runExperiment in-process").arg(QLatin1String(c.name), e->kind),
            QStringLiteral("%1 (%2, %3 steps%4)")
                .arg(formatSeconds(t.timing.median), t.result.statistics.method)
                .arg(t.result.statistics.steps)
                .arg(agreement),
            QStringLiteral("-"), QStringLiteral("< %1").arg(formatSeconds(c.goal)),
            status(t.timing.median < c.goal) });
        json.insert(QLatin1String(c.name),
            QJsonObject { { QStringLiteral("timing"), toJson(t.timing) },
                { QStringLiteral("method"), t.result.statistics.method },
                { QStringLiteral("reason"), t.result.statistics.reason } });
    }
    // 7f: a slider's rerun, core part (the window adds the replot; test_parameter_sliders
    // logs the whole): travel-x on the compiled model with t_h changed (RepeatedTransient,
    // as LiveRerun does), and the load curve with t_h changed (its children compile once).
    if (const Experiment* load = experiment("load-z")) {
        const auto thickness = [](int r) {
            return QMap<QString, QString> { { QStringLiteral("t_h"), analysis::exactText(0.6 + 0.01 * r) } };
        };
        const auto repeated = RepeatedTransient::prepare(project, *travel, thickness(0), folder);
        std::vector<double> travelSamples, loadSamples;
        bool failed = !repeated;
        for (int r = 1; r <= context.repeats && !failed; ++r) {
            const Stopwatch watch;
            const auto run = repeated->run(thickness(r), nullptr);
            travelSamples.push_back(watch.wall());
            failed = !run || !run->ok();
            const Stopwatch loadWatch;
            failed = failed || !runExperiment(project, *load, thickness(r), nullptr, folder).ok();
            loadSamples.push_back(loadWatch.wall());
        }
        if (!failed) {
            const Timing t = summarise(travelSamples), l = summarise(loadSamples);
            report.addRow({ QStringLiteral("7f"),
                QStringLiteral("a slider's rerun without the replot: travel-x with t_h changed on the "
                               "compiled model; load-z with t_h changed"),
                QStringLiteral("%1; %2").arg(formatSeconds(t.median), formatSeconds(l.median)),
                QStringLiteral("-"), QStringLiteral("< 16 ms; < 50 ms (with the replot)"),
                status(t.median < 0.016 && l.median < 0.050) });
            json.insert(QStringLiteral("sliderTravel"), toJson(t));
            json.insert(QStringLiteral("sliderLoadCurve"), toJson(l));
        }
    }
    report.set(QStringLiteral("exactSolver"), json);
}

void benchArkode(BenchContext& context)
{
    Report& report = *context.report;
    const QString path = QDir(context.sourceDir).filePath(QStringLiteral("projects/piezo-platform.bgproj"));
    const QString folder = QFileInfo(path).absolutePath();
    auto loaded = io::loadProjectFile(path);
    if (!loaded) {
        report.addRow({ QStringLiteral("8"), QStringLiteral("ARKODE methods"), loaded.errorText(), {}, {},
            QStringLiteral("error") });
        return;
    }
    // Row 8: the exact path forced off. The reference for the errors is the exact solver
    // (tests/core/solve/test_exact_linear pins it to CVODE at rtol 1e-12); the errors are
    // on the first output (x or z, the slow stage travel), relative to its largest value.
    struct Case {
        const char* id;
        const char* name;
        bool withCvode; // CVODE BDF takes 12.7 s on load-z and 54 s on sweep-x: only step-x
    };
    const Case cases[] = { { "8a", "step-x", true }, { "8b", "load-z", false }, { "8c", "sweep-x", false } };
    const SolverMethod methods[] = { SolverMethod::Bdf, SolverMethod::ArkodeEsdirk, SolverMethod::ArkodeSdirk,
        SolverMethod::ArkodeKvaerno };
    QJsonObject json;
    for (const Case& c : cases) {
        const Experiment* e = loaded->experiment(QLatin1String(c.name));
        if (!e) {
            report.addRow({ QLatin1String(c.id), QLatin1String(c.name), QStringLiteral("no such experiment"),
                {}, {}, QStringLiteral("error") });
            continue;
        }
        const Timed reference = timeRun(loaded.value(), *e, folder, 1);
        if (!reference.error.isEmpty()) {
            report.addRow({ QLatin1String(c.id), QLatin1String(c.name), reference.error, {}, {},
                QStringLiteral("error") });
            continue;
        }
        QStringList parts;
        QJsonObject entry;
        for (SolverMethod m : methods) {
            if (m == SolverMethod::Bdf && !c.withCvode)
                continue;
            if (context.quick && m != SolverMethod::ArkodeEsdirk && m != SolverMethod::Bdf)
                continue;
            const Project project = allForced(loaded.value(), m);
            const Timed t = timeRun(project, *project.experiment(QLatin1String(c.name)), folder, 1);
            if (!t.error.isEmpty()) {
                parts << QStringLiteral("%1: %2").arg(methodName(m), t.error);
                continue;
            }
            const double error = maxRelativeError(firstOutput(t.result), firstOutput(reference.result));
            parts << QStringLiteral("%1 %2 (%3 steps, error %4)")
                         .arg(t.result.statistics.method, formatSeconds(t.timing.median))
                         .arg(t.result.statistics.steps)
                         .arg(error, 0, 'g', 2);
            entry.insert(methodName(m),
                QJsonObject { { QStringLiteral("timing"), toJson(t.timing) },
                    { QStringLiteral("steps"), static_cast<qint64>(t.result.statistics.steps) },
                    { QStringLiteral("error"), error } });
        }
        report.addRow({ QLatin1String(c.id),
            QStringLiteral("flagship %1 (%2) with the exact path forced off: ARKODE L-stable DIRK vs CVODE "
                           "BDF, rtol %3; error vs the exact solver")
                .arg(QLatin1String(c.name), e->kind)
                .arg(e->solver.relTol, 0, 'g', 3),
            parts.join(QStringLiteral("; ")), QStringLiteral("-"), QStringLiteral("-"),
            QStringLiteral("measured") });
        json.insert(QLatin1String(c.name), entry);
    }
    report.set(QStringLiteral("arkode"), json);
}

} // namespace paynter::bench
