// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_METRIC_DIFFERENCE_CURVATURE_TENSOR_H
#define CGAL_ANISOTROPIC_GEODESIC_METRIC_DIFFERENCE_CURVATURE_TENSOR_H

#include <CGAL/Anisotropic_geodesic/Errors.h>
#include <CGAL/Anisotropic_geodesic/Geometry/Parametric_geometry.h>
#include <CGAL/Anisotropic_geodesic/Metric/Curvature_tensor.h>
#include <CGAL/Anisotropic_geodesic/internal/check_parameters.h>
#include <CGAL/Anisotropic_geodesic/internal/symmetric_tensor.h>

#include <CGAL/assertions.h>
#include <CGAL/number_utils.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Anisotropic_geodesic {

/*!
\ingroup PkgAnisotropicGeodesicMetrics

\brief How `Difference_curvature_tensor_metric` scales the tensor differences `l` (method notes,
section 2).
*/
enum class Difference_curvature_mode
{
  /// `l` divided by the distance `|S(nb) - S(x)|` to the neighbour: with the paper's exponent
  /// `p = 1` it is dimensionless and tends to the derivative of the curvature tensor along the
  /// parameter line as the grid is refined. The default.
  NORMALISED,
  /// The raw Frobenius norm of the difference, as the paper writes it: it shrinks with the grid
  /// step, so that the metric drifts to `I / delta_DC` under refinement.
  PAPER_LITERAL,
  /// \cond SKIP_IN_MANUAL
  // The spellings before the package took CGAL's upper-case enumerators.
  normalised [[deprecated("use Difference_curvature_mode::NORMALISED")]] = NORMALISED,
  paper_literal [[deprecated("use Difference_curvature_mode::PAPER_LITERAL")]] = PAPER_LITERAL
  /// \endcond
};

/*!
\ingroup PkgAnisotropicGeodesicMetrics

\brief How `Difference_curvature_tensor_metric` brings the neighbour's curvature tensor into the
tangent plane at the node before comparing them.
*/
enum class Difference_curvature_transport
{
  /// `R M3(nb) R^T`, `R` the minimal rotation taking `n(nb)` to `n(x)`. The default.
  MINIMAL_ROTATION,
  /// `M3(nb)` as it is (`R = I`): the naive comparison, which gives `l != 0` on a perfect
  /// cylinder (the tangent frames of neighbours differ by a rotation). For comparison only.
  NONE,
  /// \cond SKIP_IN_MANUAL
  // The spellings before the package took CGAL's upper-case enumerators.
  minimal_rotation [[deprecated("use Difference_curvature_transport::MINIMAL_ROTATION")]] = MINIMAL_ROTATION,
  none [[deprecated("use Difference_curvature_transport::NONE")]] = NONE
  /// \endcond
};

namespace internal {

template <class FT>
void check_difference_curvature_delta(const FT& delta_dc)
{
  const double d = CGAL::to_double(delta_dc);
  // `!(d > 0)` rejects NaN too.
  if(!std::isfinite(d) || !(d > 0)) {
    throw Invalid_input(internal::precise_error_message("difference-curvature metric: delta_DC = ", d,
        " must be finite and positive (it bounds the speed 1/(delta_DC + g))"));
  }
}

// The grid axes must be the surface's parameter axes with the same periodicity: a periodic grid
// axis wraps with the surface's period, and a non-periodic grid axis on a periodic surface axis
// is a patch shorter than one period (otherwise the seam would be duplicated or cut).
template <class Surface, class Grid>
void check_grid_matches_surface(const Surface& s, const Grid& grid)
{
  static const char* const names[2] = {"u", "v"};
  for(int a = 0; a < 2; ++a) {
    const double per = CGAL::to_double(s.period(a));
    const double extent = CGAL::to_double(grid.spacing()[a]) * double(grid.sizes()[a] - 1);
    auto fail = [&](const auto&... what) {
      throw Invalid_input(
          internal::precise_error_message("difference-curvature metric: grid axis ", a, " (", names[a], ") ", what...));
    };
    if(grid.is_periodic(a)) {
      if(!s.is_periodic(a)) {
        fail("is periodic but the surface is not periodic along ", names[a]);
      }
      const double gper = CGAL::to_double(grid.period(a));
      if(!(std::abs(gper - per) <= 1e-9 * per)) {
        fail("has period ", gper, " but the surface's period along ", names[a], " is ", per);
      }
    } else if(s.is_periodic(a)) {
      if(!(extent < per * (1 - 1e-9))) {
        fail("is not periodic but spans ", extent, ", at least the surface's period ", per, " along ", names[a],
             ": make the grid axis periodic (no duplicated seam node)");
      }
    } else {
      const double lo = CGAL::to_double(grid.origin()[a]), hi = lo + extent;
      const double smin = CGAL::to_double(s.parameter_min(a)), smax = CGAL::to_double(s.parameter_max(a));
      const double tol = 1e-9 * (smax - smin);
      if(!(lo >= smin - tol) || !(hi <= smax + tol)) {
        fail("spans [", lo, ", ", hi, "], outside the surface's parameter interval [", smin, ", ", smax, "]");
      }
    }
  }
}

// The minimal rotation taking the unit vector `a` to the unit vector `b` (Rodrigues, written
// without the angle): R = I + [w]x + [w]x^2 / (1 + c), w = a x b, c = a . b. Returns false if
// `a` and `b` are (nearly) opposite, where the minimal rotation is not defined.
template <class FT>
bool minimal_rotation(const Eigen::Matrix<FT, 3, 1>& a, const Eigen::Matrix<FT, 3, 1>& b,
                      Eigen::Matrix<FT, 3, 3>& R)
{
  const FT c = a.dot(b);
  if(!(FT(1) + c > FT(1e-12)))
    return false;
  const Eigen::Matrix<FT, 3, 1> w = a.cross(b);
  Eigen::Matrix<FT, 3, 3> K;
  K << FT(0), -w[2], w[1], w[2], FT(0), -w[0], -w[1], w[0], FT(0);
  R = Eigen::Matrix<FT, 3, 3>::Identity() + K + (K * K) / (FT(1) + c);
  return true;
}

} // namespace internal

/*!
\ingroup PkgAnisotropicGeodesicMetrics

\brief The difference-curvature metric MDC of the paper (section 4.2, eqs. 5-6) for a
parametric surface sampled on a 2D grid of its parameters `(u, v)`, with the resolutions of the
method notes, section 2.

At each node `x` and for each parameter direction `i` (`u`, `v`) and sign `±`, the neighbour
`nb` (wrapped on periodic axes) gives the transported difference of the curvature tensors
\f[ l_i^\pm = \| M_3(x) - R\, M_3(nb)\, R^T \|_F , \f]
`M3` the tangent-plane MC tensor of `curvature_tangent_tensor()` (offset `delta`, exponent `p`)
and `R` the minimal rotation taking the normal `n(nb)` to `n(x)`. In `NORMALISED` mode `l` is
divided by `|S(nb) - S(x)|`. Where a neighbour is missing (the border of a non-periodic axis,
or a node subset), the other side's value is reused; if both are missing, `l = 0`.
The rows of `T` are `l_i^± t_i^±`, `t_i^± = ±S_i / |S_i|` at `x`, and `C = T^T T`
(uncentred), whose eigenpairs in an orthonormal tangent frame are `(g_k, w_k)`, `g_1 >= g_2 >= 0`.
Then
\f[ MDC_3 = \sum_k \frac{w_k w_k^T}{\delta_{DC} + g_k}, \qquad
    M_{uv} = G^{-1} J^T MDC_3\, J\, G^{-1} \f]
(computed as `(delta_DC I + C)^-1` on the tangent plane, the same tensor without the
eigenvectors, which are arbitrary when `g_1 = g_2`). Where the curvature tensor does not
change, `MDC3` is `I / delta_DC`: fast and isotropic; across a change, slow in the direction of
the change. Along an eigenvector the cost per unit length is `sqrt(delta_DC + g_k)` (method
notes, section 0).

Units and invariance: `M3` has the units of `length^p`. In `NORMALISED` mode with `p = 1`,
`l`, `g`, `delta_DC` and `MDC3` are dimensionless; scaling the surface by `lambda` with `delta`
scaled by `1 / lambda` leaves `l`, `g` and `MDC3` unchanged, so that `M_uv` is divided by
`lambda^2` and every distance is multiplied by `lambda` (the uniform-scale invariance the paper
claims). In `PAPER_LITERAL` mode `l` has the units of `length^p` and shrinks with the grid step.

Everything is computed once in the constructor, so that `operator()` is a look-up: linear time
and memory in the number of node slots (9 numbers per slot are kept).

\tparam Surface a model of `ParametricSurface_3`
\tparam Grid `Regular_grid_2<Traits>` whose coordinate 0 is `u` and coordinate 1 is `v`

\cgalModels `TensorField`
*/
template <class Surface, class Grid>
class Difference_curvature_tensor_metric
{
public:
  /// \name Types
  /// @{

  /// The traits class of the surface.
  typedef typename Surface::Traits Traits;
  /// The number type.
  typedef typename Traits::FT FT;
  /// The tensor type.
  typedef Eigen::Matrix<FT, 2, 2> Matrix;
  /// A 3 x 3 tangent-plane tensor.
  typedef Eigen::Matrix<FT, 3, 3> Matrix3;
  /// The coordinate type `(u, v)`.
  typedef typename Grid::Coordinates Coordinates;
  /// The node index of the grid.
  typedef typename Grid::Node_index Node_index;
  /// The four differences `(l_u^+, l_u^-, l_v^+, l_v^-)` of a node.
  typedef std::array<FT, 4> Differences;
  /// The eigenvalues `(g_1, g_2)`, `g_1 >= g_2 >= 0`, of `C = T^T T` at a node.
  typedef std::array<FT, 2> Eigenvalues;
  /// @}

  /// The field varies from node to node.
  static constexpr bool is_constant = false;
  /// The default `Fim_options::front_width` of `Fast_iterative_method` for this metric: on the
  /// grids of parametric surfaces a width of 1 halves the updates per node (see `Fim_options`).
  static constexpr double default_front_width = 1;

  /*!
  Computes the metric of surface `s` (copied) at every node of `grid` (which must outlive the
  metric: `tangent_tensor()` reads it).

  \param s the surface
  \param grid a grid over the parameters of `s`; a periodic grid axis must be a periodic axis of
  `s` with the same period
  \param delta the offset of the curvature tensor MC, absolute (units 1/length)
  \param delta_dc the offset `delta_DC > 0` of MDC (dimensionless in `NORMALISED` mode with `p = 1`)
  \param mode how the differences are scaled
  \param exponent the exponent `p > 0` of MC
  \param transport `MINIMAL_ROTATION`, or `NONE` for the naive comparison (for tests)

  \throws Invalid_input naming `delta`, `p` or `delta_DC` if it is not finite and positive (NaN
  included); naming the axis if the grid does not match the surface's periodicity (a periodic
  grid axis on a non-periodic surface axis or with another period, a non-periodic grid axis that
  spans a whole period, or a grid outside the parameter interval of a non-periodic axis); naming
  `(u, v)` where `G` is singular; naming the node where two neighbours have opposite normals or
  (normalised mode) coincide.
  */
  Difference_curvature_tensor_metric(const Surface& s, const Grid& grid, const FT& delta, const FT& delta_dc,
                                     Difference_curvature_mode mode = Difference_curvature_mode::NORMALISED,
                                     const FT& exponent = FT(1),
                                     Difference_curvature_transport transport =
                                       Difference_curvature_transport::MINIMAL_ROTATION)
    : s_(s), grid_(&grid), delta_(delta), delta_dc_(delta_dc), p_(exponent), mode_(mode), transport_(transport)
  {
    internal::check_curvature_metric_parameters(delta, exponent);
    internal::check_difference_curvature_delta(delta_dc);
    internal::check_grid_matches_surface(s, grid);
    compute();
  }

  /// \name Access
  /// @{

  /// The tensor `M_uv` at node `n` (a look-up; `uv` is not read: the field is defined at the
  /// grid's nodes). Constant time.
  /// \pre `n` is a node of the grid.
  template <class Index>
  Matrix operator()(Index n, const Coordinates& /* uv */) const
  {
    CGAL_precondition(grid_->is_node(Node_index(n)));
    return internal::unpack<FT, 2>(m_[std::size_t(n)]);
  }

  /// The differences `(l_u^+, l_u^-, l_v^+, l_v^-)` at node `n` (normalised or raw, as the
  /// mode says; a missing side holds the other side's value). Constant time.
  /// \pre `n` is a node of the grid.
  const Differences& differences(Node_index n) const
  {
    CGAL_precondition(grid_->is_node(n));
    return l_[std::size_t(n)];
  }

  /// The eigenvalues `(g_1, g_2)` of `C = T^T T` at node `n`, `g_1 >= g_2 >= 0`. Constant time.
  /// \pre `n` is a node of the grid.
  const Eigenvalues& eigenvalues(Node_index n) const
  {
    CGAL_precondition(grid_->is_node(n));
    return g_[std::size_t(n)];
  }

  /// The tangent-plane tensor `MDC3 = J M_uv J^T` at node `n` (null along the normal).
  /// Constant time (one evaluation of the surface's jet).
  /// \pre `n` is a node of the grid.
  Matrix3 tangent_tensor(Node_index n) const
  {
    CGAL_precondition(grid_->is_node(n));
    const Coordinates uv = grid_->coordinates(n);
    const Parametric_geometry<Traits> g = compute_parametric_geometry(s_, uv[0], uv[1]);
    return tangent_tensor_from_parameter<FT>(g.J, (*this)(n, uv));
  }

  /// The surface.
  const Surface& surface() const { return s_; }
  /// The grid.
  const Grid& grid() const { return *grid_; }
  /// The offset `delta` of MC.
  FT delta() const { return delta_; }
  /// The offset `delta_DC` of MDC.
  FT delta_dc() const { return delta_dc_; }
  /// The exponent `p` of MC.
  FT exponent() const { return p_; }
  /// The mode.
  Difference_curvature_mode mode() const { return mode_; }
  /// The transport.
  Difference_curvature_transport transport() const { return transport_; }
  /// @}

private:
  /// \cond SKIP_IN_MANUAL
  typedef Eigen::Matrix<FT, 3, 1> Vector3;
  typedef Eigen::Matrix<FT, 2, 1> Vector2;

  void compute()
  {
    const Grid& grid = *grid_;
    const std::size_t slots = grid.number_of_slots();
    // First pass: the point, normal and MC tangent tensor of every node, which the second pass
    // reads at the neighbours.
    std::vector<Vector3> point(slots), normal(slots);
    std::vector<internal::Packed_symmetric<FT, 3>> mc(slots);
    for(std::size_t i = 0; i < slots; ++i) {
      const Node_index n = Node_index(i);
      if(!grid.is_node(n))
        continue;
      const Coordinates uv = grid.coordinates(n);
      const Parametric_geometry<Traits> g = compute_parametric_geometry(s_, uv[0], uv[1]);
      point[i] = g.point;
      normal[i] = g.normal;
      mc[i] = internal::pack<FT, 3>(curvature_tangent_tensor(g, delta_, p_));
    }

    m_.assign(slots, internal::Packed_symmetric<FT, 2>());
    l_.assign(slots, Differences());
    g_.assign(slots, Eigenvalues());
    for(std::size_t i = 0; i < slots; ++i) {
      const Node_index n = Node_index(i);
      if(!grid.is_node(n))
        continue;
      const Coordinates uv = grid.coordinates(n);
      const Parametric_geometry<Traits> g = compute_parametric_geometry(s_, uv[0], uv[1]);
      const Matrix3 M3 = internal::unpack<FT, 3>(mc[i]);

      // Orthonormal tangent frame (f1, f2) at x: C is computed in it.
      const Vector3 t[2] = {g.J.col(0) / g.J.col(0).norm(), g.J.col(1) / g.J.col(1).norm()};
      const Vector3 f1 = t[0], f2 = g.normal.cross(f1);
      Eigen::Matrix<FT, 2, 2> C = Eigen::Matrix<FT, 2, 2>::Zero();
      Differences& l = l_[i];
      for(int a = 0; a < 2; ++a) {
        FT side[2];
        bool has[2];
        for(int k = 0; k < 2; ++k) {
          typename Grid::Offset o;
          o[a] = (k == 0) ? 1 : -1;
          o[1 - a] = 0;
          const Node_index nb = grid.neighbor(n, o);
          has[k] = (nb != Grid::null_node);
          side[k] = has[k] ? difference(n, nb, M3, point, normal, mc) : FT(0);
        }
        // At a border, reuse the available side (method notes, section 2).
        if(!has[0] && has[1]) side[0] = side[1];
        if(!has[1] && has[0]) side[1] = side[0];
        l[2 * a] = side[0];
        l[2 * a + 1] = side[1];
        // Rows l^+ t and l^- (-t) of T: their contribution to T^T T is (l+^2 + l-^2) t t^T.
        Vector2 c;
        c << t[a].dot(f1), t[a].dot(f2);
        C += (side[0] * side[0] + side[1] * side[1]) * (c * c.transpose());
      }

      // Eigenvalues of the symmetric 2 x 2 C, in closed form.
      const FT mid = (C(0, 0) + C(1, 1)) / FT(2), h = (C(0, 0) - C(1, 1)) / FT(2);
      const FT c01 = (C(0, 1) + C(1, 0)) / FT(2);
      const FT d = CGAL::sqrt(h * h + c01 * c01);
      FT g2 = mid - d;
      if(g2 < FT(0)) g2 = FT(0); // C is positive semi-definite; only rounding makes this negative
      g_[i] = Eigenvalues{{mid + d, g2}};

      // sum_k w_k w_k^T / (delta_DC + g_k) = (delta_DC I + C)^-1 on the tangent plane.
      Eigen::Matrix<FT, 2, 2> A = C;
      A(0, 0) += delta_dc_;
      A(1, 1) += delta_dc_;
      A(0, 1) = A(1, 0) = c01;
      const FT det = A(0, 0) * A(1, 1) - c01 * c01;
      Eigen::Matrix<FT, 2, 2> Ai;
      Ai << A(1, 1) / det, -c01 / det, -c01 / det, A(0, 0) / det;
      Eigen::Matrix<FT, 3, 2> F;
      F.col(0) = f1;
      F.col(1) = f2;
      const Matrix3 mdc3 = F * Ai * F.transpose();
      m_[i] = internal::pack<FT, 2>(parameter_tensor_from_tangent<FT>(g.J, g.G, mdc3));
    }
  }

  FT difference(Node_index n, Node_index nb, const Matrix3& M3, const std::vector<Vector3>& point,
                const std::vector<Vector3>& normal,
                const std::vector<internal::Packed_symmetric<FT, 3>>& mc) const
  {
    Matrix3 other = internal::unpack<FT, 3>(mc[nb]);
    if(transport_ == Difference_curvature_transport::MINIMAL_ROTATION) {
      Matrix3 R;
      if(!internal::minimal_rotation<FT>(normal[nb], normal[n], R))
        throw Invalid_input("difference-curvature metric: the normals at " + grid_->describe(n) + " and at its neighbour " +
                            grid_->describe(nb) + " are opposite (the grid is too coarse for the surface)");
      other = R * other * R.transpose();
    }
    FT l = (M3 - other).norm(); // Frobenius norm (eq. 5)
    if(mode_ == Difference_curvature_mode::NORMALISED) {
      const FT dist = (point[nb] - point[n]).norm();
      if(!(dist > FT(0)))
        throw Invalid_input("difference-curvature metric: " + grid_->describe(n) + " and its neighbour " +
                            grid_->describe(nb) + " are the same point of the surface; normalised mode divides by their distance");
      l /= dist;
    }
    return l;
  }

  Surface s_;
  const Grid* grid_;
  FT delta_, delta_dc_, p_;
  Difference_curvature_mode mode_;
  Difference_curvature_transport transport_;
  std::vector<internal::Packed_symmetric<FT, 2>> m_;
  std::vector<Differences> l_;
  std::vector<Eigenvalues> g_;
  /// \endcond
};

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_METRIC_DIFFERENCE_CURVATURE_TENSOR_H
