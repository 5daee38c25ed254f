#include "frequency_bench.h"

#include "core/experiment/transient.h"
#include "core/kinds/run_experiment.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>

#include <cmath>
#include <numbers>

namespace paynter::bench {

namespace {

    constexpr int kPoints = 1000;
    constexpr double kFmin = 0.1; // Hz
    constexpr double kFmax = 1e5; // above the stand-in's fastest mode

    using Complex = std::complex<double>;

    Complex responseAt(const StateSpace& m, double hz)
    {
        const Eigen::Index n = m.a.rows();
        const Complex jw(0.0, 2.0 * std::numbers::pi * hz);
        const Eigen::MatrixXcd shifted = jw * Eigen::MatrixXcd::Identity(n, n) - m.a.cast<Complex>();
        const Eigen::VectorXcd x = shifted.fullPivLu().solve(m.b.col(0).cast<Complex>());
        return (m.c.row(0).cast<Complex>() * x)(0) + m.d(0, 0);
    }

} // namespace

FrequencyBench benchFrequency(const BenchContext& context, const FlagshipModel& f)
{
    FrequencyBench bench;
    const Experiment* transient = f.project.experiment(f.experiment);
    Project copy = f.project;
    Experiment linear;
    linear.name = QStringLiteral("bench-bode");
    linear.kind = QStringLiteral("linear");
    linear.parameters = transient->parameters;
    linear.analysis = QJsonObject { { QStringLiteral("inputs"), QJsonArray { f.model.inputName } },
        { QStringLiteral("outputs"), QJsonArray { f.model.outputName } },
        { QStringLiteral("operatingPoint"), QStringLiteral("initial") },
        { QStringLiteral("time"), f.model.start }, { QStringLiteral("fmin"), kFmin },
        { QStringLiteral("fmax"), kFmax }, { QStringLiteral("points"), kPoints },
        { QStringLiteral("log"), true } };
    copy.experiments.push_back(linear);

    std::vector<double> samples;
    Result<ExperimentResult> last = Result<ExperimentResult>::failure(QString(), QStringLiteral("not run"));
    for (int r = 0; r < context.repeats; ++r) {
        const auto start = Clock::now();
        last = runExperiment(copy, copy.experiments.back());
        samples.push_back(secondsSince(start));
        if (!last)
            break;
    }
    if (last && last->columns.size() >= 3 && last->independent.size() == kPoints) {
        bench.label
            = QStringLiteral("Paynter `linear` kind (compile, linearise, modes, %1 points, peak search)")
                  .arg(kPoints);
        bench.paynter = summarise(samples);
        bench.hz = last->independent;
        const OutputColumn& magnitude = last->columns[0];
        const OutputColumn& phase = last->columns[2];
        for (std::size_t i = 0; i < bench.hz.size(); ++i)
            bench.h.push_back(std::polar(
                magnitude.values[i] * magnitude.scale, phase.values[i] * std::numbers::pi / 180.0));
    } else {
        // No linear kind in this build: the same formula from Paynter's exported matrices.
        bench.label = QStringLiteral("Eigen on Paynter's A, B, C, D (no `linear` kind: %1)")
                          .arg(last ? QStringLiteral("unexpected columns") : last.errorText());
        for (int i = 0; i < kPoints; ++i)
            bench.hz.push_back(kFmin * std::pow(kFmax / kFmin, static_cast<double>(i) / (kPoints - 1)));
        bench.paynter = measure(context.repeats, [&] {
            const auto start = Clock::now();
            bench.h.clear();
            for (double hz : bench.hz)
                bench.h.push_back(responseAt(f.model, hz));
            return secondsSince(start);
        });
    }
    double worst = 0.0;
    for (std::size_t i = 0; i < bench.hz.size(); ++i) {
        bench.reference.push_back(responseAt(f.model, bench.hz[i]));
        worst = std::max(worst, std::abs(bench.h[i] - bench.reference[i]) / std::abs(bench.reference[i]));
    }
    bench.errorVsReference = worst;

    QJsonArray hz, re, im, refRe, refIm;
    for (std::size_t i = 0; i < bench.hz.size(); ++i) {
        hz.append(bench.hz[i]);
        re.append(bench.h[i].real());
        im.append(bench.h[i].imag());
        refRe.append(bench.reference[i].real());
        refIm.append(bench.reference[i].imag());
    }
    bench.responseJson = QDir(context.workDir).filePath(QStringLiteral("flagship-frequency.json"));
    QFile file(bench.responseJson);
    if (file.open(QIODevice::WriteOnly))
        file.write(QJsonDocument(
            QJsonObject { { QStringLiteral("label"), bench.label }, { QStringLiteral("hz"), hz },
                { QStringLiteral("re"), re }, { QStringLiteral("im"), im },
                { QStringLiteral("ref_re"), refRe }, { QStringLiteral("ref_im"), refIm } })
                       .toJson(QJsonDocument::Compact));
    return bench;
}

void addFrequencyRows(BenchContext& context, const FrequencyBench& bench, const QJsonObject& scipy)
{
    const double scipySeconds = scipy.value(QStringLiteral("median_s")).toDouble(std::nan(""));
    const QJsonObject direct = scipy.value(QStringLiteral("numpy_solve")).toObject();
    const double directSeconds = direct.value(QStringLiteral("median_s")).toDouble(std::nan(""));
    const auto number = [](const QJsonObject& o, const char* key) {
        return o.value(QLatin1String(key)).toDouble(std::nan(""));
    };
    context.report->addRow({ QStringLiteral("2"),
        QStringLiteral("Bode, %1 log-spaced points %2 Hz .. %3 Hz: %4 vs scipy.signal.freqresp (%5 runs)")
            .arg(kPoints)
            .arg(kFmin)
            .arg(kFmax, 0, 'g', 3)
            .arg(bench.label)
            .arg(scipy.value(QStringLiteral("repeats")).toInt()),
        QStringLiteral("%1 vs %2").arg(formatSeconds(bench.paynter.median), formatSeconds(scipySeconds)),
        QStringLiteral("Paynter %1 faster").arg(formatRatio(scipySeconds / bench.paynter.median)),
        QStringLiteral("-"), scipy.isEmpty() ? QStringLiteral("no SciPy") : QStringLiteral("n/a") });
    context.report->addRow({ QStringLiteral("2b"),
        QStringLiteral("  vs NumPy, one complex solve per frequency (what a careful SciPy user writes)"),
        QStringLiteral("%1 vs %2").arg(formatSeconds(bench.paynter.median), formatSeconds(directSeconds)),
        QStringLiteral("Paynter %1 faster").arg(formatRatio(directSeconds / bench.paynter.median)),
        QStringLiteral("-"), QStringLiteral("n/a") });
    context.report->addRow({ QStringLiteral("2c"),
        QStringLiteral(
            "  max |H - H_ref| / |H_ref|, H_ref = C (jwI - A)^-1 B + D by full-pivoting LU (Eigen)"),
        QStringLiteral("Paynter %1; freqresp %2 (up to 100 Hz: %3); NumPy solve %4")
            .arg(formatNumber(bench.errorVsReference, 2),
                formatNumber(number(scipy, "max_relative_error_vs_reference"), 2),
                formatNumber(number(scipy, "max_relative_error_vs_reference_up_to_100hz"), 2),
                formatNumber(number(direct, "max_relative_error_vs_reference"), 2)),
        QStringLiteral("-"), QStringLiteral("-"), QStringLiteral("n/a") });
    context.report->set(QStringLiteral("frequency"),
        QJsonObject { { QStringLiteral("label"), bench.label }, { QStringLiteral("points"), kPoints },
            { QStringLiteral("fmin_hz"), kFmin }, { QStringLiteral("fmax_hz"), kFmax },
            { QStringLiteral("paynter"), toJson(bench.paynter) },
            { QStringLiteral("paynter_error_vs_reference"), bench.errorVsReference },
            { QStringLiteral("scipy"), scipy },
            { QStringLiteral("speedup_vs_freqresp"), scipySeconds / bench.paynter.median },
            { QStringLiteral("speedup_vs_numpy_solve"), directSeconds / bench.paynter.median } });
}

} // namespace paynter::bench
