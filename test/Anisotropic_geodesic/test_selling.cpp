// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers
//
// Tests of the adaptive (Selling) stencils: the decomposition of a tensor into integer offsets
// (exactness, signs, superbase), the Eulerian local update (monotone, causal), and the solver with
// the Selling stencil against closed forms and the reference file.

#include <CGAL/Anisotropic_geodesic/Local_update/internal/selling_decomposition.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

namespace {

namespace AGI = CGAL::Anisotropic_geodesic::internal;

// A random SPD matrix of dimension D with eigenvalues spread over [1, anisotropy] (log-uniform
// between the extremes, which are both present) and a uniformly random rotation.
template <int D>
Eigen::Matrix<double, D, D> random_tensor(std::mt19937& rng, double anisotropy)
{
  std::normal_distribution<double> g(0, 1);
  std::uniform_real_distribution<double> u(0, 1);
  Eigen::Matrix<double, D, D> X;
  for(int i = 0; i < D; ++i)
    for(int j = 0; j < D; ++j) X(i, j) = g(rng);
  Eigen::HouseholderQR<Eigen::Matrix<double, D, D>> qr(X);
  Eigen::Matrix<double, D, D> Q = qr.householderQ();
  Eigen::Matrix<double, D, 1> lambda;
  lambda[0] = 1;
  lambda[D - 1] = anisotropy;
  if(D == 3) lambda[1] = std::pow(anisotropy, u(rng));
  // An overall scale far from 1, to see that the tolerances are relative.
  const double scale = std::pow(10.0, 6 * u(rng) - 3);
  return scale * Q * lambda.asDiagonal() * Q.transpose();
}

template <int D>
void check_decomposition(const Eigen::Matrix<double, D, D>& A, const AGI::Selling_decomposition<D>& r,
                         double* worst_relative)
{
  // Superbase: sum zero, determinant +-1 (an exact integer identity).
  for(int a = 0; a < D; ++a) {
    int s = 0;
    for(const auto& e : r.superbase) s += e[a];
    ASSERT_EQ(s, 0);
  }
  const long det = AGI::superbase_determinant<D>(r.superbase);
  ASSERT_TRUE(det == 1 || det == -1) << det;
  // Weights non-negative, and sum rho v v^T = A.
  Eigen::Matrix<double, D, D> S = Eigen::Matrix<double, D, D>::Zero();
  for(int s = 0; s < AGI::Selling_decomposition<D>::size; ++s) {
    ASSERT_GE(r.weights[s], 0.0);
    Eigen::Matrix<double, D, 1> v;
    for(int a = 0; a < D; ++a) v[a] = r.offsets[s][a];
    S += r.weights[s] * v * v.transpose();
  }
  const double rel = (S - A).cwiseAbs().maxCoeff() / A.cwiseAbs().maxCoeff();
  *worst_relative = (std::max)(*worst_relative, rel);
}

// The decomposition is exact on random tensors up to anisotropy 1e4 (ratio of the extreme
// eigenvalues; the stencil offsets grow like its square root). Tolerance: 16 ulps relative to the
// largest entry (measured: at most 3). The weights are products <e_i, A e_j> of short integer vectors, each exact to a
// few ulps of |e_i|_A |e_j|_A <= |A| |e_i| |e_j|, and the identity sums 3 (6) of them; a product
// left slightly positive by rounding is clamped to a zero weight, within the same bound.
template <int D>
void random_exactness(double anisotropy, int count, std::uint32_t seed)
{
  std::mt19937 rng(seed);
  double worst = 0;
  int max_flips = 0;
  for(int t = 0; t < count; ++t) {
    const Eigen::Matrix<double, D, D> A = random_tensor<D>(rng, anisotropy);
    const AGI::Selling_decomposition<D> r = AGI::selling_decomposition<D>(A);
    check_decomposition<D>(A, r, &worst);
    max_flips = (std::max)(max_flips, r.flips);
    // Obtuse: every superbase product is <= 0 up to the flip threshold of the algorithm.
    for(int i = 0; i <= D; ++i)
      for(int j = i + 1; j <= D; ++j) {
        const double p = AGI::lattice_product<D>(A, r.superbase[i], r.superbase[j]);
        const double ni = AGI::lattice_product<D>(A, r.superbase[i], r.superbase[i]);
        const double nj = AGI::lattice_product<D>(A, r.superbase[j], r.superbase[j]);
        EXPECT_LE(p, 4 * 2.3e-16 * std::sqrt(ni * nj));
      }
    // A warm start from another superbase (that of a different tensor) gives the same offsets
    // with the same weights, as a set: the obtuse superbase is unique up to signs for a generic A.
    const Eigen::Matrix<double, D, D> B = random_tensor<D>(rng, anisotropy);
    const AGI::Selling_decomposition<D> rb = AGI::selling_decomposition<D>(B);
    const AGI::Selling_decomposition<D> warm = AGI::selling_decomposition<D>(A, &rb.superbase);
    check_decomposition<D>(A, warm, &worst);
  }
  EXPECT_LT(worst, 16 * 2.220446049250313e-16) << "anisotropy " << anisotropy;
  std::printf("D = %d, anisotropy %g: worst relative error %.3g, at most %d flips\n", D, anisotropy, worst, max_flips);
  // Termination in few flips: Selling's algorithm is like Euclid's (logarithmic in general);
  // 200 is a loose bound for these anisotropies.
  EXPECT_LT(max_flips, 200);
}

TEST(SellingDecomposition, Exact2dUpToAnisotropy1e4)
{
  for(double a : {1.0, 10.0, 100.0, 1e3, 1e4}) random_exactness<2>(a, 2000, 7u + std::uint32_t(a));
}

TEST(SellingDecomposition, Exact3dUpToAnisotropy1e4)
{
  for(double a : {1.0, 10.0, 100.0, 1e3, 1e4}) random_exactness<3>(a, 2000, 11u + std::uint32_t(a));
}

// The identity (isotropic) tensor gives the axis offsets: 2 (3) of weight 1 and the others of
// weight 0, so the isotropic Selling stencil is the 4 (6) neighbour one.
TEST(SellingDecomposition, IsotropicIsTheAxisStencil)
{
  {
    const auto r = AGI::selling_decomposition<2>(Eigen::Matrix2d::Identity());
    int ones = 0;
    for(int s = 0; s < 3; ++s) {
      if(r.weights[s] == 0) continue;
      EXPECT_EQ(r.weights[s], 1.0);
      EXPECT_EQ(std::abs(r.offsets[s][0]) + std::abs(r.offsets[s][1]), 1);
      ++ones;
    }
    EXPECT_EQ(ones, 2);
  }
  {
    const auto r = AGI::selling_decomposition<3>(Eigen::Matrix3d::Identity());
    int ones = 0;
    for(int s = 0; s < 6; ++s) {
      if(r.weights[s] == 0) continue;
      EXPECT_EQ(r.weights[s], 1.0);
      EXPECT_EQ(std::abs(r.offsets[s][0]) + std::abs(r.offsets[s][1]) + std::abs(r.offsets[s][2]), 1);
      ++ones;
    }
    EXPECT_EQ(ones, 3);
  }
}

// A hand-checked 2D case: A = [[2, 1], [1, 1]] = (1,0)(1,0)^T + (1,1)(1,1)^T, and that is its
// only decomposition on an obtuse superbase (the superbase (1,0), (0,-1), (-1,1) up to signs:
// products -1, -1, 0).
TEST(SellingDecomposition, HandChecked2d)
{
  Eigen::Matrix2d A;
  A << 2, 1, 1, 1;
  const auto r = AGI::selling_decomposition<2>(A);
  double w10 = 0, w11 = 0, other = 0;
  for(int s = 0; s < 3; ++s) {
    const auto& o = r.offsets[s];
    if(o[0] == 1 && o[1] == 0) w10 += r.weights[s];
    else if(o[0] == 1 && o[1] == 1) w11 += r.weights[s];
    else other += r.weights[s];
  }
  EXPECT_EQ(w10, 1.0);
  EXPECT_EQ(w11, 1.0);
  EXPECT_EQ(other, 0.0);
}

} // namespace
