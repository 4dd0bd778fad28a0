// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_INTERNAL_SYMMETRIC_TENSOR_H
#define CGAL_ANISOTROPIC_GEODESIC_INTERNAL_SYMMETRIC_TENSOR_H

#include <CGAL/Anisotropic_geodesic/Errors.h>

#include <CGAL/number_utils.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <array>
#include <cmath>
#include <sstream>
#include <string>

namespace CGAL {
namespace Anisotropic_geodesic {
namespace internal {

// Packed upper triangle of a symmetric D x D matrix: (00, 01, 11) or (00, 01, 02, 11, 12, 22).
template <class FT, int D>
using Packed_symmetric = std::array<FT, D * (D + 1) / 2>;

template <int D>
constexpr int packed_index(int i, int j)
{
  if(i > j) { int t = i; i = j; j = t; }
  return i * D - i * (i - 1) / 2 + (j - i);
}

template <class FT, int D>
Packed_symmetric<FT, D> pack(const Eigen::Matrix<FT, D, D>& m)
{
  Packed_symmetric<FT, D> p;
  for(int i = 0; i < D; ++i)
    for(int j = i; j < D; ++j)
      p[packed_index<D>(i, j)] = m(i, j);
  return p;
}

template <class FT, int D>
Eigen::Matrix<FT, D, D> unpack(const Packed_symmetric<FT, D>& p)
{
  Eigen::Matrix<FT, D, D> m;
  for(int i = 0; i < D; ++i)
    for(int j = 0; j < D; ++j)
      m(i, j) = p[packed_index<D>(i, j)];
  return m;
}

// y^T N z for packed symmetric N.
template <class FT, int D, class V>
inline FT bilinear(const Packed_symmetric<FT, D>& n, const V& y, const V& z)
{
  FT r(0);
  for(int i = 0; i < D; ++i)
    for(int j = 0; j < D; ++j)
      r += y[i] * n[packed_index<D>(i, j)] * z[j];
  return r;
}

template <class FT, int D>
std::string matrix_to_string(const Eigen::Matrix<FT, D, D>& m)
{
  std::ostringstream s;
  s.precision(17);
  s << "[";
  for(int i = 0; i < D; ++i) {
    s << (i ? ", [" : "[");
    for(int j = 0; j < D; ++j)
      s << (j ? ", " : "") << CGAL::to_double(m(i, j));
    s << "]";
  }
  s << "]";
  return s.str();
}

// Checks that m is finite, symmetric (to a relative 1e-10) and positive definite; returns its
// inverse symmetrised. `where_f()` names the node for the error message.
// If given, `largest_eigenvalue` and `smallest_eigenvalue` receive those of m.
template <class FT, int D, class Where>
Eigen::Matrix<FT, D, D> checked_spd_inverse(const Eigen::Matrix<FT, D, D>& m, const Where& where_f,
                                            double* largest_eigenvalue = nullptr,
                                            double* smallest_eigenvalue = nullptr)
{
  auto where = [&]() -> std::string { return where_f(); };
  double scale = 0;
  for(int i = 0; i < D; ++i)
    for(int j = 0; j < D; ++j) {
      double v = CGAL::to_double(m(i, j));
      if(!std::isfinite(v))
        throw Invalid_input("tensor at " + where() + " has a non-finite entry: " + matrix_to_string<FT, D>(m));
      scale = (std::max)(scale, std::abs(v));
    }
  for(int i = 0; i < D; ++i)
    for(int j = i + 1; j < D; ++j)
      if(std::abs(CGAL::to_double(m(i, j) - m(j, i))) > 1e-10 * scale)
        throw Invalid_input("tensor at " + where() + " is not symmetric: " + matrix_to_string<FT, D>(m));
  Eigen::Matrix<double, D, D> md;
  for(int i = 0; i < D; ++i)
    for(int j = 0; j < D; ++j)
      md(i, j) = 0.5 * (CGAL::to_double(m(i, j)) + CGAL::to_double(m(j, i)));
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, D, D>> es;
  es.computeDirect(md, Eigen::EigenvaluesOnly);
  const double lmin = es.eigenvalues()(0), lmax = es.eigenvalues()(D - 1);
  // Reject tensors that are not positive definite, or so ill-conditioned that their inverse
  // has no significant digits left.
  if(!(lmin > 0) || !(lmin > 1e-14 * lmax)) {
    std::ostringstream s;
    s.precision(17);
    s << "tensor at " << where() << " is not symmetric positive definite: " << matrix_to_string<FT, D>(m)
      << " (eigenvalues";
    for(int i = 0; i < D; ++i) s << " " << es.eigenvalues()(i);
    s << ")";
    throw Invalid_input(s.str());
  }
  if(largest_eigenvalue != nullptr)
    *largest_eigenvalue = lmax;
  if(smallest_eigenvalue != nullptr)
    *smallest_eigenvalue = lmin;
  Eigen::Matrix<FT, D, D> sym = FT(0.5) * (m + m.transpose());
  Eigen::Matrix<FT, D, D> inv = sym.inverse();
  return FT(0.5) * (inv + inv.transpose());
}

} // namespace internal
} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_INTERNAL_SYMMETRIC_TENSOR_H
