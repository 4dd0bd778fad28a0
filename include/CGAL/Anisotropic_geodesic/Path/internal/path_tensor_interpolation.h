// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_PATH_INTERNAL_PATH_TENSOR_INTERPOLATION_H
#define CGAL_ANISOTROPIC_GEODESIC_PATH_INTERNAL_PATH_TENSOR_INTERPOLATION_H

#include <Eigen/Core>
#include <Eigen/LU>
#include <Eigen/StdVector>

#include <cstddef>
#include <unordered_map>
#include <vector>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Anisotropic_geodesic {
namespace internal {

// The tensor field at any point of a discretization: the nodal tensors of `TensorField`
// combined with the discretization's interpolation weights. The weights are non-negative and
// sum to 1, so the result is a convex combination of SPD matrices, hence SPD. Nodal tensors
// are evaluated once per node (a curvature metric computes a jet per call) and cached.
template <class Discretization, class TensorField>
class Path_tensor_interpolation
{
public:
  typedef typename Discretization::FT FT;
  typedef typename Discretization::Node_index Node_index;
  typedef typename Discretization::Coordinates Coordinates;
  static constexpr int D = Coordinates::RowsAtCompileTime;
  typedef Eigen::Matrix<FT, D, D> Matrix;

  Path_tensor_interpolation(const Discretization& d, const TensorField& m) : d_(d), m_(m) {}

  // M at `x`; false if `x` is outside the domain or no stencil node with a positive weight exists.
  // Missing nodes (outside a sparse band) are skipped and the remaining weights renormalised.
  // The dual tensors N = M^-1 (the cost of a displacement) are interpolated, then inverted: near a
  // pole of a parameterization M grows like 1 / sin^2(theta) while N stays smooth, so that
  // interpolating M would make the path cost too low there.
  bool operator()(const Coordinates& x, Matrix& out) const
  {
    constexpr int max_nodes = 16;
    Node_index nodes[max_nodes];
    FT w[max_nodes];
    Coordinates gw[max_nodes];
    const int k = d_.interpolation_stencil(x, nodes, w, gw);
    if(k == 0)
      return false;
    Matrix sum = Matrix::Zero();
    FT total(0);
    for(int i = 0; i < k; ++i) {
      if(!(w[i] > FT(0)) || nodes[i] == Discretization::null_node)
        continue;
      sum += w[i] * nodal(nodes[i]);
      total += w[i];
    }
    if(!(total > FT(0)))
      return false;
    out = (sum / total).inverse();
    return true;
  }

private:
  const Matrix& nodal(Node_index n) const
  {
    auto it = index_.find(n);
    if(it != index_.end())
      return tensors_[it->second];
    index_.emplace(n, tensors_.size());
    tensors_.push_back(Matrix(Matrix(m_(n, d_.coordinates(n))).inverse()));
    return tensors_.back();
  }

  const Discretization& d_;
  const TensorField& m_;
  mutable std::unordered_map<Node_index, std::size_t> index_;
  mutable std::vector<Matrix, Eigen::aligned_allocator<Matrix>> tensors_;
};

} // namespace internal
} // namespace Anisotropic_geodesic
} // namespace CGAL
/// \endcond

#endif // CGAL_ANISOTROPIC_GEODESIC_PATH_INTERNAL_PATH_TENSOR_INTERPOLATION_H
