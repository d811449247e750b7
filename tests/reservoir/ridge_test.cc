#include "sarnwalk/reservoir/ridge.h"

#include <gtest/gtest.h>

#include "sarnwalk/common/error.h"
#include "sarnwalk/common/rng.h"

namespace sarnwalk::reservoir {
namespace {

TEST(RidgeTest, ClosedFormTwoByTwo) {
  // X = [1 0; 0 2; 1 1], y = [1; 2; 3], reg 1:
  // X^T X + I = [3 1; 1 6], X^T y = [4; 7] -> w = [17; 17] / 17 = [1; 1]
  Eigen::MatrixXd x(3, 2), y(3, 1);
  x << 1, 0, 0, 2, 1, 1;
  y << 1, 2, 3;
  const Eigen::MatrixXd w = RidgeFit(x, y, 1.0);
  EXPECT_NEAR(w(0, 0), 1.0, 1e-14);
  EXPECT_NEAR(w(1, 0), 1.0, 1e-14);
}

TEST(RidgeTest, AccumulatorEqualsBatch) {
  Rng rng(4);
  Eigen::MatrixXd x(300, 8), y(300, 2);
  for (int t = 0; t < 300; ++t) {
    for (int i = 0; i < 8; ++i) x(t, i) = rng.Normal();
    y(t, 0) = rng.Normal();
    y(t, 1) = x(t, 2) - 0.5 * x(t, 7);
  }
  RidgeAccumulator acc(8, 2);
  for (int t = 0; t < 300; ++t) acc.Add(x.row(t).transpose(), y.row(t).transpose());
  EXPECT_EQ(acc.samples(), 300);
  const Eigen::MatrixXd a = acc.Solve(1e-3), b = RidgeFit(x, y, 1e-3);
  EXPECT_LT((a - b).norm() / b.norm(), 1e-12);
  EXPECT_NEAR(b(2, 1), 1.0, 1e-4);
  EXPECT_NEAR(b(7, 1), -0.5, 1e-4);
}

TEST(RidgeTest, BadInputIsUserError) {
  EXPECT_THROW(RidgeFit(Eigen::MatrixXd::Ones(3, 2), Eigen::MatrixXd::Ones(4, 1), 0.1), UserError);
  EXPECT_THROW(RidgeFit(Eigen::MatrixXd::Ones(3, 2), Eigen::MatrixXd::Ones(3, 1), -1.0), UserError);
  // rank-deficient without regularization
  EXPECT_THROW(RidgeFit(Eigen::MatrixXd::Ones(3, 2), Eigen::MatrixXd::Ones(3, 1), 0.0), UserError);
}

}  // namespace
}  // namespace sarnwalk::reservoir
