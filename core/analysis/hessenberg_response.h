#pragma once
// H(j 2 pi f) = C (j 2 pi f I - A)^-1 B + D at many frequencies. A is reduced once to upper
// Hessenberg form, A = Q T Q^T (orthogonal Q, O(n^3)); then each frequency needs one solve
// with j w I - T, which Gaussian elimination with partial pivoting does in O(n^2) per input
// because only one subdiagonal is non-zero, instead of a dense O(n^3) LU per frequency
// (frequencyResponseAt in linear_model.h, the reference the tests compare with).
//
// The reduction perturbs every entry of A by about eps ||A||, also the zeros that make a
// bond graph a chain; where |H| rolls off far below its peak that perturbation alone is the
// answer's size. So each solve is refined once against A itself (one step of iterative
// refinement, with the residual from A's non-zeros): the result has the per-entry accuracy
// of a dense LU of j w I - A, at O(n^2) per frequency.
#include "core/analysis/linear_model.h"

#include <Eigen/Dense>

#include <vector>

namespace paynter::analysis {

class HessenbergResponse {
public:
    explicit HessenbergResponse(const LinearModel& model);
    // Outputs by inputs, as frequencyResponseAt.
    Eigen::MatrixXcd at(double frequency) const;

    using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

private:
    // All in balanced coordinates (A' = D^-1 A D, B' = D^-1 B, C' = C D), which leave H as it is.
    RowMajorMatrix m_t; // Q^T A' Q, upper Hessenberg
    Eigen::MatrixXd m_q, m_qt; // Q and Q^T, both by columns
    // A' by rows, its non-zeros only, for the residual.
    struct Entry {
        Eigen::Index column;
        double value;
    };
    std::vector<std::vector<Entry>> m_rows;
    Eigen::MatrixXd m_b; // B'
    Eigen::MatrixXd m_qtb; // Q^T B'
    Eigen::MatrixXd m_c; // C'
    Eigen::MatrixXd m_cq; // C' Q
    Eigen::MatrixXd m_d;
    // Derivative causality at an input (LinearModel::inputDerivatives): (j w)^order times
    // these add to B' (and Q^T B') and to D.
    struct DerivativeTerm {
        int order = 1;
        Eigen::MatrixXd b, qtb, d;
    };
    std::vector<DerivativeTerm> m_terms;
};

} // namespace paynter::analysis
