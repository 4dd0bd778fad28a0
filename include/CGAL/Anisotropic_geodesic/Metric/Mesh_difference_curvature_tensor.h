// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_METRIC_MESH_DIFFERENCE_CURVATURE_TENSOR_H
#define CGAL_ANISOTROPIC_GEODESIC_METRIC_MESH_DIFFERENCE_CURVATURE_TENSOR_H

#include <CGAL/Anisotropic_geodesic/Errors.h>
#include <CGAL/Anisotropic_geodesic/Metric/Curvature_tensor.h>
#include <CGAL/Anisotropic_geodesic/Metric/Difference_curvature_tensor.h>
#include <CGAL/Anisotropic_geodesic/Metric/Mesh_curvature_tensor.h>
#include <CGAL/Anisotropic_geodesic/internal/check_parameters.h>

#include <CGAL/assertions.h>
#include <CGAL/number_utils.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <vector>

namespace CGAL {
namespace Anisotropic_geodesic {

/*!
\ingroup PkgAnisotropicGeodesicMetrics

\brief The difference-curvature metric MDC (paper section 4.2, eqs. 5-6) on the vertices of a triangle
mesh: the mesh counterpart of `Difference_curvature_tensor_metric`, with the 1-ring in place of
the four grid neighbours and the principal directions in place of the parameter directions.

At vertex `x`, each ring neighbour `y` gives the transported difference of the tangent-plane
curvature tensors `T = s1 d1 d1^T + s2 d2 d2^T` (`s_i = (delta + |k_i|)^-p`, curvatures from
`compute_mesh_principal_curvatures()`),
\f[ \Delta_y = R\, T(y)\, R^T - T(x) \f]
with `R` the minimal rotation taking the normal at `y` to the normal at `x`. The derivatives
`A_1`, `A_2` of the transported tensor along `d1`, `d2` are fitted by least squares,
`Delta_y ~ a_y A_1 + b_y A_2` with `(a_y, b_y)` the tangent coordinates of `y - x`, and
`C = 2 [<A_i, A_j>_F]`: on a grid whose neighbours lie along the axes this is the grid metric's
`T^T T` (two rows per axis, each the norm of the derivative), and unlike a sum over the ring's
edges it does not attribute a change along one direction to the oblique edges' other direction
(which would make a cylinder-like junction slow along its rings too). In `PAPER_LITERAL` mode
`C` is multiplied by the squared mean edge length (raw differences over one edge). Then
`MDC3 = (delta_DC I + C)^-1` on the tangent plane, and along the normal the larger tangent
eigenvalue (the normal is not travelled; the value only keeps the tensor SPD and well scaled).
Where the curvature tensor does not change, `MDC3 = I / delta_DC`; across a change, slow.

For signatures, `differences(n)` gives four numbers like the grid's `(l_u^+, l_u^-, l_v^+, l_v^-)`:
the differences `|Delta_y|` (divided by `|y - x|` in `NORMALISED` mode) towards the ring
neighbours closest in direction to `+d1, -d1, +d2, -d2`, each pair sorted (larger first), since the sign of a principal direction is arbitrary from vertex to
vertex. The signature of a cluster is then invariant to rigid motions and, in `NORMALISED` mode
with `p = 1` and `delta` scaled by `1 / lambda`, to uniform scaling by `lambda`.

Everything is computed in the constructor: linear time in the number of ring entries.

\tparam Domain a `Triangle_mesh_domain`
\cgalModels `TensorField`
*/
template <class Domain>
class Mesh_difference_curvature_tensor_metric
{
public:
  /// \name Types
  /// @{

  /// The number type.
  typedef typename Domain::FT FT;
  /// The tensor type.
  typedef Eigen::Matrix<FT, 3, 3> Matrix;
  /// The coordinates.
  typedef typename Domain::Coordinates Coordinates;
  /// The node index.
  typedef typename Domain::Node_index Node_index;
  /// The four differences of a node: towards `+-d1` and `+-d2`, each pair larger first.
  typedef std::array<FT, 4> Differences;
  /// The eigenvalues `(g_1, g_2)`, `g_1 >= g_2 >= 0`, of `C` at a node.
  typedef std::array<FT, 2> Eigenvalues;
  /// @}

  /// The field varies from node to node.
  static constexpr bool is_constant = false;

  /*!
  The metric of `d` with curvatures from `compute_mesh_principal_curvatures(d, rings, radius)`.
  \throws Invalid_input naming `delta`, `p` or `delta_DC` if it is not finite and positive, as
  `compute_mesh_principal_curvatures()`, and naming the vertex where two neighbours have opposite
  normals.
  */
  Mesh_difference_curvature_tensor_metric(const Domain& d, const FT& delta, const FT& delta_dc,
                                          Difference_curvature_mode mode = Difference_curvature_mode::NORMALISED,
                                          const FT& exponent = FT(1), int rings = 2, const FT& radius = FT(0))
  {
    internal::check_curvature_metric_parameters(delta, exponent);
    internal::check_difference_curvature_delta(delta_dc);
    compute(d, compute_mesh_principal_curvatures(d, rings, radius), delta, delta_dc, mode, exponent);
  }

  /*!
  The metric of `d` from given curvatures, indexed by node.
  \throws Invalid_input as the other constructor, and if `c` does not have one entry per node.
  */
  Mesh_difference_curvature_tensor_metric(const Domain& d, const std::vector<Mesh_principal_curvatures<FT>>& c,
                                          const FT& delta, const FT& delta_dc,
                                          Difference_curvature_mode mode = Difference_curvature_mode::NORMALISED,
                                          const FT& exponent = FT(1))
  {
    internal::check_curvature_metric_parameters(delta, exponent);
    internal::check_difference_curvature_delta(delta_dc);
    if(c.size() != d.number_of_nodes())
      throw Invalid_input("Mesh_difference_curvature_tensor_metric: " + std::to_string(c.size()) +
                          " curvatures for " + std::to_string(d.number_of_nodes()) + " vertices");
    compute(d, c, delta, delta_dc, mode, exponent);
  }

  /// \name Access
  /// @{

  /// The tensor `MDC3` at node `n`. Constant time.
  template <class Index>
  const Matrix& operator()(Index n, const Coordinates& /* x */) const
  {
    CGAL_precondition(std::size_t(n) < m_.size());
    return m_[std::size_t(n)];
  }

  /// The four differences of node `n`. Constant time.
  const Differences& differences(Node_index n) const
  {
    CGAL_precondition(std::size_t(n) < l_.size());
    return l_[std::size_t(n)];
  }

  /// The eigenvalues `(g_1, g_2)` of `C` at node `n`, `g_1 >= g_2 >= 0`. Constant time.
  const Eigenvalues& eigenvalues(Node_index n) const
  {
    CGAL_precondition(std::size_t(n) < g_.size());
    return g_[std::size_t(n)];
  }
  /// @}

  /// \cond SKIP_IN_MANUAL
private:
  typedef Eigen::Matrix<FT, 3, 1> Vec3;
  typedef Eigen::Matrix<FT, 2, 2> Matrix2;

  void compute(const Domain& d, const std::vector<Mesh_principal_curvatures<FT>>& c, const FT& delta,
               const FT& delta_dc, Difference_curvature_mode mode, const FT& p)
  {
    const std::size_t nn = d.number_of_nodes();
    std::vector<Matrix> t(nn);  // the tangent MC tensors
    for(std::size_t n = 0; n < nn; ++n) {
      const FT s1 = FT(std::pow(CGAL::to_double(delta + CGAL::abs(c[n].k1)), -CGAL::to_double(p)));
      const FT s2 = FT(std::pow(CGAL::to_double(delta + CGAL::abs(c[n].k2)), -CGAL::to_double(p)));
      t[n] = s1 * c[n].d1 * c[n].d1.transpose() + s2 * c[n].d2 * c[n].d2.transpose();
    }
    m_.resize(nn);
    l_.resize(nn);
    g_.resize(nn);
    for(std::size_t n = 0; n < nn; ++n) {
      const Node_index* ring = d.ring(Node_index(n));
      const std::size_t k = d.ring_size(Node_index(n));
      const Vec3 x = d.coordinates(Node_index(n));
      const Vec3& nx = c[n].normal;
      const Vec3& d1 = c[n].d1;
      const Vec3& d2 = c[n].d2;
      // Least squares for the derivative of the transported tensor along the tangent plane:
      // Delta_y ~ a_y A1 + b_y A2, (a_y, b_y) the tangent coordinates of y - x in (d1, d2).
      Matrix2 nm = Matrix2::Zero();
      Matrix r1 = Matrix::Zero(), r2 = Matrix::Zero();
      FT mean_length(0);
      // Best alignment of a neighbour with +d1, -d1, +d2, -d2, and its difference.
      std::array<FT, 4> best{{FT(-2), FT(-2), FT(-2), FT(-2)}};
      std::array<FT, 4> l{{FT(0), FT(0), FT(0), FT(0)}};
      for(std::size_t i = 0; i < k; ++i) {
        const std::size_t m = std::size_t(ring[i]);
        Matrix r;
        if(!internal::minimal_rotation(c[m].normal, nx, r)) {
          throw Invalid_input(internal::error_message("Mesh_difference_curvature_tensor_metric: the normals at ",
              d.describe(Node_index(n)), " and at ", d.describe(Node_index(m)),
              " are opposite: no transport between them (fold in the mesh?)"));
        }
        const Vec3 e = d.coordinates(Node_index(m)) - x;
        const Matrix delta_y = r * t[m] * r.transpose() - t[n];
        const FT len = e.norm();
        mean_length += len / FT(double(k));
        const FT a1 = e.dot(d1), a2 = e.dot(d2);
        nm(0, 0) += a1 * a1;
        nm(0, 1) += a1 * a2;
        nm(1, 1) += a2 * a2;
        r1 += a1 * delta_y;
        r2 += a2 * delta_y;
        FT lm = delta_y.norm();
        if(mode == Difference_curvature_mode::NORMALISED) lm /= len;
        const FT tl = std::sqrt(CGAL::to_double(a1 * a1 + a2 * a2));
        if(!(tl > FT(0))) continue;  // a neighbour straight along the normal has no tangent direction
        const std::array<FT, 4> align{{a1 / tl, -a1 / tl, a2 / tl, -a2 / tl}};
        for(int j = 0; j < 4; ++j)
          if(align[std::size_t(j)] > best[std::size_t(j)]) {
            best[std::size_t(j)] = align[std::size_t(j)];
            l[std::size_t(j)] = lm;
          }
      }
      nm(1, 0) = nm(0, 1);
      Matrix2 c2 = Matrix2::Zero();
      const FT det = nm.determinant();
      if(det > FT(1e-14) * nm.trace() * nm.trace()) {
        const Matrix2 inv = nm.inverse();
        const Matrix A1 = inv(0, 0) * r1 + inv(0, 1) * r2, A2 = inv(1, 0) * r1 + inv(1, 1) * r2;
        // The grid's C = T^T T has two rows per axis (both sides), each the derivative's norm:
        // C = 2 [<A_i, A_j>] in the frame (d1, d2).
        c2(0, 0) = FT(2) * A1.cwiseProduct(A1).sum();
        c2(0, 1) = c2(1, 0) = FT(2) * A1.cwiseProduct(A2).sum();
        c2(1, 1) = FT(2) * A2.cwiseProduct(A2).sum();
        // Raw differences of the paper: the change over one edge, not per unit length.
        if(mode == Difference_curvature_mode::PAPER_LITERAL) c2 *= mean_length * mean_length;
      }
      Eigen::Matrix<FT, 3, 2> f;
      f.col(0) = d1;
      f.col(1) = d2;
      Eigen::SelfAdjointEigenSolver<Matrix2> es;
      es.computeDirect(c2);
      const FT g1 = (std::max)(es.eigenvalues()[1], FT(0)), g2 = (std::max)(es.eigenvalues()[0], FT(0));
      g_[n] = {{g1, g2}};
      const Matrix2 inv = (delta_dc * Matrix2::Identity() + c2).inverse();
      const Matrix mt = f * inv * f.transpose();
      m_[n] = mt + (FT(1) / (delta_dc + g2)) * nx * nx.transpose();
      m_[n] = FT(0.5) * (m_[n] + m_[n].transpose());
      l_[n] = {{(std::max)(l[0], l[1]), (std::min)(l[0], l[1]), (std::max)(l[2], l[3]), (std::min)(l[2], l[3])}};
    }
  }

  std::vector<Matrix> m_;
  std::vector<Differences> l_;
  std::vector<Eigenvalues> g_;
  /// \endcond
};

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_METRIC_MESH_DIFFERENCE_CURVATURE_TENSOR_H
