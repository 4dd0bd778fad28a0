// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_LOCAL_UPDATE_INTERNAL_SELLING_DECOMPOSITION_H
#define CGAL_ANISOTROPIC_GEODESIC_LOCAL_UPDATE_INTERNAL_SELLING_DECOMPOSITION_H

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>

namespace CGAL {
namespace Anisotropic_geodesic {
namespace internal {

// Selling's decomposition of a symmetric positive definite D x D matrix (D = 2 or 3)
// (Selling 1874; Conway and Sloane 1992; Mirebeau, "Anisotropic fast-marching on cartesian grids
// using lattice basis reduction", SINUM 2014, and "Fast-marching methods for curvature penalized
// shortest paths", 2018, appendix):
//
//   A *superbase* of Z^D is a family (e_0, ..., e_D) of integer vectors with e_0 + ... + e_D = 0
//   and |det(e_1, ..., e_D)| = 1. It is *obtuse* for the matrix A if <e_i, A e_j> <= 0 for all
//   i != j. For an obtuse superbase
//     2D:  A = - sum_{i<j} <e_i, A e_j> v_k v_k^T,  v_k = e_k rotated by 90 degrees, {i,j,k} = {0,1,2}
//     3D:  A = - sum_{i<j} <e_i, A e_j> v_ij v_ij^T, v_ij = e_k x e_l,           {i,j,k,l} = {0,1,2,3}
//   that is A = sum_s rho_s v_s v_s^T with weights rho_s >= 0 and integer offsets v_s: 3 in 2D, 6 in 3D.
//
//   Selling's algorithm finds an obtuse superbase: while some <e_i, A e_j> > 0, flip
//     2D:  (e_i, e_j, e_k) <- (-e_i, e_j, e_i - e_j)
//     3D:  (e_i, e_j, e_k, e_l) <- (-e_i, e_j, e_k + e_i, e_l + e_i).
//   Both keep a superbase and lower the energy sum_i <e_i, A e_i> by 4 <e_i, A e_j> (2D) or
//   2 <e_i, A e_j> (3D), which is bounded below on the integer lattice: the loop ends. The number of
//   flips grows with the anisotropy (like the steps of Euclid's algorithm); a warm start from the
//   superbase of a nearby tensor usually needs none.
//
// Rounding: the scalar products of integer vectors are computed to about one ulp
// (`lattice_product()`); a flip is made only when <e_i, A e_j> exceeds a threshold of a few ulps
// of |e_i|_A |e_j|_A, which cannot cycle, and a product left slightly positive gives a weight
// clamped to 0 (the identity then holds to that threshold). Measured on random tensors up to
// anisotropy 1e4 (test_selling): |sum rho v v^T - A| within 3 ulps of the largest entry of A, in
// at most 50 flips (2D) and 101 (3D) from the canonical superbase.
template <int D>
struct Selling_decomposition
{
  static_assert(D == 2 || D == 3, "Selling_decomposition: D must be 2 or 3");
  static constexpr int superbase_size = D + 1;
  static constexpr int size = D * (D + 1) / 2;  // 3 offsets in 2D, 6 in 3D
  typedef std::array<int, D> Offset;

  std::array<Offset, superbase_size> superbase;
  std::array<Offset, size> offsets;
  std::array<double, size> weights;
  int flips = 0;  // Selling steps made
};

template <int D>
inline std::array<std::array<int, D>, D + 1> canonical_superbase()
{
  std::array<std::array<int, D>, D + 1> e{};
  for(int i = 0; i < D; ++i) {
    e[i][i] = 1;
    e[D][i] = -1;
  }
  return e;
}

// u^T A v for integer vectors, accurate to about one ulp of the result (Ogita, Rump and Oishi's
// Dot2: exact products by fma, compensated sum). The weights are such products of vectors whose
// length grows like sqrt(anisotropy); a plain sum would lose digits to cancellation (measured:
// 5e-12 relative error of the identity at anisotropy 1e4, against 3e-16 with this one).
template <int D>
inline double lattice_product(const Eigen::Matrix<double, D, D>& A, const std::array<int, D>& u,
                              const std::array<int, D>& v)
{
  double s = 0, c = 0;
  for(int a = 0; a < D; ++a)
    for(int b = 0; b < D; ++b) {
      const double k = double(long(u[a]) * long(v[b]));  // exact below 2^53
      const double p = k * A(a, b);
      const double pe = std::fma(k, A(a, b), -p);  // p + pe = k A_ab exactly
      const double t = s + p;
      const double z = t - s;
      c += (s - (t - z)) + (p - z) + pe;  // TwoSum error of s + p
      s = t;
    }
  return s + c;
}

// The pairs (i, j), i < j, of a superbase, and the complementary indices.
template <int D>
struct Superbase_pairs;
template <>
struct Superbase_pairs<2>
{
  static constexpr int n = 3;
  static constexpr int i[3] = {0, 0, 1}, j[3] = {1, 2, 2}, k[3] = {2, 1, 0}, l[3] = {-1, -1, -1};
};
template <>
struct Superbase_pairs<3>
{
  static constexpr int n = 6;
  static constexpr int i[6] = {0, 0, 0, 1, 1, 2}, j[6] = {1, 2, 3, 2, 3, 3}, k[6] = {2, 1, 1, 0, 0, 0},
                       l[6] = {3, 3, 2, 3, 2, 1};
};

// The offsets and weights of an obtuse (or nearly obtuse) superbase `e` of A.
template <int D>
inline void selling_offsets(const Eigen::Matrix<double, D, D>& A, Selling_decomposition<D>& r)
{
  typedef Superbase_pairs<D> P;
  const auto& e = r.superbase;
  for(int s = 0; s < P::n; ++s) {
    std::array<int, D> v;
    if constexpr(D == 2) {
      const auto& ek = e[P::k[s]];
      v = {-ek[1], ek[0]};
    } else {
      const auto& a = e[P::k[s]];
      const auto& b = e[P::l[s]];
      v = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    }
    // A canonical sign: first non-zero coordinate positive (the stencil uses +-v anyway).
    for(int a = 0; a < D; ++a)
      if(v[a] != 0) {
        if(v[a] < 0)
          for(int b = 0; b < D; ++b) v[b] = -v[b];
        break;
      }
    r.offsets[s] = v;
    r.weights[s] = (std::max)(0.0, -lattice_product<D>(A, e[P::i[s]], e[P::j[s]]));
  }
}

// Selling's algorithm from the superbase `start` (which must be a superbase; the canonical one
// if null). `max_flips` guards against a matrix that is not positive definite (no termination
// guarantee then); the caller checks positive definiteness first.
template <int D>
Selling_decomposition<D> selling_decomposition(const Eigen::Matrix<double, D, D>& A_in,
                                               const std::array<std::array<int, D>, D + 1>* start = nullptr,
                                               int max_flips = 100000)
{
  // The symmetric part: with long offsets, an asymmetry of one ulp, multiplied by |e_i| |e_j|,
  // would break the identity by much more.
  const Eigen::Matrix<double, D, D> A = 0.5 * (A_in + A_in.transpose());
  typedef Superbase_pairs<D> P;
  Selling_decomposition<D> r;
  r.superbase = start ? *start : canonical_superbase<D>();
  auto& e = r.superbase;
  for(;;) {
    // The pair with the most positive product (the largest energy decrease).
    int best = -1;
    double best_value = 0;
    for(int s = 0; s < P::n; ++s) {
      const auto& u = e[P::i[s]];
      const auto& v = e[P::j[s]];
      const double p = lattice_product<D>(A, u, v);
      const double nu = lattice_product<D>(A, u, u), nv = lattice_product<D>(A, v, v);
      // A flip only for a product clearly above the rounding of A itself (an ulp of its entries
      // is about eps |u|_A |v|_A in the product): below it the sign means nothing, and flips on
      // noise could cycle (a rotated multiple of the identity).
      const double threshold = 4.0 * 2.220446049250313e-16 * std::sqrt(std::abs(nu) * std::abs(nv));
      if(p > threshold && p - threshold > best_value) {
        best = s;
        best_value = p - threshold;
      }
    }
    if(best < 0 || r.flips >= max_flips) break;
    const int i = P::i[best], j = P::j[best];
    ++r.flips;
    if constexpr(D == 2) {
      const int k = P::k[best];
      for(int a = 0; a < D; ++a) {
        e[k][a] = e[i][a] - e[j][a];
        e[i][a] = -e[i][a];
      }
    } else {
      const int k = P::k[best], l = P::l[best];
      for(int a = 0; a < D; ++a) {
        e[k][a] += e[i][a];
        e[l][a] += e[i][a];
        e[i][a] = -e[i][a];
      }
    }
  }
  selling_offsets<D>(A, r);
  return r;
}

// The determinant of (e_1, ..., e_D) of a superbase: +-1 for a superbase.
template <int D>
inline long superbase_determinant(const std::array<std::array<int, D>, D + 1>& e)
{
  if constexpr(D == 2) {
    return long(e[0][0]) * e[1][1] - long(e[0][1]) * e[1][0];
  } else {
    const auto& a = e[0];
    const auto& b = e[1];
    const auto& c = e[2];
    return long(a[0]) * (long(b[1]) * c[2] - long(b[2]) * c[1]) - long(a[1]) * (long(b[0]) * c[2] - long(b[2]) * c[0]) +
           long(a[2]) * (long(b[0]) * c[1] - long(b[1]) * c[0]);
  }
}

} // namespace internal
} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_LOCAL_UPDATE_INTERNAL_SELLING_DECOMPOSITION_H
