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
#include <utility>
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
  // M itself is interpolated, like the solver, which takes each node's own M: across a thin slow
  // barrier (a curvature change seen by MDC) the path then costs what the solved field says.
  // Within two cells of a pole the dual tensors N = M^-1 are interpolated instead, then inverted:
  // there M grows like 1 / sin^2(theta) while N stays smooth, and interpolating M would make the
  // path cheaper than the distance.
  bool operator()(const Coordinates& x, Matrix& out) const
  {
    constexpr int max_nodes = 16;
    Node_index nodes[max_nodes];
    FT w[max_nodes];
    Coordinates gw[max_nodes];
    const int k = d_.interpolation_stencil(x, nodes, w, gw);
    if(k == 0)
      return false;
    const bool dual = near_pole(x);
    Matrix sum = Matrix::Zero();
    FT total(0);
    for(int i = 0; i < k; ++i) {
      if(!(w[i] > FT(0)) || nodes[i] == Discretization::null_node)
        continue;
      const std::pair<Matrix, Matrix>& t = nodal(nodes[i]);
      sum += w[i] * (dual ? t.second : t.first);
      total += w[i];
    }
    if(!(total > FT(0)))
      return false;
    out = dual ? Matrix((sum / total).inverse()) : Matrix(sum / total);
    return true;
  }

private:
  bool near_pole(const Coordinates& x) const
  {
    if(!d_.has_poles()) return false;
    const int a = d_.pole_axis();
    const FT h = d_.spacing()[a];
    const std::pair<FT, FT> poles = d_.pole_coordinates();
    return x[a] < poles.first + FT(2) * h || x[a] > poles.second - FT(2) * h;
  }

  // (M, M^-1) of node n, computed once.
  const std::pair<Matrix, Matrix>& nodal(Node_index n) const
  {
    auto it = index_.find(n);
    if(it != index_.end())
      return tensors_[it->second];
    index_.emplace(n, tensors_.size());
    const Matrix m(m_(n, d_.coordinates(n)));
    tensors_.emplace_back(m, Matrix(m.inverse()));
    return tensors_.back();
  }

  const Discretization& d_;
  const TensorField& m_;
  mutable std::unordered_map<Node_index, std::size_t> index_;
  mutable std::vector<std::pair<Matrix, Matrix>, Eigen::aligned_allocator<std::pair<Matrix, Matrix>>> tensors_;
};

} // namespace internal
} // namespace Anisotropic_geodesic
} // namespace CGAL
/// \endcond

#endif // CGAL_ANISOTROPIC_GEODESIC_PATH_INTERNAL_PATH_TENSOR_INTERPOLATION_H
