// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_INTERNAL_NURBS_BASIS_H
#define CGAL_ANISOTROPIC_GEODESIC_INTERNAL_NURBS_BASIS_H

#include <CGAL/assertions.h>

#include <algorithm>
#include <cstddef>
#include <vector>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Anisotropic_geodesic {
namespace internal {

// The highest degree of Nurbs_surface (fixed-size work arrays).
constexpr int nurbs_max_degree = 10;

// The knot span of x: the index k in [p, n - 1] (n = t.size() - p - 1 control points) with
// t[k] <= x < t[k + 1] and t[k] < t[k + 1]; x at or beyond the upper end gets the last non-empty
// span, x below the lower end the first (so that a border span is continued polynomially).
inline int nurbs_find_span(double x, int p, const std::vector<double>& t)
{
  const int n = int(t.size()) - p - 1;
  int k = int(std::upper_bound(t.begin() + p, t.begin() + n + 1, x) - t.begin()) - 1;
  k = std::min(std::max(k, p), n - 1);
  while(k > p && !(t[std::size_t(k)] < t[std::size_t(k + 1)])) --k;
  while(k < n - 1 && !(t[std::size_t(k)] < t[std::size_t(k + 1)])) ++k;
  return k;
}

// The p + 1 non-zero B-spline basis functions N_{k-p..k, p}(x) of the span k of x and their first
// and second derivatives, in d[0..2][0..p] (Piegl and Tiller, The NURBS Book, 2nd ed., algorithm
// A2.3: the triangular table of Cox-de Boor and the derivative recurrence over it). Returns k.
// Derivatives of order above p are zero.
inline int nurbs_basis_derivatives(double x, int p, const std::vector<double>& t, double d[3][nurbs_max_degree + 1])
{
  CGAL_precondition(p >= 1 && p <= nurbs_max_degree && t.size() >= std::size_t(2 * p + 2));
  const int k = nurbs_find_span(x, p, t);
  const int P = nurbs_max_degree + 1;
  double ndu[P][P], a[2][P], left[P], right[P];
  ndu[0][0] = 1;
  for(int j = 1; j <= p; ++j) {
    left[j] = x - t[std::size_t(k + 1 - j)];
    right[j] = t[std::size_t(k + j)] - x;
    double saved = 0;
    for(int r = 0; r < j; ++r) {
      ndu[j][r] = right[r + 1] + left[j - r]; // the knot differences, lower triangle
      const double temp = ndu[r][j - 1] / ndu[j][r];
      ndu[r][j] = saved + right[r + 1] * temp; // the basis functions, upper triangle
      saved = left[j - r] * temp;
    }
    ndu[j][j] = saved;
  }
  for(int j = 0; j <= p; ++j) {
    d[0][j] = ndu[j][p];
    d[1][j] = d[2][j] = 0;
  }
  const int order = std::min(2, p);
  for(int r = 0; r <= p; ++r) {
    int s1 = 0, s2 = 1;
    a[0][0] = 1;
    for(int m = 1; m <= order; ++m) {
      double v = 0;
      const int rm = r - m, pm = p - m;
      if(r >= m) {
        a[s2][0] = a[s1][0] / ndu[pm + 1][rm];
        v = a[s2][0] * ndu[rm][pm];
      }
      const int j1 = rm >= -1 ? 1 : -rm;
      const int j2 = (r - 1 <= pm) ? m - 1 : p - r;
      for(int j = j1; j <= j2; ++j) {
        a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pm + 1][rm + j];
        v += a[s2][j] * ndu[rm + j][pm];
      }
      if(r <= pm) {
        a[s2][m] = -a[s1][m - 1] / ndu[pm + 1][r];
        v += a[s2][m] * ndu[r][pm];
      }
      d[m][r] = v;
      std::swap(s1, s2);
    }
  }
  double factor = p;
  for(int m = 1; m <= order; ++m) {
    for(int j = 0; j <= p; ++j) d[m][j] *= factor;
    factor *= double(p - m);
  }
  return k;
}

} // namespace internal
} // namespace Anisotropic_geodesic
} // namespace CGAL
/// \endcond

#endif // CGAL_ANISOTROPIC_GEODESIC_INTERNAL_NURBS_BASIS_H
