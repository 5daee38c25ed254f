#include "core/solve/exact_linear.h"

#include "core/solve/matrix_balance.h"
#include "core/solve/signal_generators.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace paynter::solve {

namespace {

    using equations::EquationSystem;
    using equations::Tape;

    // A generator and the tape must agree on a source's value to this, relative to the
    // signal's size so far; more means the shape is not what the generator assumes.
    constexpr double kSignalAgreement = 1e-9;
    // Largest interpolation error (relative) before the run is handed to CVODE instead.
    constexpr double kInterpolationTolerance = 1e-10;
    // Step lengths this close (relative) share one exp(M h): output times computed as
    // start + k * interval differ from k equal steps by rounding only.
    constexpr double kSameStep = 1e-12;

    Result<SimulationResult> exactSolverFailure(double t, const QString& what)
    {
        return Result<SimulationResult>::failure(QStringLiteral("simulation"),
            QStringLiteral("solver failed at t = %1 s: %2").arg(t, 0, 'g', 10).arg(what));
    }

    // exp(m) of the balanced similar matrix D^-1 m D (core/solve/matrix_balance.h), by
    // scaling and squaring of expm1: F = exp(m / 2^s) - I by its Taylor series (||m / 2^s||
    // <= 1/2), then s times F <- 2 F + F^2, which is exp(2 x) - 1. Squaring exp itself (Eigen's
    // MatrixFunctions) rounds the slow modes' factors, 1 - 1e-8 after 20 halvings on an RC
    // ladder with time constants over 8 decades, to 1e-9 relative per step; F keeps them.
    Eigen::MatrixXd balancedExponential(const Eigen::MatrixXd& m)
    {
        const Eigen::Index n = m.rows();
        const Eigen::VectorXd d = balancingScales(m);
        const Eigen::MatrixXd b = d.cwiseInverse().asDiagonal() * m * d.asDiagonal();
        const double norm = b.cwiseAbs().colwise().sum().maxCoeff();
        constexpr double kTheta = 0.5;
        const int squarings = norm > kTheta ? static_cast<int>(std::ceil(std::log2(norm / kTheta))) : 0;
        const Eigen::MatrixXd x = b / std::ldexp(1.0, squarings);
        Eigen::MatrixXd term = x;
        Eigen::MatrixXd f = x;
        constexpr int kMaxTerms = 30; // 0.5^30 / 30! is far below rounding
        for (int k = 2; k <= kMaxTerms; ++k) {
            term = term * x / static_cast<double>(k);
            f += term;
            if (term.cwiseAbs().maxCoeff() <= 1e-20 * f.cwiseAbs().maxCoeff())
                break;
        }
        for (int k = 0; k < squarings; ++k)
            f = 2.0 * f + f * f;
        f += Eigen::MatrixXd::Identity(n, n);
        return d.asDiagonal() * f * d.cwiseInverse().asDiagonal();
    }

    // exp(M h) and, for the product with the state, the same matrix without what is exactly
    // zero or exactly the identity: states held at rest (linearity.h) and the constant row
    // are unit rows, and their columns are zero in every other row. Eigen's dense product
    // sums each row's terms in column order from +0, and a sum that starts at +0 never
    // becomes -0 in round-to-nearest, so leaving out exact-zero terms and copying unit rows
    // as 0 + x gives the same bits (for finite states; otherwise the dense product runs).
    struct ExactTransition {
        double length = 0.0; // h
        Eigen::MatrixXd phi;
        std::vector<int> unitRows; // rows equal to a row of the identity
        std::vector<int> rows; // the others
        std::vector<int> columns; // columns with a non-zero in one of `rows`
        Eigen::MatrixXd reduced; // phi(rows, columns)

        ExactTransition(double h, Eigen::MatrixXd matrix)
            : length(h)
            , phi(std::move(matrix))
        {
            const Eigen::Index n = phi.rows();
            for (Eigen::Index i = 0; i < n; ++i) {
                bool unit = phi(i, i) == 1.0;
                for (Eigen::Index j = 0; j < n && unit; ++j)
                    unit = j == i || phi(i, j) == 0.0;
                (unit ? unitRows : rows).push_back(static_cast<int>(i));
            }
            for (Eigen::Index j = 0; j < n; ++j)
                if (std::any_of(rows.begin(), rows.end(), [&](int i) { return phi(i, j) != 0.0; }))
                    columns.push_back(static_cast<int>(j));
            reduced.resize(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(columns.size()));
            for (std::size_t r = 0; r < rows.size(); ++r)
                for (std::size_t c = 0; c < columns.size(); ++c)
                    reduced(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c))
                        = phi(rows[r], columns[c]);
        }

        // Worth it with two rows or more: Eigen takes a one-row product as a dot product,
        // which sums in another order.
        bool reducible() const
        {
            return rows.size() >= 2
                && static_cast<Eigen::Index>(rows.size() + columns.size()) < 2 * phi.rows();
        }

        // next = phi * state (next is resized; gathered and product are scratch space).
        void apply(const Eigen::VectorXd& state, Eigen::VectorXd& next, Eigen::VectorXd& gathered,
            Eigen::VectorXd& product) const
        {
            if (!reducible() || !state.allFinite()) {
                next.noalias() = phi * state;
                return;
            }
            next.resize(state.size());
            gathered.resize(static_cast<Eigen::Index>(columns.size()));
            for (std::size_t c = 0; c < columns.size(); ++c)
                gathered[static_cast<Eigen::Index>(c)] = state[columns[c]];
            product.noalias() = reduced * gathered;
            for (std::size_t r = 0; r < rows.size(); ++r)
                next[rows[r]] = product[static_cast<Eigen::Index>(r)];
            for (int i : unitRows)
                next[i] = 0.0 + state[i];
        }
    };

    class ExactRun {
    public:
        ExactRun(const EquationSystem& system, Tape& tape, const SimulationRequest& request,
            const LinearStructure& linear)
            : m_system(system)
            , m_tape(tape)
            , m_request(request)
            , m_linear(linear)
            , m_generators(system, tape, linear.signals, request.outputInterval)
            , m_n(tape.stateCount())
        {
        }

        ExactAttempt run()
        {
            ExactAttempt attempt;
            if (auto problem = setUp(); !problem.isEmpty()) {
                attempt.whyNot = problem;
                return attempt;
            }
            attempt.result = integrate(attempt.whyNot);
            if (!attempt.whyNot.isEmpty())
                attempt.result.reset();
            return attempt;
        }

    private:
        int constantRow() const { return m_n + m_generators.size(); }
        int dimension() const { return m_n + m_generators.size() + 1; }
        QString signalName(int j) const
        {
            return m_system.variables[static_cast<std::size_t>(m_linear.signals[static_cast<std::size_t>(j)])]
                .name;
        }

        // A, B and c at the start; M without the generators' dynamics.
        QString setUp()
        {
            const std::vector<double> x0 = m_tape.initialState(m_system);
            Eigen::MatrixXd a, b;
            if (!m_tape.derivativeJacobian(m_request.start, x0.data(), m_linear.signals, a, b))
                return QStringLiteral("evaluating the model at the start failed: %1").arg(m_tape.failure());
            std::vector<double> f(static_cast<std::size_t>(m_n));
            if (!m_tape.derivatives(m_request.start, x0.data(), f.data()))
                return QStringLiteral("evaluating the model at the start failed: %1").arg(m_tape.failure());
            Eigen::VectorXd w(static_cast<Eigen::Index>(m_linear.signals.size()));
            for (std::size_t j = 0; j < m_linear.signals.size(); ++j)
                w[static_cast<Eigen::Index>(j)] = m_tape.value(m_linear.signals[j]);
            Eigen::VectorXd c = Eigen::Map<const Eigen::VectorXd>(f.data(), m_n)
                - a * Eigen::Map<const Eigen::VectorXd>(x0.data(), m_n) - b * w;
            // States at rest are held exactly (linearity.h), whatever their Jacobian rows say.
            for (int k : m_linear.atRest) {
                a.row(k).setZero();
                if (b.cols() > 0) // a block of a matrix without columns has no data to point into
                    b.row(k).setZero();
                c[k] = 0.0;
            }
            if (!a.allFinite() || !b.allFinite() || !c.allFinite())
                return QStringLiteral("the model's Jacobian at the start is not finite");
            const int r = m_generators.size();
            m_coupling = Eigen::MatrixXd::Zero(dimension(), dimension());
            m_coupling.topLeftCorner(m_n, m_n) = a;
            m_coupling.block(0, m_n, m_n, r) = b * m_generators.output();
            m_coupling.block(0, constantRow(), m_n, 1) = c;
            m_state = Eigen::VectorXd::Zero(dimension());
            m_state.head(m_n) = Eigen::Map<const Eigen::VectorXd>(x0.data(), m_n);
            m_state[constantRow()] = 1.0;
            m_scale.assign(m_linear.signals.size(), 0.0);
            // signalsAgree reads the generators' variables after each record().
            std::vector<int> recorded = m_request.record;
            for (const Generator& g : m_generators.generators())
                recorded.push_back(g.variable);
            m_tape.setRecorded(recorded);
            return {};
        }

        const ExactTransition& transition(double h)
        {
            for (const auto& known : m_transitions)
                if (std::abs(known.length - h) <= kSameStep * h)
                    return known;
            Eigen::MatrixXd m = m_coupling;
            m.block(m_n, m_n, m_generators.size(), m_generators.size()) = m_generators.dynamics(h);
            m *= h;
            m_transitions.emplace_back(h, balancedExponential(m));
            return m_transitions.back();
        }

        bool cancelled() const
        {
            return m_request.cancel && m_request.cancel->load(std::memory_order_relaxed);
        }

        // One step of length h from t; interpolated signals are sampled on [t, t + h].
        bool step(double t, double h, bool endsAtJump, QString& whyNot)
        {
            if (m_generators.interpolates()) {
                double error = 0.0;
                if (!m_generators.interpolate(m_tape, m_state.data(), t, h, endsAtJump, m_state.data() + m_n,
                        error, m_result.statistics.rhsEvaluations)) {
                    whyNot = QStringLiteral("evaluating the signals at t = %1 s failed: %2")
                                 .arg(t)
                                 .arg(m_tape.failure());
                    return false;
                }
                m_interpolationError = std::max(m_interpolationError, error);
                if (error > kInterpolationTolerance) {
                    whyNot = QStringLiteral(
                        "interpolating the signals at t = %1 s left an error of %2 (above %3)")
                                 .arg(t)
                                 .arg(error, 0, 'g', 3)
                                 .arg(kInterpolationTolerance);
                    return false;
                }
            }
            transition(h).apply(m_state, m_next, m_gathered, m_product);
            m_state.swap(m_next);
            ++m_result.statistics.steps;
            return true;
        }

        // The tape's values of the signals with exact generators against the generators'.
        bool signalsAgree(double t, QString& whyNot)
        {
            // Into a member: this runs at every output time, and the allocation cost as much
            // as the product.
            Eigen::VectorXd& w = m_signalValues;
            w.noalias() = m_generators.output() * m_state.segment(m_n, m_generators.size());
            for (const Generator& g : m_generators.generators()) {
                if (g.kind == Generator::Kind::Interpolated)
                    continue;
                const double value = m_tape.value(g.variable);
                auto& scale = m_scale[static_cast<std::size_t>(g.signal)];
                scale = std::max({ scale, std::abs(value), std::abs(w[g.signal]) });
                if (std::abs(value - w[g.signal]) > kSignalAgreement * scale) {
                    whyNot = QStringLiteral("the signal '%1' is %2 at t = %3 s but its generator gives %4")
                                 .arg(signalName(g.signal))
                                 .arg(value, 0, 'g', 12)
                                 .arg(t, 0, 'g', 12)
                                 .arg(w[g.signal], 0, 'g', 12);
                    return false;
                }
            }
            return true;
        }

        bool record(double t)
        {
            if (!m_tape.evaluateRecorded(t, m_state.data()))
                return false;
            m_result.times.push_back(t);
            for (std::size_t i = 0; i < m_request.record.size(); ++i)
                m_result.columns[i].push_back(m_tape.value(m_request.record[i]));
            if (m_request.onRecord)
                m_request.onRecord(m_result);
            return true;
        }

        std::vector<double> pieceEnds() const
        {
            std::vector<double> ends;
            std::vector<double> all = m_system.breakpoints;
            const std::vector<double> extra = m_generators.extraBreakpoints(m_tape);
            all.insert(all.end(), extra.begin(), extra.end());
            for (double b : all)
                if (b > m_request.start && b < m_request.stop)
                    ends.push_back(b);
            std::sort(ends.begin(), ends.end());
            ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
            ends.push_back(m_request.stop);
            return ends;
        }

        std::optional<Result<SimulationResult>> integrate(QString& whyNot)
        {
            m_result.columns.resize(m_request.record.size());
            const std::vector<double> times = outputTimes(m_request);
            m_result.times.reserve(times.size());
            for (auto& column : m_result.columns)
                column.reserve(times.size());
            const double longest = m_generators.longestStep();
            std::size_t next = 1;
            double t = m_request.start;
            bool first = true;
            for (double end : pieceEnds()) {
                const bool jumpAtEnd = end < m_request.stop;
                m_generators.startPiece(m_tape, t, (t + end) / 2.0, m_state.data() + m_n);
                // The generators' start against the tape (at t the inputs take their new values).
                std::vector<double> f(static_cast<std::size_t>(m_n));
                if (!m_tape.derivatives(t, m_state.data(), f.data()))
                    return exactSolverFailure(t, m_tape.failure());
                ++m_result.statistics.rhsEvaluations;
                if (!signalsAgree(t, whyNot))
                    return std::nullopt;
                if (first) {
                    if (!record(t))
                        return exactSolverFailure(t, m_tape.failure());
                    first = false;
                }
                while (t < end) {
                    if (cancelled())
                        return exactSolverFailure(t, QStringLiteral("cancelled"));
                    const bool toOutput = next < times.size() && times[next] <= end * (1 + 1e-14);
                    const double target = toOutput ? std::min(times[next], end) : end;
                    const int pieces = std::isfinite(longest)
                        ? std::max(1, static_cast<int>(std::ceil((target - t) / longest * (1 - 1e-12))))
                        : 1;
                    const double h = (target - t) / pieces;
                    for (int k = 0; k < pieces; ++k) {
                        const double from = k == 0 ? t : t + k * h;
                        if (!step(from, k + 1 == pieces ? target - from : h,
                                jumpAtEnd && k + 1 == pieces && target == end, whyNot))
                            return std::nullopt;
                    }
                    t = target;
                    if (const QString problem = stateBlowUp(m_system, m_state.data()); !problem.isEmpty())
                        return exactSolverFailure(t, problem);
                    if (toOutput) {
                        if (!record(times[next]))
                            return exactSolverFailure(t, m_tape.failure());
                        // At a piece's end the tape already sees the next piece's inputs.
                        if (!(jumpAtEnd && target == end) && !signalsAgree(t, whyNot))
                            return std::nullopt;
                        ++next;
                    }
                }
                t = end;
            }
            m_result.statistics.method = QStringLiteral("exact");
            m_result.statistics.linearSolver = QStringLiteral("none");
            m_result.statistics.jacobianEvaluations = 1;
            m_result.statistics.reason = reason();
            return m_result;
        }

        QString reason() const
        {
            QString why = QStringLiteral(
                "linear time-invariant model: exact discretisation x(t + h) = exp(M h) x(t) with the "
                "inputs' generators in M (%1 matrix exponentials, %2 states + %3 generator states)")
                              .arg(m_transitions.size())
                              .arg(m_n)
                              .arg(m_generators.size());
            QStringList interpolated;
            for (const Generator& g : m_generators.generators())
                if (g.kind == Generator::Kind::Interpolated)
                    interpolated << signalName(g.signal);
            if (!interpolated.isEmpty())
                why += QStringLiteral(
                    "; %1 interpolated by degree-%2 polynomials on each step (largest error estimate %3)")
                           .arg(interpolated.join(QStringLiteral(", ")))
                           .arg(m_generators.degree())
                           .arg(m_interpolationError, 0, 'g', 2);
            if (!m_linear.atRest.empty()) {
                QStringList elements;
                for (int k : m_linear.atRest)
                    if (const QString& origin = m_system.states[static_cast<std::size_t>(k)].origin;
                        !elements.contains(origin))
                        elements << origin;
                why += QStringLiteral(
                    "; %1 states held at rest, nonlinear but decoupled by a zero parameter and not moving "
                    "at the start (elements %2)")
                           .arg(m_linear.atRest.size())
                           .arg(elements.join(QStringLiteral(", ")));
            }
            return why;
        }

        const EquationSystem& m_system;
        Tape& m_tape;
        const SimulationRequest& m_request;
        const LinearStructure& m_linear;
        SignalGenerators m_generators;
        int m_n = 0;
        Eigen::MatrixXd m_coupling; // M without the generators' dynamics
        Eigen::VectorXd m_state; // (x, z, 1)
        Eigen::VectorXd m_next; // the state after a step, before it becomes m_state
        Eigen::VectorXd m_gathered, m_product; // scratch of ExactTransition::apply
        Eigen::VectorXd m_signalValues; // scratch of signalsAgree: the generators' outputs
        std::vector<ExactTransition> m_transitions; // exp(M h) for each step length h
        std::vector<double> m_scale; // per signal: largest |w| seen
        double m_interpolationError = 0.0;
        SimulationResult m_result;
    };

} // namespace

ExactAttempt simulateExactLinear(
    const EquationSystem& system, Tape& tape, const SimulationRequest& request, const LinearStructure& linear)
{
    return ExactRun(system, tape, request, linear).run();
}

} // namespace paynter::solve
