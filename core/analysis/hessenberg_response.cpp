#include "core/analysis/hessenberg_response.h"

#include "core/solve/matrix_balance.h"

#include <cmath>
#include <numbers>
#include <utility>

namespace paynter::analysis {

namespace {

    using Complex = std::complex<double>;

    // j w I - T = P L U for an upper Hessenberg T: Gaussian elimination of the one
    // subdiagonal, choosing the larger of the two candidate pivots at each column.
    class HessenbergLu {
    public:
        HessenbergLu(const HessenbergResponse::RowMajorMatrix& t, Complex jw)
            : m_u(-t.cast<Complex>())
            , m_swapped(static_cast<std::size_t>(t.rows()), false)
            , m_factor(static_cast<std::size_t>(t.rows()), Complex(0.0))
        {
            const Eigen::Index n = m_u.rows();
            m_u.diagonal().array() += jw;
            for (Eigen::Index k = 0; k + 1 < n; ++k) {
                const auto at = static_cast<std::size_t>(k);
                if (std::abs(m_u(k + 1, k)) > std::abs(m_u(k, k))) {
                    m_u.row(k).tail(n - k).swap(m_u.row(k + 1).tail(n - k));
                    m_swapped[at] = true;
                }
                if (m_u(k + 1, k) == Complex(0.0))
                    continue;
                m_factor[at] = m_u(k + 1, k) / m_u(k, k);
                m_u.row(k + 1).tail(n - k - 1) -= m_factor[at] * m_u.row(k).tail(n - k - 1);
                m_u(k + 1, k) = 0.0;
            }
        }

        // (j w I - T)^-1 x, in place.
        void solve(Eigen::MatrixXcd& x) const
        {
            const Eigen::Index n = m_u.rows();
            for (Eigen::Index k = 0; k + 1 < n; ++k) {
                const auto at = static_cast<std::size_t>(k);
                if (m_swapped[at])
                    x.row(k).swap(x.row(k + 1));
                if (m_factor[at] != Complex(0.0))
                    x.row(k + 1) -= m_factor[at] * x.row(k);
            }
            m_u.triangularView<Eigen::Upper>().solveInPlace(x);
        }

    private:
        Eigen::Matrix<Complex, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> m_u;
        std::vector<bool> m_swapped;
        std::vector<Complex> m_factor;
    };

} // namespace

HessenbergResponse::HessenbergResponse(const LinearModel& model)
    : m_d(model.d)
{
    const Eigen::Index n = model.a.rows();
    for (const InputDerivativeTerm& term : model.inputDerivatives)
        m_terms.push_back({ term.order, term.b, {}, term.d });
    if (n == 0) {
        m_b.resize(0, model.b.cols());
        m_qtb.resize(0, model.b.cols());
        m_c.resize(model.c.rows(), 0);
        return;
    }
    // Balanced first: the flagship's A in SI units is graded, and the reduction's rounding,
    // eps ||A||, would otherwise swamp its small entries (2.5e-9 relative to the dense solve
    // instead of 1e-13, relative to the peak), and the refinement would need more steps.
    const Eigen::VectorXd d = solve::balancingScales(model.a);
    const Eigen::MatrixXd a = d.cwiseInverse().asDiagonal() * model.a * d.asDiagonal();
    m_rows.resize(static_cast<std::size_t>(n));
    for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = 0; j < n; ++j)
            if (a(i, j) != 0.0)
                m_rows[static_cast<std::size_t>(i)].push_back({ j, a(i, j) });
    const Eigen::HessenbergDecomposition<Eigen::MatrixXd> hessenberg(a);
    m_q = hessenberg.matrixQ();
    m_t = hessenberg.matrixH();
    // Eigen leaves round-off below the subdiagonal; the solve assumes exact zeros.
    for (Eigen::Index j = 0; j < n; ++j)
        for (Eigen::Index i = j + 2; i < n; ++i)
            m_t(i, j) = 0.0;
    m_b = d.cwiseInverse().asDiagonal() * model.b;
    m_qtb = m_q.transpose() * m_b;
    for (DerivativeTerm& term : m_terms) {
        term.b = d.cwiseInverse().asDiagonal() * term.b;
        term.qtb = m_q.transpose() * term.b;
    }
    m_c = model.c * d.asDiagonal();
}

Eigen::MatrixXcd HessenbergResponse::at(double frequency) const
{
    const Eigen::Index n = m_t.rows();
    const Complex jw(0.0, 2.0 * std::numbers::pi * frequency);
    Eigen::MatrixXcd h = m_d.cast<Complex>();
    Eigen::MatrixXcd b = m_b.cast<Complex>();
    Eigen::MatrixXcd y = m_qtb.cast<Complex>();
    for (const DerivativeTerm& term : m_terms) {
        const Complex power = std::pow(jw, term.order);
        h += power * term.d.cast<Complex>();
        if (n > 0) {
            b += power * term.b.cast<Complex>();
            y += power * term.qtb.cast<Complex>();
        }
    }
    if (n == 0)
        return h;
    const HessenbergLu lu(m_t, jw);
    lu.solve(y);
    Eigen::MatrixXcd x = m_q * y;
    // One step of refinement: the residual from A' itself (its zeros exact), solved with the
    // same factors. x is kept as a vector of states; C' Q y would cancel in the small ones.
    Eigen::MatrixXcd r = b - jw * x;
    for (Eigen::Index i = 0; i < n; ++i)
        for (const Entry& e : m_rows[static_cast<std::size_t>(i)])
            r.row(i) += e.value * x.row(e.column);
    Eigen::MatrixXcd correction = m_q.transpose() * r;
    lu.solve(correction);
    x += m_q * correction;
    h += m_c * x;
    return h;
}

} // namespace paynter::analysis
