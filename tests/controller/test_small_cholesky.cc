// SmallCholesky against Eigen's LLT on random SPD matrices: the factor, the two substitutions and
// the solve; a matrix that is not positive definite is reported, not factored.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <cmath>
#include <random>

#include "controller/small_cholesky.h"

namespace mocaman {
namespace {

template <int N>
Eigen::Matrix<double, N, N> randomSpd(std::mt19937& rng, double condition) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Matrix<double, N, N> A;
  for (int i = 0; i < N * N; ++i) A.data()[i] = u(rng);
  // Q diag Q^T with eigenvalues from 1 to `condition`.
  const Eigen::HouseholderQR<Eigen::Matrix<double, N, N>> qr(A);
  const Eigen::Matrix<double, N, N> Q = qr.householderQ();
  Eigen::Matrix<double, N, 1> ev;
  for (int i = 0; i < N; ++i) ev(i) = std::pow(condition, static_cast<double>(i) / (N - 1));
  return Q * ev.asDiagonal() * Q.transpose();
}

template <int N>
void checkAgainstEigen(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double condition : {1.0, 1e3, 1e8}) {
    const Eigen::Matrix<double, N, N> A = randomSpd<N>(rng, condition);
    Eigen::Matrix<double, N, 3> B;
    for (int i = 0; i < 3 * N; ++i) B.data()[i] = u(rng);
    const SmallCholesky<N> ours(A);
    const Eigen::LLT<Eigen::Matrix<double, N, N>> ref(A);
    ASSERT_TRUE(ours.ok());
    const Eigen::Matrix<double, N, N> L = ref.matrixL();
    EXPECT_LT((ours.matrixL() - L).norm(), 1e-13 * condition * L.norm());  // forward error ~ cond eps
    Eigen::Matrix<double, N, 3> Y = B;
    ours.forwardInPlace(Y);
    EXPECT_LT((L * Y - B).norm(), 1e-12 * B.norm() * condition);
    Eigen::Matrix<double, N, 3> Z = B;
    ours.backwardInPlace(Z);
    EXPECT_LT((L.transpose() * Z - B).norm(), 1e-12 * B.norm() * condition);
    const Eigen::Matrix<double, N, 3> X = ours.solve(B), Xref = ref.solve(B);
    EXPECT_LT((X - Xref).norm(), 1e-12 * Xref.norm() * condition);
  }
}

TEST(SmallCholesky, EqualsEigensLltOnRandomSpdMatrices) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 50; ++trial) {
    checkAgainstEigen<6>(rng);
    checkAgainstEigen<7>(rng);
  }
}

TEST(SmallCholesky, ReportsAMatrixThatIsNotPositiveDefinite) {
  Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Identity();
  A(4, 4) = -1e-9;
  EXPECT_FALSE(SmallCholesky<6>(A).ok());
  A(4, 4) = std::nan("");
  EXPECT_FALSE(SmallCholesky<6>(A).ok());
  A(4, 4) = 0.0;
  EXPECT_FALSE(SmallCholesky<6>(A).ok());
  A(4, 4) = 1e-9;
  EXPECT_TRUE(SmallCholesky<6>(A).ok());
}

}  // namespace
}  // namespace mocaman
