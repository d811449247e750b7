#pragma once
// Batch ridge regression, the closed-form solution the RLS readout (rls.h) is tested against:
//
//   W = argmin_W sum_t |W^T x(t) - y(t)|^2 + reg |W|^2 = (X^T X + reg I)^-1 X^T Y
//
// X (T x N) holds the features row by row, Y (T x M) the targets; W is N x M. With reg = delta_c
// this is what RLS with P(0) = I / delta_c and lambda = 1 computes online. Solved by a Cholesky
// (LDL^T) factorization of the N x N normal matrix. No bias is fitted implicitly: append a
// constant feature for one.
#include <Eigen/Dense>

namespace sarnwalk::reservoir {

// W (N x M) from X (T x N) and Y (T x M); throws UserError on mismatched rows, reg < 0 or a
// singular system.
Eigen::MatrixXd RidgeFit(const Eigen::MatrixXd& x, const Eigen::MatrixXd& y, double reg);

// the same solution from sums accumulated sample by sample (no T x N matrix stored).
class RidgeAccumulator {
 public:
  RidgeAccumulator(int inputs, int outputs);
  // adds one sample: features x (N), target y (M).
  void Add(const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::Ref<const Eigen::VectorXd>& y);
  // W (N x M) = (X^T X + reg I)^-1 X^T Y over all samples added; throws UserError as RidgeFit.
  Eigen::MatrixXd Solve(double reg) const;
  long long samples() const { return samples_; }

 private:
  Eigen::MatrixXd xtx_;  // X^T X (N x N), lower triangle maintained
  Eigen::MatrixXd xty_;  // X^T Y (N x M)
  long long samples_ = 0;
};

}  // namespace sarnwalk::reservoir
