// The Hessenberg frequency response (core/analysis/hessenberg_response) against the dense
// complex LU per frequency it replaced (frequencyResponseAt), on a random model and on the
// flagship's lightly damped modes.
#include "support/project_support.h"

#include "core/analysis/hessenberg_response.h"

#include <QTest>

#include <cmath>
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
        auto linear = linearise(
            compiled.value(), OperatingPoint::Initial, 0.0, { input }, { output }, QStringLiteral("test"));
        QVERIFY2(linear.ok(), qPrintable(linear.errorText()));
        const double difference = largestDifference(linear.value(), logGrid(0.1, 1e5, 1000));
        qInfo("flagship, %d states: %.2g", static_cast<int>(linear->a.rows()), difference);
        QVERIFY(difference < 1e-10);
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
