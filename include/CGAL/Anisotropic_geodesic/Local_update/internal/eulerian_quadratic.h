// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_LOCAL_UPDATE_INTERNAL_EULERIAN_QUADRATIC_H
#define CGAL_ANISOTROPIC_GEODESIC_LOCAL_UPDATE_INTERNAL_EULERIAN_QUADRATIC_H

#include <CGAL/number_utils.h>

#include <limits>

namespace CGAL {
namespace Anisotropic_geodesic {
namespace internal {

// The solution u of the Eulerian (Selling) update equation
//     sum_k c_k max(0, u - w_k)^2 = 1,    c_k > 0,
// the unique root of an increasing, convex, piecewise quadratic function; +infinity if every w_k
// is infinite. With the w_k sorted increasingly, u lies in [w_j, w_{j+1}] for the active set
// {0..j}, where it solves a u^2 - 2 b u + c = 0 with a = sum c_k, b = sum c_k w_k,
// c = sum c_k w_k^2 - 1 (larger root). The active sets are tried in increasing order and the first
// root that is at most the next w is the one. The values are shifted by w_0 first (the root of
// the shifted problem is small: its digits are kept).
//
// Properties the solver relies on: u is non-decreasing in every w_k (monotone), and u > w_k for
// every k with c_k max(0, u - w_k) > 0 (causal: the value depends only on smaller values).
// `n` is at most 6 (3D: six offsets), `w` and `c` are modified (sorted).
template <class FT>
inline FT eulerian_update(FT* w, FT* c, int n)
{
  // Insertion sort (n <= 6).
  for(int i = 1; i < n; ++i)
    for(int j = i; j > 0 && w[j] < w[j - 1]; --j) {
      const FT tw = w[j];
      w[j] = w[j - 1];
      w[j - 1] = tw;
      const FT tc = c[j];
      c[j] = c[j - 1];
      c[j - 1] = tc;
    }
  const FT inf = std::numeric_limits<FT>::infinity();
  if(n == 0 || !(w[0] < inf)) return inf;
  const FT w0 = w[0];
  FT a(0), b(0), q(0), u = inf;
  for(int k = 0; k < n; ++k) {
    if(!(w[k] < inf)) break;
    const FT d = w[k] - w0;
    a += c[k];
    b += c[k] * d;
    q += c[k] * d * d;
    // a t^2 - 2 b t + q - 1 = 0 for t = u - w0; the discriminant b^2 - a (q - 1) is positive
    // while t >= d (the function is below 1 at d), so the root exists.
    FT disc = b * b - a * (q - FT(1));
    if(disc < FT(0)) disc = FT(0);
    const FT t = (b + CGAL::sqrt(disc)) / a;
    u = w0 + t;
    if(k + 1 == n || !(u > w[k + 1])) break;
  }
  return u;
}

} // namespace internal
} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_LOCAL_UPDATE_INTERNAL_EULERIAN_QUADRATIC_H
