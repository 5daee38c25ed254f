// The Hessenberg frequency response (core/analysis/hessenberg_response) against the dense
// complex LU per frequency it replaced (frequencyResponseAt), on a random model and on the
// flagship's lightly damped modes; pointwise, relative to |H| at each frequency, on the
// flagship's roll-off and on a graded cascade with a closed form.
#include "support/project_support.h"

#include "core/analysis/hessenberg_response.h"

#include <QTest>

#include <cmath>
#include <numbers>
#include <random>

using namespace paynter;
using namespace paynter::analysis;

namespace {

// max |H - reference| / max |reference| over the frequencies.
double largestDifference(const LinearModel& model, const std::vector<double>& frequencies)
{
    const HessenbergResponse fast(model);
    double worst = 0.0, size = 0.0;
    for (double f : frequencies) {
        const Eigen::MatrixXcd reference = frequencyResponseAt(model, f);
        worst = std::max(worst, (fast.at(f) - reference).cwiseAbs().maxCoeff());
        size = std::max(size, reference.cwiseAbs().maxCoeff());
    }
    return worst / size;
}

// max |H - reference| / |reference| over the frequencies, H and reference of the first
// output and input: the relative error at each frequency, however small |H| is there.
template <typename Reference>
double largestPointwiseError(
    const LinearModel& model, const std::vector<double>& frequencies, Reference reference)
{
    const HessenbergResponse fast(model);
    double worst = 0.0;
    for (double f : frequencies) {
        const std::complex<double> expected = reference(f);
        worst = std::max(worst, std::abs(fast.at(f)(0, 0) - expected) / std::abs(expected));
    }
    return worst;
}

std::vector<double> logGrid(double from, double to, int points)
{
    std::vector<double> f;
    for (int i = 0; i < points; ++i)
        f.push_back(from * std::pow(to / from, static_cast<double>(i) / (points - 1)));
    return f;
}

} // namespace

class TestHessenbergResponse : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void randomModelAgreesWithTheDenseSolve()
    {
        std::mt19937_64 random(7);
        std::normal_distribution<double> normal;
        const auto matrix = [&](int rows, int cols) {
            Eigen::MatrixXd m(rows, cols);
            for (int i = 0; i < rows; ++i)
                for (int j = 0; j < cols; ++j)
                    m(i, j) = normal(random);
            return m;
        };
        LinearModel model;
        model.a = matrix(30, 30) - 8.0 * Eigen::MatrixXd::Identity(30, 30);
        model.b = matrix(30, 2);
        model.c = matrix(3, 30);
        model.d = matrix(3, 2);
        const double difference = largestDifference(model, logGrid(1e-3, 1e3, 300));
        qInfo("random 30 states: %.2g", difference);
        QVERIFY(difference < 1e-12);
    }

    void flagshipAgreesWithTheDenseSolve()
    {
        const Project p = test::loadExample(QStringLiteral("projects/piezo-platform.bgproj"));
        auto compiled = CompiledModel::build(p);
        QVERIFY2(compiled.ok(), qPrintable(compiled.errorText()));
        const int input = compiled->resolveQuantity(QStringLiteral("sweep_drive"));
        const int output = compiled->resolveQuantity(p.output(QStringLiteral("x"))->quantity);
        QVERIFY(input >= 0 && output >= 0);
        auto linear = linearise(compiled.value(), OperatingPoint::Initial, 0.0, { input }, { output },
            Subject::experiment(QStringLiteral("test")));
        QVERIFY2(linear.ok(), qPrintable(linear.errorText()));
        const double difference = largestDifference(linear.value(), logGrid(0.1, 1e5, 1000));
        qInfo("flagship, %d states: %.2g", static_cast<int>(linear->a.rows()), difference);
        QVERIFY(difference < 1e-10);
    }

    // The top of the roll-off, where |H| is ten orders below its peak: the reduction to
    // Hessenberg form perturbs every entry of A by eps ||A||, also the zeros that keep the
    // chain from the drive to the platform a chain, and that alone left 0.015 there.
    void flagshipIsAccurateAtEveryFrequency()
    {
        const Project p = test::loadExample(QStringLiteral("projects/piezo-platform.bgproj"));
        const Experiment* travel = p.experiment(QStringLiteral("travel-x"));
        QVERIFY(travel);
        auto compiled = CompiledModel::build(p, travel->parameters);
        QVERIFY2(compiled.ok(), qPrintable(compiled.errorText()));
        const int input = compiled->resolveQuantity(QStringLiteral("sine_drive"));
        const int output = compiled->resolveQuantity(p.output(QStringLiteral("x"))->quantity);
        QVERIFY(input >= 0 && output >= 0);
        auto linear = linearise(compiled.value(), OperatingPoint::Initial, 0.0, { input }, { output },
            Subject::experiment(QStringLiteral("test")));
        QVERIFY2(linear.ok(), qPrintable(linear.errorText()));
        const LinearModel& model = linear.value();
        const double error = largestPointwiseError(
            model, logGrid(0.1, 1e5, 1000), [&](double f) { return frequencyResponseAt(model, f)(0, 0); });
        qInfo("flagship, pointwise relative to the dense solve: %.2g", error);
        QVERIFY(error < 1e-9);
    }

    // x1' = -p1 x1 + g1 u, x_k' = -p_k x_k + g_k x_(k-1), y = x_n: H(s) = prod g_k / (s + p_k),
    // with poles over seven decades and gains from 1e-4 to 1e6, as SI units grade a model.
    // A is lower bidiagonal, so the reduction to upper Hessenberg form mixes every state.
    void gradedCascadeMatchesItsClosedForm()
    {
        const std::vector<double> poles { 1.0, 30.0, 1e3, 5e4, 2e6, 1e7 };
        const std::vector<double> gains { 1e6, 1e-4, 3e5, 2e-3, 1e4, 5e2 };
        const Eigen::Index n = static_cast<Eigen::Index>(poles.size());
        LinearModel model;
        model.a = Eigen::MatrixXd::Zero(n, n);
        for (Eigen::Index k = 0; k < n; ++k) {
            model.a(k, k) = -poles[static_cast<std::size_t>(k)];
            if (k > 0)
                model.a(k, k - 1) = gains[static_cast<std::size_t>(k)];
        }
        model.b = Eigen::MatrixXd::Zero(n, 1);
        model.b(0, 0) = gains[0];
        model.c = Eigen::MatrixXd::Zero(1, n);
        model.c(0, n - 1) = 1.0;
        model.d = Eigen::MatrixXd::Zero(1, 1);
        const auto closedForm = [&](double f) {
            const std::complex<double> s(0.0, 2.0 * std::numbers::pi * f);
            std::complex<double> h = 1.0;
            for (std::size_t k = 0; k < poles.size(); ++k)
                h *= gains[k] / (s + poles[k]);
            return h;
        };
        const double error = largestPointwiseError(model, logGrid(1e-3, 1e9, 600), closedForm);
        qInfo("graded cascade, pointwise relative to the closed form: %.2g", error);
        QVERIFY(error < 1e-12);
    }

    void noStatesIsTheFeedthrough()
    {
        LinearModel model;
        model.a.resize(0, 0);
        model.b.resize(0, 1);
        model.c.resize(1, 0);
        model.d = Eigen::MatrixXd::Constant(1, 1, 2.5);
        QCOMPARE(HessenbergResponse(model).at(10.0)(0, 0), std::complex<double>(2.5));
    }
};

QTEST_GUILESS_MAIN(TestHessenbergResponse)
#include "test_hessenberg_response.moc"
