// A live view of a run that refines one estimate: a fit is handed, after each iteration,
// the result at the estimate so far, whose residual RMS never rises from one iteration to
// the next; a sine sweep is handed the FRF from its record so far, over more and more of
// the frequencies as the chirp passes them. In both the last result handed over equals the
// final one byte for byte (CSV, JSON and tables), and the final one is the same with or
// without a view.
#include "core/analysis/study_projects.h"
#include "core/experiment/live_result.h"
#include "core/io/result_files.h"
#include "core/kinds/run_experiment.h"
#include "support/project_support.h"
#include "support/testsupport.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <random>
#include <thread>

using namespace paynter;

namespace {

const ResultTable* tableNamed(const ExperimentResult& result, const QString& name)
{
    for (const ResultTable& table : result.tables)
        if (table.name == name)
            return &table;
    return nullptr;
}

double metric(const ExperimentResult& r, const QString& name)
{
    return r.metrics.value(name).value_or(0.0);
}

// The mass-spring-damper's step response with seeded noise (0.5 mm), as DIR/measured.csv.
void writeNoisyStep(const Project& p, const QString& directory)
{
    auto clean = runExperiment(p, *p.experiment(QStringLiteral("step")));
    if (!clean)
        qFatal("%s", qPrintable(clean.errorText()));
    const auto& values = test::column(clean.value(), QStringLiteral("displacement")).values;
    std::mt19937_64 engine(20240611);
    std::normal_distribution<double> noise(0.0, 0.5);
    QByteArray csv = "time [s],measured\n";
    for (std::size_t i = 0; i < clean->independent.size(); ++i)
        csv += QByteArray::number(clean->independent[i], 'g', 17) + ','
            + QByteArray::number(values[i] + noise(engine), 'g', 17) + '\n';
    if (!test::writeFile(QDir(directory).filePath(QStringLiteral("measured.csv")), csv))
        qFatal("cannot write the measured data");
}

struct Seen {
    std::vector<ExperimentResult> partials;
    std::vector<RunProgress> progress;
};

} // namespace

class TestLiveEstimates : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void initTestCase() { qunsetenv("PAYNTER_THREADS"); }

    void aFitShowsItsResidualFalling()
    {
        QTemporaryDir dir;
        const Project p = test::massSpringDamperProject(QStringLiteral(R"({ "name": "identify", "kind": "fit",
            "analysis": { "experiment": "step", "output": "displacement", "data": "measured.csv", "maxIterations": 50,
              "parameters": [ { "name": "k", "initial": 80, "min": 1, "max": 1000 },
                              { "name": "b", "initial": 3, "min": 0.01, "max": 100 } ] } })"));
        writeNoisyStep(p, dir.path());
        const Experiment& fit = *p.experiment(QStringLiteral("identify"));
        Seen seen;
        LiveResult live;
        live.setPublishInterval(std::chrono::milliseconds(0)); // every iteration publishes
        live.setObserver([&seen](const ExperimentResult& partial, const RunProgress& progress) {
            seen.partials.push_back(partial);
            seen.progress.push_back(progress);
        });
        auto result = runExperiment(p, fit, {}, nullptr, dir.path(), &live);
        QVERIFY2(result.ok(), qPrintable(result.errorText()));
        const int iterations = result->details.value(QStringLiteral("iterations")).toInt();
        QVERIFY(iterations >= 2);

        // Iteration 0 (the initial values), every iteration the loop finished, then the result.
        QVERIFY2(seen.partials.size() >= static_cast<std::size_t>(iterations) + 1,
            qPrintable(QString::number(seen.partials.size())));
        const std::size_t during = seen.partials.size() - 1;
        double previous = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < during; ++i) {
            const ExperimentResult& partial = seen.partials[i];
            const RunProgress& progress = seen.progress[i];
            QCOMPARE(progress.finished, static_cast<int>(i));
            QCOMPARE(progress.total, 50);
            QCOMPARE(progress.counted, QStringLiteral("iterations"));
            QVERIFY(progress.totalIsLimit);
            QVERIFY(std::abs(progress.fraction - i / 50.0) < 1e-12);
            // Shaped like the result: the measured data, the fitted curve at the estimate so
            // far, the residuals and the initial model; metrics at the estimate so far.
            QCOMPARE(partial.columns.size(), result->columns.size());
            QCOMPARE(partial.independent, result->independent);
            QCOMPARE(partial.columns[0].values, result->columns[0].values);
            QCOMPARE(partial.columns[3].values, result->columns[3].values);
            QCOMPARE(metric(partial, QStringLiteral("iterations")), static_cast<double>(i));
            // The history: one row per iteration so far, residual RMS in mm, then k and b.
            const ResultTable* history = tableNamed(partial, QStringLiteral("iterations"));
            QVERIFY(history);
            QCOMPARE(history->columns.size(), std::size_t(4));
            QCOMPARE(history->columns[1].unit, QStringLiteral("mm"));
            QCOMPARE(history->columns[0].values.size(), i + 1);
            QCOMPARE(history->columns[0].values.back(), static_cast<double>(i));
            const double rms = history->columns[1].values.back();
            QVERIFY2(rms <= previous,
                qPrintable(QStringLiteral("iteration %1: %2 after %3").arg(i).arg(rms).arg(previous)));
            previous = rms;
            QVERIFY(std::abs(metric(partial, QStringLiteral("residual_rms")) - rms * 1e-3) <= 1e-12 * rms);
            QCOMPARE(history->columns[2].values.back(), metric(partial, QStringLiteral("k")));
        }
        // The residual fell: from the initial guess k = 80, b = 3 to the noise (0.5 mm).
        const auto& rms
            = tableNamed(seen.partials[during - 1], QStringLiteral("iterations"))->columns[1].values;
        QVERIFY2(rms.front() > 10 * rms.back(),
            qPrintable(QStringLiteral("%1 -> %2").arg(rms.front()).arg(rms.back())));

        // The last one is the result, which has no history table and is the same without a view.
        QVERIFY(test::sameResultFiles(seen.partials.back(), result.value()));
        QVERIFY(test::sameResultFiles(live.snapshot(), result.value()));
        QVERIFY(result->tables.empty());
        QCOMPARE(live.progress().fraction, 1.0);
        auto unwatched = runExperiment(p, fit, {}, nullptr, dir.path());
        QVERIFY2(unwatched.ok(), qPrintable(unwatched.errorText()));
        QVERIFY(test::sameResultFiles(unwatched.value(), result.value()));
    }

    void aStoppedFitKeepsItsEstimateSoFar()
    {
        QTemporaryDir dir;
        const Project p = test::massSpringDamperProject(QStringLiteral(R"({ "name": "identify", "kind": "fit",
            "analysis": { "experiment": "step", "output": "displacement", "data": "measured.csv",
              "parameters": [ { "name": "k", "initial": 80, "min": 1, "max": 1000 },
                              { "name": "b", "initial": 3, "min": 0.01, "max": 100 } ] } })"));
        writeNoisyStep(p, dir.path());
        std::atomic<bool> cancel { false };
        LiveResult live;
        live.setPublishInterval(std::chrono::milliseconds(0));
        live.setObserver([&cancel](const ExperimentResult&, const RunProgress& progress) {
            if (progress.finished == 2)
                cancel = true;
        });
        auto stopped
            = runExperiment(p, *p.experiment(QStringLiteral("identify")), {}, &cancel, dir.path(), &live);
        QVERIFY(!stopped.ok());
        auto kept = keepStopped(stopped, &cancel, live);
        QVERIFY2(kept.ok(), qPrintable(kept.errorText()));
        QVERIFY(wasStopped(kept.value()));
        QCOMPARE(kept->details.value(QStringLiteral("finished")).toInt(), 2);
        QVERIFY2(kept->notes.toString().contains(QStringLiteral("stopped after 2 of at most 100 iterations")),
            qPrintable(kept->notes.toString()));
        QCOMPARE(metric(kept.value(), QStringLiteral("iterations")), 2.0);
    }

    void aFitStoppedBeforeItsRunsStartFailsAsCancelled()
    {
        // Stopped before any run of an iteration starts (Esc between two runs): the runs that
        // never started count as cancelled, none is read unset.
        QTemporaryDir dir;
        const Project p = test::massSpringDamperProject(QStringLiteral(R"({ "name": "identify", "kind": "fit",
            "analysis": { "experiment": "step", "output": "displacement", "data": "measured.csv",
              "parameters": [ { "name": "k", "initial": 80, "min": 1, "max": 1000 } ] } })"));
        writeNoisyStep(p, dir.path());
        const std::atomic<bool> cancel { true };
        LiveResult live;
        auto stopped
            = runExperiment(p, *p.experiment(QStringLiteral("identify")), {}, &cancel, dir.path(), &live);
        QVERIFY(!stopped.ok());
        QVERIFY2(stopped.errorText().contains(QStringLiteral("cancelled")), qPrintable(stopped.errorText()));
        // Nothing was computed, so there is nothing to keep.
        QVERIFY(!keepStopped(stopped, &cancel, live).ok());
    }

    void aFitStoppedWithinAnIterationEndsStopped()
    {
        // Stopped from another thread (as Esc does) while an iteration's runs go, on a child
        // slowed to about 50 ms a run: whichever run the stop cuts, the fit ends stopped
        // (a trial cut short once counted as a rejected step, and the rejections ran on to
        // "converged"), and what is kept is an iteration published, consistent in itself.
        QTemporaryDir dir;
        const Project p = test::massSpringDamperProject(QStringLiteral(R"(
            { "name": "slow_step", "kind": "transient", "start": 0, "stop": 3, "outputInterval": 0.01,
              "solver": { "method": "adams", "relTol": 1e-10, "absTol": 1e-13, "maxStep": 0.0001 } },
            { "name": "identify", "kind": "fit",
              "analysis": { "experiment": "slow_step", "output": "displacement", "data": "measured.csv",
                "parameters": [ { "name": "k", "initial": 80, "min": 1, "max": 1000 },
                                { "name": "b", "initial": 3, "min": 0.01, "max": 100 } ] } })"));
        writeNoisyStep(p, dir.path());
        for (const int stopAfter : { 1, 2 }) {
            std::atomic<bool> cancel { false };
            LiveResult live;
            std::optional<Result<ExperimentResult>> stopped;
            std::atomic<bool> done { false };
            std::thread worker([&] {
                stopped = runExperiment(
                    p, *p.experiment(QStringLiteral("identify")), {}, &cancel, dir.path(), &live);
                done = true;
            });
            while (!done && live.progress().finished < stopAfter)
                std::this_thread::sleep_for(std::chrono::milliseconds(1));
            std::this_thread::sleep_for(
                std::chrono::milliseconds(20 * stopAfter)); // into the iteration's runs
            cancel = true;
            worker.join();
            QVERIFY(stopped);
            QVERIFY2(!stopped->ok(), "a stopped fit reported a result of its own");
            auto kept = keepStopped(*stopped, &cancel, live);
            QVERIFY2(kept.ok(), qPrintable(kept.errorText()));
            QVERIFY(wasStopped(kept.value()));
            const int finished = kept->details.value(QStringLiteral("finished")).toInt();
            QVERIFY(finished >= stopAfter);
            QCOMPARE(metric(kept.value(), QStringLiteral("iterations")), static_cast<double>(finished));
            const auto& measured = kept->columns[0].values;
            const auto& fitted = kept->columns[1].values;
            const auto& residual = kept->columns[2].values;
            QCOMPARE(fitted.size(), measured.size());
            for (std::size_t i = 0; i < fitted.size(); ++i)
                QVERIFY(std::abs(residual[i] - (fitted[i] - measured[i])) < 1e-9);
        }
    }

    void aSineSweepsFrfBuildsUp()
    {
        const Project p = test::loadExample(QStringLiteral("projects/examples/mass-spring-damper.bgproj"));
        const Experiment& sweep = *p.experiment(QStringLiteral("sweep")); // 0.5 to 5 Hz over 30 s, to 40 s
        std::vector<std::size_t> frequencies;
        std::vector<RunProgress> progress;
        std::vector<std::pair<double, double>> highest; // (time reached, highest frequency shown)
        std::optional<ExperimentResult> last, lastPartial;
        LiveResult live;
        live.setPublishInterval(std::chrono::milliseconds(2));
        live.setObserver([&](const ExperimentResult& partial, const RunProgress& p) {
            frequencies.push_back(partial.independent.size());
            progress.push_back(p);
            if (!partial.independent.empty())
                highest.emplace_back(p.simulatedTime, partial.independent.back());
            if (last)
                lastPartial = last;
            last = partial;
        });
        auto result = runExperiment(p, sweep, {}, nullptr, {}, &live);
        QVERIFY2(result.ok(), qPrintable(result.errorText()));
        qInfo("%zu partial results; frequencies shown: %zu, %zu, ... %zu", frequencies.size(),
            frequencies.front(), frequencies[frequencies.size() / 2], frequencies.back());
        QVERIFY(frequencies.size() >= 4);
        QVERIFY(std::is_sorted(frequencies.begin(), frequencies.end()));
        // It grows: some partial shows more than the first and fewer than the final (not the
        // median one: a slow machine, as under the sanitizers, publishes many partials after
        // the chirp has passed every frequency).
        QVERIFY(frequencies.front() < frequencies.back());
        QVERIFY(std::any_of(frequencies.begin(), frequencies.end(),
            [&](std::size_t n) { return n > frequencies.front() && n < frequencies.back(); }));
        QCOMPARE(frequencies.back(), result->independent.size());
        // Progress is the time simulated of 0..40 s.
        for (std::size_t i = 0; i + 1 < progress.size(); ++i) {
            QVERIFY(progress[i].simulatedTime <= progress[i + 1].simulatedTime);
            QVERIFY(std::abs(progress[i].fraction - progress[i].simulatedTime / 40.0) < 1e-12);
            QCOMPARE(progress[i].stop, 40.0);
        }
        QCOMPARE(progress.back().fraction, 1.0);
        // Only the frequencies the chirp has passed: f(t) = 0.5 + 4.5 t / 30 Hz.
        for (const auto& [t, f] : highest)
            QVERIFY2(f <= 0.5 + 4.5 * std::min(t, 30.0) / 30.0 + 1e-12,
                qPrintable(QStringLiteral("%1 Hz at %2 s").arg(f).arg(t)));
        // Each partial is shaped like the result (the Bode columns, the record so far).
        QVERIFY(lastPartial);
        QCOMPARE(lastPartial->columns.size(), result->columns.size());
        QCOMPARE(lastPartial->tables.size(), std::size_t(1));
        QCOMPARE(lastPartial->tables[0].columns.size(), result->tables[0].columns.size());
        QVERIFY(lastPartial->metrics.isEmpty());
        // The last is the result, the same as without a view.
        QVERIFY(test::sameResultFiles(*last, result.value()));
        QVERIFY(test::sameResultFiles(live.snapshot(), result.value()));
        auto unwatched = runExperiment(p, sweep);
        QVERIFY2(unwatched.ok(), qPrintable(unwatched.errorText()));
        QVERIFY(test::sameResultFiles(unwatched.value(), result.value()));
        // From the whole record, the running integrals give the result's estimate up to rounding.
        if (lastPartial->tables[0].columns[0].values.size() == result->tables[0].columns[0].values.size()) {
            const auto& shown = test::column(*lastPartial, QStringLiteral("displacement |H|")).values;
            const auto& final = test::column(result.value(), QStringLiteral("displacement |H|")).values;
            QCOMPARE(shown.size(), final.size());
            for (std::size_t i = 0; i < shown.size(); ++i)
                QVERIFY(std::abs(shown[i] / final[i] - 1.0) < 1e-9);
        }
    }

    void aStoppedSweepKeepsTheFrfSoFar()
    {
        const Project p = test::loadExample(QStringLiteral("projects/examples/mass-spring-damper.bgproj"));
        std::atomic<bool> cancel { false };
        LiveResult live;
        live.setPublishInterval(std::chrono::milliseconds(0));
        live.setObserver([&cancel](const ExperimentResult& partial, const RunProgress&) {
            if (partial.independent.size() >= 50)
                cancel = true;
        });
        auto stopped = runExperiment(p, *p.experiment(QStringLiteral("sweep")), {}, &cancel, {}, &live);
        QVERIFY(!stopped.ok());
        auto kept = keepStopped(stopped, &cancel, live);
        QVERIFY2(kept.ok(), qPrintable(kept.errorText()));
        QVERIFY(wasStopped(kept.value()));
        QVERIFY(kept->independent.size() >= 50 && kept->independent.size() < 200);
        QVERIFY2(kept->notes.toString().contains(QStringLiteral("stopped at time = ")),
            qPrintable(kept->notes.toString()));
    }
};

QTEST_GUILESS_MAIN(TestLiveEstimates)
#include "test_live_estimates.moc"
