// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_LOCAL_UPDATE_INTERNAL_HOPF_LAX_SIMPLEX_H
#define CGAL_ANISOTROPIC_GEODESIC_LOCAL_UPDATE_INTERNAL_HOPF_LAX_SIMPLEX_H

#include <CGAL/number_utils.h>

#include <algorithm>
#include <cstdint>
#include <type_traits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace CGAL {
namespace Anisotropic_geodesic {
namespace internal {

// The one local solver of the package, shared by grids in 2D and 3D and by meshes.
//
// Node x, simplex of m vertices y_1..y_m (edge vectors Y = [y_i - x]), vertex values v_i,
// dual metric N = M^-1. The Hopf-Lax value
//     min over lambda in the simplex of  sum lambda_i v_i + |sum lambda_i (y_i - x)|_N
// is, when the minimiser is interior, the value g of the linear function through (x, g) and
// (y_i, v_i) that satisfies the eikonal equation grad^T M grad = 1, i.e. with the inverse
// Gram matrix Q = (Y^T N Y)^-1:
//     (v - g 1)^T Q (v - g 1) = 1,   larger root,
// accepted only if the characteristic -M grad enters the simplex: Q (g 1 - v) >= 0.
// For axis-aligned simplices of a grid this is the paper's Godunov update (with the Schur
// complement on 3D faces and the 1D update a + h sqrt(N_ii) on edges); the boundary cases
// are the simplex's faces, which the caller tries separately.
//
// Q is given as a full row-major m x m array. `q1` holds the row sums of Q and `a` their sum
// (1^T Q 1); they depend on the simplex and the metric only, so callers with a constant metric
// precompute them. Q may also be given up to a positive factor r, with `rhs` = r: the equation
// becomes (v - g 1)^T (r Q) (v - g 1) = r and the acceptance test is unchanged, so a caller can
// pass the adjugate of the Gram matrix with rhs = its determinant and save the divisions of the
// inverse.
//
// The result is `Simplex_solve::rejected` when the minimiser is not interior (or the quadratic
// has no real root), `not_below` when it is interior but its value is not below `best` (the
// simplex's faces cannot do better then either), and `below` when the value, written to `out`,
// is below `best`; `out` is untouched otherwise.
//
// With s = sqrt(disc) >= 0 the root is t = (b + s) / a, and each test on t is a comparison of
// s with a quantity free of s: both tests are made on squares, so that the square root and the
// division are paid only for a solution that improves `best` (most simplices do not).
//
// If `outside` is given, it receives, when the quadratic has a root, the bit set of the
// vertices i whose barycentric coordinate in the minimiser over the simplex's affine hull is
// negative ((Q (g 1 - v))_i < 0, the coordinates being Q (g 1 - v) / s), and 0 otherwise (no
// root, or s = 0: nothing is known of the minimiser).
// The function is strictly convex on the affine hull, so with a single such vertex i the minimum
// over the closed simplex lies on the facet opposite i: the facets that contain i cannot do
// better (used by the 3D grid update to skip edges).
enum class Simplex_solve { rejected, not_below, below };

template <class FT, int m>
inline Simplex_solve hopf_lax_simplex(const FT* Q, const FT* q1, FT a, const FT* v, FT rhs, FT best, FT& out,
                                      std::uint32_t* outside = nullptr)
{
  if(outside) *outside = 0;
  FT vmin = v[0];
  for(int i = 1; i < m; ++i)
    vmin = (std::min)(vmin, v[i]);
  FT w[m], qw[m];
  for(int i = 0; i < m; ++i)
    w[i] = v[i] - vmin;  // subtract the smallest value: keeps the digits of the root
  FT b(0), c(0);
  for(int i = 0; i < m; ++i) {
    FT sw(0);
    for(int j = 0; j < m; ++j)
      sw += Q[i * m + j] * w[j];
    qw[i] = sw;
    b += sw;
    c += w[i] * sw;
  }
  c -= rhs;
  // a t^2 - 2 b t + c = 0
  const FT disc = b * b - a * c;
  if(!(disc >= FT(0)) || !(a > FT(0)))
    return Simplex_solve::rejected;
  // Interior: t q1_i >= qw_i for all i, i.e. s q1_i >= r_i = a qw_i - b q1_i. (One branch for
  // all i: the outcome is hard to predict.)
  std::uint32_t out_of = 0;
  for(int i = 0; i < m; ++i) {
    const FT r = a * qw[i] - b * q1[i];
    const FT sq = disc * (q1[i] * q1[i]), rr = r * r;
    const bool in = q1[i] > FT(0) ? (r <= FT(0)) | (sq >= rr) : (r <= FT(0)) & (sq <= rr);
    out_of |= std::uint32_t(!in) << i;
  }
  if(out_of) {
    if(outside && disc > FT(0)) *outside = out_of;  // (with s = 0 the coordinates have no sign)
    return Simplex_solve::rejected;
  }
  // Below best: t < best - vmin, i.e. s < R = a (best - vmin) - b.
  const FT R = a * (best - vmin) - b;
  if(!(R > FT(0)) || !(disc < R * R))
    return Simplex_solve::not_below;
  const FT g = vmin + (b + CGAL::sqrt(disc)) / a;
  if(!(g < best))  // (rounding)
    return Simplex_solve::not_below;
  out = g;
  return Simplex_solve::below;
}

// The same with the row sums computed here.
template <class FT, int m>
inline Simplex_solve hopf_lax_simplex(const FT* Q, const FT* v, FT rhs, FT best, FT& out,
                                      std::uint32_t* outside = nullptr)
{
  FT q1[m], a(0);
  for(int i = 0; i < m; ++i) {
    FT s1(0);
    for(int j = 0; j < m; ++j)
      s1 += Q[i * m + j];
    q1[i] = s1;
    a += s1;
  }
  return hopf_lax_simplex<FT, m>(Q, q1, a, v, rhs, best, out, outside);
}

// Bit i set where v[i] < t, for i < n <= 32 (false for a NaN, as the comparison). Two values per
// instruction with SSE2: the 3D grid update filters its 26 vertex values twice per evaluation.
template <class FT>
inline std::uint32_t below_mask(const FT* v, int n, FT t)
{
#if defined(__SSE2__)
  if constexpr(std::is_same<FT, double>::value) {
    const __m128d tt = _mm_set1_pd(t);
    std::uint32_t m = 0;
    int i = 0;
    for(; i + 2 <= n; i += 2)
      m |= std::uint32_t(_mm_movemask_pd(_mm_cmplt_pd(_mm_loadu_pd(v + i), tt))) << i;
    if(i < n) m |= std::uint32_t(v[i] < t) << i;
    return m;
  }
#endif
  std::uint32_t m = 0;
  for(int i = n; i-- > 0;) m = (m << 1) | std::uint32_t(v[i] < t);
  return m;
}

// Inverse of a symmetric positive definite 2x2 or 3x3 Gram matrix, full row-major storage.
// Returns false if the matrix is numerically singular.
template <class FT>
inline bool invert_gram_2(FT g00, FT g01, FT g11, FT* q)
{
  const FT det = g00 * g11 - g01 * g01;
  if(!(det > FT(0)))
    return false;
  q[0] = g11 / det;
  q[1] = q[2] = -g01 / det;
  q[3] = g00 / det;
  return true;
}

// The adjugate (det times the inverse) of a symmetric 2x2 or 3x3 Gram matrix, full row-major
// storage, and its determinant: with `hopf_lax_simplex(adj, v, out, det)` no division is needed.
// The Gram matrix is positive definite iff the determinant is > 0 (the diagonal is, being squared norms).
template <class FT>
inline FT adjugate_gram_2(FT g00, FT g01, FT g11, FT* adj)
{
  adj[0] = g11;
  adj[1] = adj[2] = -g01;
  adj[3] = g00;
  return g00 * g11 - g01 * g01;
}

template <class FT>
inline FT adjugate_gram_3(const FT* g /* full symmetric 3x3 */, FT* adj)
{
  adj[0] = g[4] * g[8] - g[5] * g[7];
  adj[1] = adj[3] = g[5] * g[6] - g[3] * g[8];
  adj[2] = adj[6] = g[3] * g[7] - g[4] * g[6];
  adj[4] = g[0] * g[8] - g[2] * g[6];
  adj[5] = adj[7] = g[2] * g[3] - g[0] * g[5];
  adj[8] = g[0] * g[4] - g[1] * g[3];
  return g[0] * adj[0] + g[1] * adj[3] + g[2] * adj[6];
}

template <class FT>
inline bool invert_gram_3(const FT* g /* full 3x3 */, FT* q)
{
  const FT c00 = g[4] * g[8] - g[5] * g[7];
  const FT c01 = g[5] * g[6] - g[3] * g[8];
  const FT c02 = g[3] * g[7] - g[4] * g[6];
  const FT det = g[0] * c00 + g[1] * c01 + g[2] * c02;
  if(!(det > FT(0)))
    return false;
  q[0] = c00 / det;
  q[1] = (g[2] * g[7] - g[1] * g[8]) / det;
  q[2] = (g[1] * g[5] - g[2] * g[4]) / det;
  q[3] = c01 / det;
  q[4] = (g[0] * g[8] - g[2] * g[6]) / det;
  q[5] = (g[2] * g[3] - g[0] * g[5]) / det;
  q[6] = c02 / det;
  q[7] = (g[1] * g[6] - g[0] * g[7]) / det;
  q[8] = (g[0] * g[4] - g[1] * g[3]) / det;
  return true;
}

} // namespace internal
} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_LOCAL_UPDATE_INTERNAL_HOPF_LAX_SIMPLEX_H
