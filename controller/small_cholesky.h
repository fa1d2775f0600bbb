// Cholesky factor L (A = L L^T) of a small fixed-size SPD matrix, with forward and backward
// substitution. Eigen's LLT routes matrix right-hand sides through its blocked triangular
// solver, whose packing dominates at 6 and 7 unknowns; these plain loops unroll instead. The
// factor, the substitutions and the solve are checked against Eigen's LLT in
// tests/controller/test_small_cholesky.cc.
#pragma once
#include <cmath>
#include <limits>

#include <Eigen/Core>

// Every loop here runs over a handful of unknowns: fully unrolled, the factorisation's independent
// updates overlap instead of waiting on loop counters.
#define MOCAMAN_UNROLL _Pragma("GCC unroll 8")

namespace mocaman {

template <int N>
class SmallCholesky {
 public:
  using Mat = Eigen::Matrix<double, N, N>;
  // Factors A (only its lower triangle is read). ok() is false if A is not positive definite.
  // As A = U D U^T first (U unit lower): from one column to the next the factorisation waits on
  // one division, not on a square root and a division; L = U D^1/2 follows, its square roots
  // independent of each other.
  explicit SmallCholesky(const Mat& A) {
    double w[N][N];  // w[i][j] = U(i, j) D(j)
    double d[N], d_inv[N];
    MOCAMAN_UNROLL
    for (int j = 0; j < N; ++j) {
      double dj = A(j, j);
      MOCAMAN_UNROLL
      for (int k = 0; k < j; ++k) dj -= w[j][k] * l_[j][k];
      if (!(dj > 0.0)) {  // not positive definite: a solve with this factor gives NaN
        ok_ = false;
        for (double& v : inv_diag_) v = std::numeric_limits<double>::quiet_NaN();
        for (auto& row : l_)
          for (double& v : row) v = std::numeric_limits<double>::quiet_NaN();
        return;
      }
      d[j] = dj;
      d_inv[j] = 1.0 / dj;
      MOCAMAN_UNROLL
      for (int i = j + 1; i < N; ++i) {
        double s = A(i, j);
        MOCAMAN_UNROLL
        for (int k = 0; k < j; ++k) s -= w[i][k] * l_[j][k];
        w[i][j] = s;
        l_[i][j] = s * d_inv[j];  // U(i, j) until scaled below
      }
    }
    MOCAMAN_UNROLL
    for (int j = 0; j < N; ++j) {
      const double root = std::sqrt(d[j]);
      inv_diag_[j] = 1.0 / root;
      l_[j][j] = root;
      MOCAMAN_UNROLL
      for (int i = j + 1; i < N; ++i) l_[i][j] *= root;
    }
  }
  bool ok() const { return ok_; }
  Mat matrixL() const {
    Mat L = Mat::Zero();
    for (int i = 0; i < N; ++i)
      for (int k = 0; k <= i; ++k) L(i, k) = l_[i][k];
    return L;
  }

  // B <- L^-1 B. The columns are worked on in local arrays, side by side: no store can alias
  // the factor, so the compiler keeps them in registers and vectorises across columns.
  template <int C>
  void forwardInPlace(Eigen::Matrix<double, N, C>& B) const {
    double x[N][C];
    load(B, x);
    MOCAMAN_UNROLL
    for (int i = 0; i < N; ++i) {
      MOCAMAN_UNROLL
      for (int k = 0; k < i; ++k) {
        MOCAMAN_UNROLL
        for (int c = 0; c < C; ++c) x[i][c] -= l_[i][k] * x[k][c];
      }
      MOCAMAN_UNROLL
      for (int c = 0; c < C; ++c) x[i][c] *= inv_diag_[i];
    }
    store(x, B);
  }
  // B <- L^-T B.
  template <int C>
  void backwardInPlace(Eigen::Matrix<double, N, C>& B) const {
    double x[N][C];
    load(B, x);
    MOCAMAN_UNROLL
    for (int i = N - 1; i >= 0; --i) {
      MOCAMAN_UNROLL
      for (int k = i + 1; k < N; ++k) {
        MOCAMAN_UNROLL
        for (int c = 0; c < C; ++c) x[i][c] -= l_[k][i] * x[k][c];
      }
      MOCAMAN_UNROLL
      for (int c = 0; c < C; ++c) x[i][c] *= inv_diag_[i];
    }
    store(x, B);
  }
  // A^-1 B.
  template <int C>
  Eigen::Matrix<double, N, C> solve(Eigen::Matrix<double, N, C> B) const {
    forwardInPlace(B);
    backwardInPlace(B);
    return B;
  }

 private:
  template <int C>
  static void load(const Eigen::Matrix<double, N, C>& B, double (&x)[N][C]) {
    for (int i = 0; i < N; ++i)
      for (int c = 0; c < C; ++c) x[i][c] = B(i, c);
  }
  template <int C>
  static void store(const double (&x)[N][C], Eigen::Matrix<double, N, C>& B) {
    for (int i = 0; i < N; ++i)
      for (int c = 0; c < C; ++c) B(i, c) = x[i][c];
  }
  double l_[N][N];  // the lower triangle of L, row by row (the upper one is never read)
  double inv_diag_[N];
  bool ok_ = true;
};

}  // namespace mocaman

#undef MOCAMAN_UNROLL
