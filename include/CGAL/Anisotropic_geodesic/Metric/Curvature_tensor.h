// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_METRIC_CURVATURE_TENSOR_H
#define CGAL_ANISOTROPIC_GEODESIC_METRIC_CURVATURE_TENSOR_H

#include <CGAL/Anisotropic_geodesic/Errors.h>
#include <CGAL/Anisotropic_geodesic/Geometry/Parametric_geometry.h>
#include <CGAL/Anisotropic_geodesic/internal/check_parameters.h>

#include <CGAL/number_utils.h>

#include <Eigen/Core>

#include <cmath>
#include <sstream>
#include <string>

namespace CGAL {
namespace Anisotropic_geodesic {
namespace internal {

template <class FT>
void check_curvature_metric_parameters(const FT& delta, const FT& exponent)
{
  const double d = CGAL::to_double(delta), p = CGAL::to_double(exponent);
  // `!(d > 0)` rejects NaN too.
  if(!std::isfinite(d) || !(d > 0)) {
    throw Invalid_input(internal::precise_error_message("curvature metric: delta = ", d,
        " must be finite and positive (it bounds the speed 1/(delta + |k|))"));
  }
  if(!std::isfinite(p) || !(p > 0)) {
    throw Invalid_input(internal::precise_error_message("curvature metric: exponent p = ", p,
        " must be finite and positive"));
  }
}

} // namespace internal

/*!
\ingroup PkgAnisotropicGeodesicMetrics

\brief Maps a tensor `M3` of the tangent plane (3 x 3, acting on tangent vectors) to parameter
coordinates: `M_uv = G^-1 J^T M3 J G^-1` (method notes, section 1).

This is the map for which the dual cost is preserved: a parameter velocity `w` is the tangent
vector `J w`, and `w^T M_uv^-1 w = (J w)^T M3^-1 (J w)` for `M3` restricted to the tangent
plane. `M3` = identity gives `G^-1`, the isotropic surface-geodesic metric. Constant time.

\tparam FT the number type
\param J the Jacobian `[S_u S_v]`
\param G the first fundamental form `J^T J`, invertible
\param M3 a symmetric 3 x 3 tensor; only its restriction to the tangent plane matters
*/
template <class FT>
Eigen::Matrix<FT, 2, 2> parameter_tensor_from_tangent(const Eigen::Matrix<FT, 3, 2>& J,
                                                      const Eigen::Matrix<FT, 2, 2>& G,
                                                      const Eigen::Matrix<FT, 3, 3>& M3)
{
  const FT det = G(0, 0) * G(1, 1) - G(0, 1) * G(1, 0);
  Eigen::Matrix<FT, 2, 2> Gi;
  Gi << G(1, 1) / det, -G(0, 1) / det, -G(1, 0) / det, G(0, 0) / det;
  const Eigen::Matrix<FT, 2, 2> m = Gi * (J.transpose() * M3 * J) * Gi;
  // Symmetrised: the solver rejects tensors that are not symmetric to 1e-10, and the product
  // above is symmetric only up to rounding.
  return FT(0.5) * (m + m.transpose());
}

/*!
\ingroup PkgAnisotropicGeodesicMetrics

\brief The tangent-plane tensor of a parameter tensor: `M3 = J M_uv J^T`, the inverse of
`parameter_tensor_from_tangent()` on tangent tensors (its normal direction is a null direction).
Constant time.
*/
template <class FT>
Eigen::Matrix<FT, 3, 3> tangent_tensor_from_parameter(const Eigen::Matrix<FT, 3, 2>& J,
                                                      const Eigen::Matrix<FT, 2, 2>& M_uv)
{
  return J * M_uv * J.transpose();
}

/*!
\ingroup PkgAnisotropicGeodesicMetrics

\brief The curvature metric MC of the paper in parameter coordinates at a point of geometry `g`:
`M3 = sum_i s(k_i) e_i e_i^T` with `s(k) = 1 / (delta + |k|)^p`, mapped to `M_uv`.

For `p = 1` (the paper's default) the tensor is computed without eigenvectors, so that it is
well defined and continuous at umbilics (method notes, section 1):
`M_uv = alpha G^-1 + beta G^-1 B G^-1`, `alpha = f1 - beta k1`, `f_i = 1 / (delta + |k_i|)`,
and `beta = (|k2| - |k1|) / ((k1 - k2)(delta + |k1|)(delta + |k2|))`. When `k1 k2 >= 0` this
fraction equals `-sign(k1 + k2) f1 f2` exactly, which is used instead: it has no `0/0` at
`k1 = k2`, and at an umbilic (`B = k G`) it gives `M_uv = f G^-1`. When `k1 k2 < 0`,
`k1 - k2 > max(|k1|, |k2|)` so the fraction is well conditioned.

For `p != 1` the form is `M_uv = G^-1 J^T M3 J G^-1` over the principal frame `e1`, `e2` of `g`;
there the eigenvectors are arbitrary at umbilics but `s(k1) = s(k2)` makes the result
independent of them.

Along a principal direction the cost per unit length is `1 / sqrt(s(k_i))`
(method notes, section 0). Constant time.

\param g the geometry at the point (from `compute_parametric_geometry()`)
\param delta the absolute offset `delta > 0` (units 1/length)
\param exponent the exponent `p > 0`
\throws Invalid_input naming `delta` or `p` if it is not finite and positive (also NaN).
*/
template <class Traits>
Eigen::Matrix<typename Traits::FT, 2, 2>
curvature_parameter_tensor(const Parametric_geometry<Traits>& g, const typename Traits::FT& delta,
                           const typename Traits::FT& exponent = typename Traits::FT(1))
{
  typedef typename Traits::FT FT;
  internal::check_curvature_metric_parameters(delta, exponent);
  const FT k1 = g.k1, k2 = g.k2;
  const FT f1 = FT(1) / (delta + CGAL::abs(k1)), f2 = FT(1) / (delta + CGAL::abs(k2));
  if(exponent == FT(1)) {
    FT beta;
    if(k1 * k2 >= FT(0))
      beta = -internal::sign_of(k1 + k2) * f1 * f2;
    else
      beta = (CGAL::abs(k2) - CGAL::abs(k1)) * f1 * f2 / (k1 - k2);
    const FT alpha = f1 - beta * k1;
    const Eigen::Matrix<FT, 2, 2> m = alpha * g.G_inverse + beta * (g.G_inverse * g.B * g.G_inverse);
    return FT(0.5) * (m + m.transpose());
  }
  const double p = CGAL::to_double(exponent);
  const FT s1 = FT(std::pow(CGAL::to_double(f1), p)), s2 = FT(std::pow(CGAL::to_double(f2), p));
  const Eigen::Matrix<FT, 3, 3> M3 = s1 * g.e1 * g.e1.transpose() + s2 * g.e2 * g.e2.transpose();
  return parameter_tensor_from_tangent<FT>(g.J, g.G, M3);
}

/*!
\ingroup PkgAnisotropicGeodesicMetrics

\brief The curvature metric MC as a tangent-plane tensor: `J M_uv J^T` with `M_uv` from
`curvature_parameter_tensor()`, which is `sum_i s(k_i) e_i e_i^T` (null along the normal).
Constant time.

\throws Invalid_input naming `delta` or `p` if it is not finite and positive.
*/
template <class Traits>
Eigen::Matrix<typename Traits::FT, 3, 3>
curvature_tangent_tensor(const Parametric_geometry<Traits>& g, const typename Traits::FT& delta,
                         const typename Traits::FT& exponent = typename Traits::FT(1))
{
  typedef typename Traits::FT FT;
  return tangent_tensor_from_parameter<FT>(g.J, curvature_parameter_tensor(g, delta, exponent));
}

/*!
\ingroup PkgAnisotropicGeodesicMetrics

\brief The isotropic metric of a parametric surface, `M_uv = G^-1`, over a 2D grid whose
coordinates are `(u, v)`: with it the solver computes ordinary geodesic distances on the surface.

\tparam Surface a model of `ParametricSurface_3`

\cgalModels `TensorField`
*/
template <class Surface>
class Isotropic_surface_metric
{
public:
  /// The traits class of the surface.
  typedef typename Surface::Traits Traits;
  /// The number type.
  typedef typename Traits::FT FT;
  /// The tensor type.
  typedef Eigen::Matrix<FT, 2, 2> Matrix;
  /// The coordinate type `(u, v)`.
  typedef Eigen::Matrix<FT, 2, 1> Coordinates;
  /// The field varies from node to node.
  static constexpr bool is_constant = false;
  /// The default `Fim_options::front_width` of `Fast_iterative_method` for this metric: on the
  /// grids of parametric surfaces a width of 1 halves the updates per node (see `Fim_options`).
  static constexpr double default_front_width = 1;

  /// Creates the metric of `s` (copied).
  explicit Isotropic_surface_metric(const Surface& s) : s_(s) {}

  /// The tensor `G^-1` at parameter point `uv`. Constant time.
  /// \throws Invalid_input naming `(u, v)` where `G` is singular.
  template <class Node_index>
  Matrix operator()(Node_index /* n */, const Coordinates& uv) const
  {
    return internal::parametric_geometry<Traits>(s_.jet(uv[0], uv[1]), uv[0], uv[1], 1e-8, false).G_inverse;
  }

  /// The surface.
  const Surface& surface() const { return s_; }

private:
  Surface s_;
};

/*!
\ingroup PkgAnisotropicGeodesicMetrics

\brief The curvature metric MC of the paper over a 2D grid whose coordinates are `(u, v)`:
at each node the tensor `curvature_parameter_tensor()` of the surface's exact geometry there.

\tparam Surface a model of `ParametricSurface_3`

\cgalModels `TensorField`
*/
template <class Surface>
class Curvature_tensor_metric
{
public:
  /// The traits class of the surface.
  typedef typename Surface::Traits Traits;
  /// The number type.
  typedef typename Traits::FT FT;
  /// The tensor type.
  typedef Eigen::Matrix<FT, 2, 2> Matrix;
  /// The coordinate type `(u, v)`.
  typedef Eigen::Matrix<FT, 2, 1> Coordinates;
  /// The field varies from node to node.
  static constexpr bool is_constant = false;
  /// The default `Fim_options::front_width` of `Fast_iterative_method` for this metric: on the
  /// grids of parametric surfaces a width of 1 halves the updates per node (see `Fim_options`).
  static constexpr double default_front_width = 1;

  /// Creates the metric of `s` (copied) with offset `delta` (absolute) and exponent `p`.
  /// \throws Invalid_input naming `delta` or `p` unless both are finite and positive.
  Curvature_tensor_metric(const Surface& s, const FT& delta, const FT& exponent = FT(1))
    : s_(s), delta_(delta), p_(exponent)
  {
    internal::check_curvature_metric_parameters(delta, exponent);
  }

  /// The tensor `M_uv` at parameter point `uv`. Constant time.
  /// \throws Invalid_input naming `(u, v)` where `G` is singular.
  template <class Node_index>
  Matrix operator()(Node_index /* n */, const Coordinates& uv) const
  {
    // (p = 1 uses the eigenvector-free form: no principal directions needed)
    return curvature_parameter_tensor(
        internal::parametric_geometry<Traits>(s_.jet(uv[0], uv[1]), uv[0], uv[1], 1e-8, p_ != FT(1)), delta_, p_);
  }

  /// The Gaussian curvature `K = k1 k2` at parameter point `uv`, from the exact jet: the optional
  /// `TensorField` member by which `Shape_cluster_segmentation::segment()` orders the seeds by
  /// `|K|` (the paper's order for MC, section 5.1). Constant time.
  /// \throws Invalid_input naming `(u, v)` where `G` is singular.
  template <class Node_index>
  FT gaussian_curvature(Node_index /* n */, const Coordinates& uv) const
  {
    return compute_parametric_geometry(s_, uv[0], uv[1]).gaussian_curvature;
  }

  /// The tangent-plane tensor `M3 = J M_uv J^T` at parameter point `uv` (for output and for the
  /// difference-curvature tensor, which compares tangent tensors). Constant time.
  Eigen::Matrix<FT, 3, 3> tangent_tensor(const Coordinates& uv) const
  {
    return curvature_tangent_tensor(compute_parametric_geometry(s_, uv[0], uv[1]), delta_, p_);
  }

  /// The surface.
  const Surface& surface() const { return s_; }
  /// The offset `delta`.
  FT delta() const { return delta_; }
  /// The exponent `p`.
  FT exponent() const { return p_; }

private:
  Surface s_;
  FT delta_, p_;
};

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_METRIC_CURVATURE_TENSOR_H
