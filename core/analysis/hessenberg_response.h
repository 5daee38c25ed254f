#pragma once
// H(j 2 pi f) = C (j 2 pi f I - A)^-1 B + D at many frequencies. A is reduced once to upper
// Hessenberg form, A = Q T Q^T (orthogonal Q, O(n^3)); then each frequency needs one solve
// with j w I - T, which Gaussian elimination with partial pivoting does in O(n^2) per input
// because only one subdiagonal is non-zero, instead of a dense O(n^3) LU per frequency
// (frequencyResponseAt in linear_model.h, the reference the tests compare with).
#include "core/analysis/linear_model.h"

#include <Eigen/Dense>

#include <vector>

namespace paynter::analysis {

class HessenbergResponse {
public:
    explicit HessenbergResponse(const LinearModel& model);
    // Outputs by inputs, as frequencyResponseAt.
    Eigen::MatrixXcd at(double frequency) const;

private:
    Eigen::MatrixXd m_t; // Q^T A Q, upper Hessenberg
    Eigen::MatrixXd m_qtb; // Q^T B
    Eigen::MatrixXd m_cq; // C Q
    Eigen::MatrixXd m_d;
    // Derivative causality at an input (LinearModel::inputDerivatives): (j w)^order times
    // these add to Q^T B and to D.
    struct DerivativeTerm {
        int order = 1;
        Eigen::MatrixXd qtb, d;
    };
    std::vector<DerivativeTerm> m_terms;
};

} // namespace paynter::analysis
