#include "core/solve/signal_generators.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace paynter::solve {

namespace {

    using equations::SourceSignal;
    using Shape = SourceSignal::Shape;

    constexpr double kTwoPi = 2.0 * std::numbers::pi;
    // The interpolated steps: at most this many radians of the fastest source per step, and
    // the bound 2 (w h / 4)^(p+1) / (p+1)! on the Chebyshev interpolation error of a sine.
    constexpr double kRadiansPerStep = 1.5;
    constexpr double kInterpolationBound = 1e-14;
    constexpr int kMinDegree = 4;
    constexpr int kMaxDegree = 14;
    constexpr int kDegreeWithoutFrequency = 8; // state-free signals made of lines and steps

    double binomial(int n, int k)
    {
        double r = 1.0;
        for (int i = 1; i <= k; ++i)
            r = r * (n - k + i) / i;
        return r;
    }

    const SourceSignal* sourceOf(const equations::EquationSystem& system, int variable)
    {
        for (const auto& s : system.sources)
            if (s.variable == variable)
                return &s;
        return nullptr;
    }

} // namespace

SignalGenerators::SignalGenerators(const equations::EquationSystem& system, const equations::Tape& tape,
    const std::vector<int>& signals, double timeStep)
    : m_system(system)
    , m_derivative(static_cast<std::size_t>(tape.stateCount()))
{
    chooseDegree(tape, timeStep);
    for (std::size_t j = 0; j < signals.size(); ++j) {
        Generator g;
        g.signal = static_cast<int>(j);
        g.variable = signals[j];
        g.offset = m_size;
        g.source = sourceOf(system, signals[j]);
        const auto p
            = [&](int i) { return tape.parameter(g.source->parameters[static_cast<std::size_t>(i)]); };
        if (signals[j] == system.timeVariable) {
            g.kind = Generator::Kind::Line;
        } else if (g.source && g.source->shape == Shape::Chirp && p(0) == 0.0 && p(1) == 0.0) {
            g.kind = Generator::Kind::Constant; // switched off (offset and amplitude 0): zero
        } else if (!g.source || g.source->shape == Shape::Chirp) {
            g.kind = Generator::Kind::Interpolated;
            g.source = nullptr;
        } else {
            switch (g.source->shape) {
            case Shape::Step:
                g.kind = Generator::Kind::Constant;
                break;
            case Shape::Ramp:
            case Shape::Table:
                g.kind = Generator::Kind::Line;
                break;
            case Shape::Sine:
                g.kind = Generator::Kind::Sine;
                g.omega = kTwoPi * p(2);
                break;
            case Shape::CycloidalStep:
                g.kind = Generator::Kind::Cycloid;
                g.omega = kTwoPi / p(1);
                break;
            case Shape::Chirp:
                break; // handled above
            }
        }
        switch (g.kind) {
        case Generator::Kind::Constant:
            g.size = 1;
            break;
        case Generator::Kind::Line:
            g.size = 2;
            break;
        case Generator::Kind::Sine:
            g.size = 3;
            break;
        case Generator::Kind::Cycloid:
            g.size = 4;
            break;
        case Generator::Kind::Interpolated:
            g.size = m_degree + 1;
            break;
        }
        m_size += g.size;
        m_generators.push_back(g);
    }
    m_output = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(signals.size()), m_size);
    m_fixedDynamics = Eigen::MatrixXd::Zero(m_size, m_size);
    for (const Generator& g : m_generators) {
        const int o = g.offset;
        const auto p
            = [&](int i) { return tape.parameter(g.source->parameters[static_cast<std::size_t>(i)]); };
        switch (g.kind) {
        case Generator::Kind::Constant:
        case Generator::Kind::Interpolated:
            m_output(g.signal, o) = 1.0;
            break;
        case Generator::Kind::Line: // (value, slope)
            m_output(g.signal, o) = 1.0;
            m_fixedDynamics(o, o + 1) = 1.0;
            break;
        case Generator::Kind::Sine: // (1, sin, cos) of omega t + phase
            m_output(g.signal, o) = p(0);
            m_output(g.signal, o + 1) = p(1);
            m_fixedDynamics(o + 1, o + 2) = g.omega;
            m_fixedDynamics(o + 2, o + 1) = -g.omega;
            break;
        case Generator::Kind::Cycloid: // (line value, line slope, sin, cos): U0 (t/tr - sin(2 pi t/tr) / 2
                                       // pi)
            m_output(g.signal, o) = 1.0;
            m_output(g.signal, o + 2) = -p(0) / kTwoPi;
            m_fixedDynamics(o, o + 1) = 1.0;
            m_fixedDynamics(o + 2, o + 3) = g.omega;
            m_fixedDynamics(o + 3, o + 2) = -g.omega;
            break;
        }
    }
    m_scale.assign(signals.size(), 0.0);
    m_interpolates = std::any_of(m_generators.begin(), m_generators.end(),
        [](const Generator& g) { return g.kind == Generator::Kind::Interpolated; });
    if (!m_interpolates)
        m_longestStep = std::numeric_limits<double>::infinity();
}

void SignalGenerators::chooseDegree(const equations::Tape& tape, double timeStep)
{
    // The fastest oscillation any source makes bounds every derivative of a state-free
    // signal built from the sources (a chirp, a gated chirp).
    double omega = 0.0;
    for (const auto& s : m_system.sources) {
        const auto p = [&](int i) { return tape.parameter(s.parameters[static_cast<std::size_t>(i)]); };
        if (s.shape == Shape::Sine)
            omega = std::max(omega, kTwoPi * std::abs(p(2)));
        else if (s.shape == Shape::Chirp)
            omega = std::max(omega, kTwoPi * std::max(std::abs(p(2)), std::abs(p(3))));
    }
    m_longestStep = omega > 0.0 ? kRadiansPerStep / omega : std::numeric_limits<double>::infinity();
    m_degree = kDegreeWithoutFrequency;
    if (omega > 0.0) {
        const double x = omega * std::min(timeStep, m_longestStep) / 4.0;
        m_degree = kMaxDegree;
        double term = 2.0 * x / 1.0; // 2 x^(p+1) / (p+1)! for p = 0
        for (int p = 1; p <= kMaxDegree; ++p) {
            term *= x / (p + 1);
            if (p >= kMinDegree && term <= kInterpolationBound) {
                m_degree = p;
                break;
            }
        }
    }
    // Nodes sigma_i = -cos(pi i / p) on [-1, 1]; coefficients in sigma, then the Taylor
    // coefficients at sigma = -1 (the step's start), which are the generator's state.
    const int p = m_degree;
    m_nodes.resize(static_cast<std::size_t>(p + 1));
    Eigen::MatrixXd vandermonde(p + 1, p + 1);
    for (int i = 0; i <= p; ++i) {
        const double sigma = -std::cos(std::numbers::pi * i / p);
        m_nodes[static_cast<std::size_t>(i)] = (1.0 + sigma) / 2.0;
        for (int k = 0; k <= p; ++k)
            vandermonde(i, k) = std::pow(sigma, k);
    }
    const Eigen::MatrixXd inverse = vandermonde.fullPivLu().inverse();
    Eigen::MatrixXd shift = Eigen::MatrixXd::Zero(p + 1, p + 1);
    for (int k = 0; k <= p; ++k)
        for (int j = k; j <= p; ++j)
            shift(k, j) = binomial(j, k) * (((j - k) % 2) != 0 ? -1.0 : 1.0);
    m_nodesToState = shift * inverse;
    const double check = (-1.0 - std::cos(std::numbers::pi / p)) / 2.0; // between the first two nodes
    m_checkNode = (1.0 + check) / 2.0;
    Eigen::RowVectorXd powers(p + 1);
    for (int k = 0; k <= p; ++k)
        powers[k] = std::pow(check, k);
    m_checkRow = powers * inverse;
}

Eigen::MatrixXd SignalGenerators::dynamics(double h) const
{
    Eigen::MatrixXd g = m_fixedDynamics;
    for (const Generator& gen : m_generators)
        if (gen.kind == Generator::Kind::Interpolated)
            for (int k = 0; k + 1 < gen.size; ++k)
                g(gen.offset + k, gen.offset + k + 1) = (k + 1) / (h / 2.0);
    return g;
}

void SignalGenerators::startPiece(const equations::Tape& tape, double start, double inside, double* z) const
{
    for (const Generator& g : m_generators) {
        double* s = z + g.offset;
        if (g.kind == Generator::Kind::Interpolated)
            continue;
        if (!g.source) { // time itself
            s[0] = start;
            s[1] = 1.0;
            continue;
        }
        const auto p
            = [&](int i) { return tape.parameter(g.source->parameters[static_cast<std::size_t>(i)]); };
        switch (g.source->shape) {
        case Shape::Step: // initial, amplitude, time
            s[0] = inside >= p(2) ? p(1) : p(0);
            break;
        case Shape::Ramp: // initial, slope, time
            s[0] = inside >= p(2) ? p(0) + p(1) * (start - p(2)) : p(0);
            s[1] = inside >= p(2) ? p(1) : 0.0;
            break;
        case Shape::Table: {
            const auto& table = m_system.tables[static_cast<std::size_t>(g.source->table)];
            const auto& x = table.x;
            const auto& y = table.y;
            if (x.size() == 1 || inside <= x.front()) {
                s[0] = y.front();
                s[1] = 0.0;
            } else if (inside >= x.back()) {
                s[0] = y.back();
                s[1] = 0.0;
            } else {
                const std::size_t i
                    = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), inside) - x.begin()) - 1;
                const double slope = (y[i + 1] - y[i]) / (x[i + 1] - x[i]);
                s[0] = y[i] + slope * (start - x[i]);
                s[1] = slope;
            }
            break;
        }
        case Shape::Sine: // offset, amplitude, frequency, phase
            s[0] = 1.0;
            s[1] = std::sin(g.omega * start + p(3));
            s[2] = std::cos(g.omega * start + p(3));
            break;
        case Shape::CycloidalStep: { // amplitude, rise_time
            const double amplitude = p(0);
            const double rise = p(1);
            const bool rising = inside > 0.0 && inside <= rise;
            s[0] = inside <= 0.0 ? 0.0 : rising ? amplitude * start / rise : amplitude;
            s[1] = rising ? amplitude / rise : 0.0;
            s[2] = rising ? std::sin(g.omega * start) : 0.0;
            s[3] = rising ? std::cos(g.omega * start) : 0.0;
            break;
        }
        case Shape::Chirp: // only a chirp switched off has an exact generator
            s[0] = 0.0;
            break;
        }
    }
}

bool SignalGenerators::interpolate(equations::Tape& tape, const double* state, double start, double h,
    bool endInside, double* z, double& error, long& evaluations)
{
    const int p = m_degree;
    const std::size_t count = m_generators.size();
    m_values.assign(static_cast<std::size_t>(p + 2) * count, 0.0);
    const auto evaluateAt = [&](double t, int row) {
        if (!tape.derivatives(t, state, m_derivative.data()))
            return false;
        ++evaluations;
        for (std::size_t j = 0; j < count; ++j)
            if (m_generators[j].kind == Generator::Kind::Interpolated)
                m_values[static_cast<std::size_t>(row) * count + j] = tape.value(m_generators[j].variable);
        return true;
    };
    for (int i = 0; i <= p; ++i) {
        double t = start + h * m_nodes[static_cast<std::size_t>(i)];
        if (i == p)
            t = endInside ? std::nextafter(start + h, start) : start + h;
        if (!evaluateAt(t, i))
            return false;
    }
    if (!evaluateAt(start + h * m_checkNode, p + 1))
        return false;
    error = 0.0;
    Eigen::VectorXd values(p + 1);
    for (std::size_t j = 0; j < count; ++j) {
        const Generator& g = m_generators[j];
        if (g.kind != Generator::Kind::Interpolated)
            continue;
        for (int i = 0; i <= p; ++i) {
            values[i] = m_values[static_cast<std::size_t>(i) * count + j];
            m_scale[j] = std::max(m_scale[j], std::abs(values[i]));
        }
        Eigen::Map<Eigen::VectorXd>(z + g.offset, p + 1) = m_nodesToState * values;
        const double checked = m_values[static_cast<std::size_t>(p + 1) * count + j];
        const double deviation = std::abs(m_checkRow.dot(values) - checked);
        if (deviation > 0.0)
            error = std::max(error, deviation / std::max(m_scale[j], std::numeric_limits<double>::min()));
    }
    return true;
}

std::vector<double> SignalGenerators::extraBreakpoints(const equations::Tape& tape) const
{
    std::vector<double> times;
    for (const auto& s : m_system.sources) {
        const auto p = [&](int i) { return tape.parameter(s.parameters[static_cast<std::size_t>(i)]); };
        switch (s.shape) {
        case Shape::Step:
        case Shape::Ramp:
            times.push_back(p(2));
            break;
        case Shape::CycloidalStep:
            times.push_back(0.0);
            times.push_back(p(1));
            break;
        case Shape::Chirp: // the frequency stops changing: a kink in the phase
            times.push_back(p(4));
            break;
        case Shape::Table:
            times.insert(times.end(), m_system.tables[static_cast<std::size_t>(s.table)].x.begin(),
                m_system.tables[static_cast<std::size_t>(s.table)].x.end());
            break;
        case Shape::Sine:
            break;
        }
    }
    return times;
}

} // namespace paynter::solve
