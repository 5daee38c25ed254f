#include "core/analysis/hessenberg_response.h"

#include "core/solve/matrix_balance.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace paynter::analysis {

namespace {

    using Complex = std::complex<double>;

    // a / b without libgcc's __divdc3 (a third of the factorisation's time), scaled so that
    // |b|^2 neither overflows nor underflows.
    Complex divide(Complex a, Complex b)
    {
        const double scale = 1.0 / std::max(std::abs(b.real()), std::abs(b.imag()));
        const double br = b.real() * scale, bi = b.imag() * scale;
        const double inverse = scale / (br * br + bi * bi);
        return { (a.real() * br + a.imag() * bi) * inverse, (a.imag() * br - a.real() * bi) * inverse };
    }

    // j w I - T = P L U for an upper Hessenberg T: Gaussian elimination of the one
    // subdiagonal, choosing the larger of the two candidate pivots at each column. U is kept
    // by rows with its real and imaginary parts apart, so the row operations and the dot
    // products of the back substitution run over contiguous doubles.
    // out = m in for a square column-major m, as sums of its columns (contiguous, so they
    // vectorise; Eigen's general product packs its operands first, most of the time here).
    void multiply(const Eigen::MatrixXd& m, const double* in, double* out)
    {
        const Eigen::Index n = m.rows();
        std::fill(out, out + n, 0.0);
        for (Eigen::Index j = 0; j < n; ++j) {
            const double v = in[j];
            const double* column = m.data() + j * n;
            for (Eigen::Index i = 0; i < n; ++i)
                out[i] += column[i] * v;
        }
    }

    class HessenbergLu {
    public:
        HessenbergLu(const HessenbergResponse::RowMajorMatrix& t, double w)
            : m_n(t.rows())
            , m_re(t.data(), t.data() + t.size())
            , m_im(static_cast<std::size_t>(t.size()), 0.0)
            , m_swapped(static_cast<std::size_t>(m_n), false)
            , m_factor(static_cast<std::size_t>(m_n), Complex(0.0))
            , m_inverseDiagonal(static_cast<std::size_t>(m_n))
        {
            for (double& v : m_re)
                v = -v;
            for (Eigen::Index k = 0; k < m_n; ++k)
                m_im[index(k, k)] = w;
            for (Eigen::Index k = 0; k + 1 < m_n; ++k)
                eliminate(k);
            for (Eigen::Index k = 0; k < m_n; ++k)
                m_inverseDiagonal[static_cast<std::size_t>(k)] = divide(1.0, at(k, k));
        }

        // (j w I - T)^-1 (re + j im), in place; n values each.
        void solve(double* re, double* im) const
        {
            for (Eigen::Index k = 0; k + 1 < m_n; ++k) {
                const auto i = static_cast<std::size_t>(k);
                if (m_swapped[i]) {
                    std::swap(re[k], re[k + 1]);
                    std::swap(im[k], im[k + 1]);
                }
                const Complex f = m_factor[i];
                const double r = re[k], m = im[k];
                re[k + 1] -= f.real() * r - f.imag() * m;
                im[k + 1] -= f.real() * m + f.imag() * r;
            }
            for (Eigen::Index k = m_n - 1; k >= 0; --k) {
                const double* ur = &m_re[index(k, 0)];
                const double* ui = &m_im[index(k, 0)];
                double sr = re[k], si = im[k];
                for (Eigen::Index j = k + 1; j < m_n; ++j) {
                    sr -= ur[j] * re[j] - ui[j] * im[j];
                    si -= ur[j] * im[j] + ui[j] * re[j];
                }
                const Complex x = Complex(sr, si) * m_inverseDiagonal[static_cast<std::size_t>(k)];
                re[k] = x.real();
                im[k] = x.imag();
            }
        }

    private:
        std::size_t index(Eigen::Index i, Eigen::Index j) const
        {
            return static_cast<std::size_t>(i * m_n + j);
        }
        Complex at(Eigen::Index i, Eigen::Index j) const { return { m_re[index(i, j)], m_im[index(i, j)] }; }

        void eliminate(Eigen::Index k)
        {
            const auto i = static_cast<std::size_t>(k);
            if (std::norm(at(k + 1, k)) > std::norm(at(k, k))) {
                std::swap_ranges(&m_re[index(k, k)], &m_re[index(k, m_n)], &m_re[index(k + 1, k)]);
                std::swap_ranges(&m_im[index(k, k)], &m_im[index(k, m_n)], &m_im[index(k + 1, k)]);
                m_swapped[i] = true;
            }
            if (at(k + 1, k) == Complex(0.0))
                return;
            const Complex f = divide(at(k + 1, k), at(k, k));
            m_factor[i] = f;
            double* lr = &m_re[index(k + 1, 0)];
            double* li = &m_im[index(k + 1, 0)];
            const double* pr = &m_re[index(k, 0)];
            const double* pi = &m_im[index(k, 0)];
            for (Eigen::Index j = k + 1; j < m_n; ++j) {
                lr[j] -= f.real() * pr[j] - f.imag() * pi[j];
                li[j] -= f.real() * pi[j] + f.imag() * pr[j];
            }
            lr[k] = li[k] = 0.0;
        }

        Eigen::Index m_n;
        std::vector<double> m_re, m_im; // U by rows
        std::vector<bool> m_swapped;
        std::vector<Complex> m_factor;
        std::vector<Complex> m_inverseDiagonal;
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
        m_cq.resize(model.c.rows(), 0);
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
    m_qt = m_q.transpose();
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
    m_cq = m_c * m_q;
}

Eigen::MatrixXcd HessenbergResponse::at(double frequency) const
{
    const Eigen::Index n = m_t.rows();
    const double w = 2.0 * std::numbers::pi * frequency;
    const Complex jw(0.0, w);
    Eigen::MatrixXcd h = m_d.cast<Complex>();
    Eigen::MatrixXcd b = m_b.cast<Complex>();
    Eigen::MatrixXcd qtb = m_qtb.cast<Complex>();
    for (const DerivativeTerm& term : m_terms) {
        const Complex power = std::pow(jw, term.order);
        h += power * term.d.cast<Complex>();
        if (n > 0) {
            b += power * term.b.cast<Complex>();
            qtb += power * term.qtb.cast<Complex>();
        }
    }
    if (n == 0)
        return h;
    const HessenbergLu lu(m_t, w);
    // Real and imaginary parts of each input's column side by side, so that the products
    // with Q are real ones.
    const Eigen::Index inputs = b.cols();
    Eigen::MatrixXd y(n, 2 * inputs);
    for (Eigen::Index c = 0; c < inputs; ++c) {
        y.col(2 * c) = qtb.col(c).real();
        y.col(2 * c + 1) = qtb.col(c).imag();
        lu.solve(y.col(2 * c).data(), y.col(2 * c + 1).data());
    }
    Eigen::MatrixXd x(n, 2 * inputs);
    for (Eigen::Index k = 0; k < 2 * inputs; ++k)
        multiply(m_q, y.col(k).data(), x.col(k).data());
    // One step of refinement: the residual from A' itself (its zeros exact), solved with the
    // same factors. The states x are kept; C' Q y would cancel in the small ones, and the
    // correction is small enough for C' Q to take it.
    Eigen::MatrixXd r(n, 2 * inputs);
    for (Eigen::Index c = 0; c < inputs; ++c)
        for (Eigen::Index i = 0; i < n; ++i) {
            double re = b(i, c).real() + w * x(i, 2 * c + 1), im = b(i, c).imag() - w * x(i, 2 * c);
            for (const Entry& e : m_rows[static_cast<std::size_t>(i)]) {
                re += e.value * x(e.column, 2 * c);
                im += e.value * x(e.column, 2 * c + 1);
            }
            r(i, 2 * c) = re;
            r(i, 2 * c + 1) = im;
        }
    Eigen::MatrixXd correction(n, 2 * inputs);
    for (Eigen::Index k = 0; k < 2 * inputs; ++k)
        multiply(m_qt, r.col(k).data(), correction.col(k).data());
    for (Eigen::Index c = 0; c < inputs; ++c)
        lu.solve(correction.col(2 * c).data(), correction.col(2 * c + 1).data());
    const Eigen::MatrixXd hx = m_c.lazyProduct(x) + m_cq.lazyProduct(correction);
    for (Eigen::Index c = 0; c < inputs; ++c)
        for (Eigen::Index o = 0; o < h.rows(); ++o)
            h(o, c) += Complex(hx(o, 2 * c), hx(o, 2 * c + 1));
    return h;
}

} // namespace paynter::analysis
