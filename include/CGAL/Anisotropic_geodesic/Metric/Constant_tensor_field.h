// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_METRIC_CONSTANT_TENSOR_FIELD_H
#define CGAL_ANISOTROPIC_GEODESIC_METRIC_CONSTANT_TENSOR_FIELD_H

#include <Eigen/Core>

namespace CGAL {
namespace Anisotropic_geodesic {

/*!
\ingroup PkgAnisotropicGeodesicMetrics

\brief The same tensor `M` at every node.

With it the solution of `sqrt(grad g^T M grad g) = 1` from a point source `x0` is
`g(x) = sqrt((x - x0)^T M^-1 (x - x0))`, which the tests use as the exact reference.
The solver recognises the field as constant (`is_constant`) and precomputes the local
update's geometry once.

\tparam Traits a model of `AnisotropicGeodesicTraits`
\tparam D the dimension of the discretization's coordinates

\cgalModels `TensorField`
*/
template <class Traits, int D>
class Constant_tensor_field
{
public:
  /// The number type.
  typedef typename Traits::FT FT;
  /// The tensor type.
  typedef Eigen::Matrix<FT, D, D> Matrix;
  /// The coordinate type.
  typedef Eigen::Matrix<FT, D, 1> Coordinates;
  /// The field takes the same value everywhere.
  static constexpr bool is_constant = true;

  /// Creates the field of value `m`; `m` is validated (symmetric positive definite) when a
  /// solver uses it.
  explicit Constant_tensor_field(const Matrix& m) : m_(m) {}

  /// The tensor at node `n` of coordinates `x`: `M`.
  template <class Node_index>
  const Matrix& operator()(Node_index /* n */, const Coordinates& /* x */) const { return m_; }

  /// The tensor.
  const Matrix& tensor() const { return m_; }

private:
  Matrix m_;
};

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_METRIC_CONSTANT_TENSOR_FIELD_H
