// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_METRIC_IMPLICIT_CURVATURE_TENSOR_H
#define CGAL_ANISOTROPIC_GEODESIC_METRIC_IMPLICIT_CURVATURE_TENSOR_H

#include <CGAL/Anisotropic_geodesic/Errors.h>
#include <CGAL/Anisotropic_geodesic/Geometry/Implicit_geometry.h>
#include <CGAL/Anisotropic_geodesic/internal/check_parameters.h>

#include <CGAL/number_utils.h>

#include <Eigen/Core>

#include <cmath>
#include <sstream>
#include <string>

namespace CGAL {
namespace Anisotropic_geodesic {

/*!
\ingroup PkgAnisotropicGeodesicMetrics
\brief How the offset `delta` of the speed `1/(delta + |k|)` is given: it has units of 1/length.
*/
enum class Delta_scale
{
  /// `delta` is used as given.
  ABSOLUTE,
  /// `delta` is dimensionless; the offset used is `delta / L`, `L` the diagonal of the
  /// oracle's bounding box, so that scaling the shape scales the metric consistently.
  RELATIVE_TO_DIAGONAL,
  /// \cond SKIP_IN_MANUAL
  // The spellings before the package took CGAL's upper-case enumerators.
  Absolute [[deprecated("use Delta_scale::ABSOLUTE")]] = ABSOLUTE,
  Relative_to_diagonal [[deprecated("use Delta_scale::RELATIVE_TO_DIAGONAL")]] = RELATIVE_TO_DIAGONAL
  /// \endcond
};

/*!
\ingroup PkgAnisotropicGeodesicMetrics

\brief The curvature tensor MV of an implicit surface (paper section 6, method notes section 3)
as a 3 x 3 tensor field over the nodes of a 3D grid (a narrow band of `Regular_grid_3`):
at node `x`, from the level set of the oracle through `x` (`compute_implicit_geometry()`),

`MV(x) = s(k1) e1 e1^T + s(k2) e2 e2^T + eps n n^T`, with `s(k) = 1 / (delta + |k|)^p`.

`p = 1` (default) is the paper's: `s` is then a squared speed of the dual cost
(`1/sqrt(s)` per unit length along a principal direction); `p = 2` makes `s` a true speed.

The normal term keeps `MV` positive definite. The paper's `eps ~ 0` decouples the level sets and
makes the solve ill-posed; the default is `eps = 0.1 min(s(k1), s(k2))` (`set_normal_factor()`),
or an absolute value (`set_normal_speed()`). Measured with a first-order band solver (method notes,
section 3): `eps = 0.01 s` gives +63% error, `eps = 0.1 s` about +14% on a 3-cell band and +1-4%
with a band of about `sqrt(dx)` cells; use it with a band of at least 8 cells
(`make_implicit_band()`). The reference values use `eps = min(s1, s2)` (factor 1).

\tparam Oracle a model of `ImplicitSurfaceOracle_3`

\cgalModels `TensorField`
*/
template <class Oracle>
class Implicit_curvature_tensor_metric
{
public:
  /// \name Types
  /// @{

  /// The traits class of the oracle.
  typedef typename Oracle::Traits Traits;
  /// The number type.
  typedef typename Oracle::FT FT;
  /// The tensor type.
  typedef Eigen::Matrix<FT, 3, 3> Matrix;
  /// The coordinate type (3D points).
  typedef Eigen::Matrix<FT, 3, 1> Coordinates;
  /// @}

  /// The field varies from node to node.
  static constexpr bool is_constant = false;

  /// \name Creation
  /// @{

  /*!
  The metric of `oracle` (copied) with offset `delta` (absolute, or relative to the bounding-box
  diagonal according to `scale`) and exponent `p`; normal factor 0.1.
  \throws Invalid_input naming `delta` or `p` unless both are finite and positive.
  */
  Implicit_curvature_tensor_metric(const Oracle& oracle, const FT& delta, const FT& exponent = FT(1),
                                   Delta_scale scale = Delta_scale::ABSOLUTE)
    : o_(oracle), p_(exponent)
  {
    const double d = CGAL::to_double(delta), p = CGAL::to_double(exponent);
    if(!std::isfinite(d) || !(d > 0)) {
      throw Invalid_input(internal::precise_error_message("Implicit_curvature_tensor_metric: delta = ", d,
          " must be finite and positive (it bounds the speed 1/(delta + |k|))"));
    }
    if(!std::isfinite(p) || !(p > 0)) {
      throw Invalid_input(internal::precise_error_message("Implicit_curvature_tensor_metric: exponent p = ", p,
          " must be finite and positive"));
    }
    delta_ = delta;
    if(scale == Delta_scale::RELATIVE_TO_DIAGONAL) {
      const auto box = oracle.bounding_box();
      using std::sqrt;
      delta_ = delta / sqrt((box.second - box.first).squaredNorm());
    }
  }
  /// @}

  /// \name Settings
  /// @{

  /*!
  Sets `eps = factor * min(s(k1), s(k2))` (relative mode, the default, with factor 0.1).
  \throws Invalid_input naming `factor` unless finite and positive.
  */
  void set_normal_factor(const FT& factor)
  {
    check_positive("normal factor", factor);
    factor_ = factor;
    absolute_ = false;
  }

  /*!
  Sets an absolute `eps`, the same at every node.
  \throws Invalid_input naming `eps` unless finite and positive.
  */
  void set_normal_speed(const FT& eps)
  {
    check_positive("normal speed eps", eps);
    eps_ = eps;
    absolute_ = true;
  }
  /// @}

  /// \name Evaluation
  /// @{

  /// The speed `s(k) = 1 / (delta + |k|)^p`.
  FT speed(const FT& k) const
  {
    const FT base = delta_ + CGAL::abs(k);
    if(p_ == FT(1))
      return FT(1) / base;
    using std::pow;
    return FT(1) / pow(base, p_);
  }

  /// The tensor `MV` from a precomputed geometry.
  Matrix tensor(const Implicit_geometry<Traits>& g) const
  {
    const FT s1 = speed(g.k1), s2 = speed(g.k2);
    const FT eps = absolute_ ? eps_ : factor_ * (std::min)(s1, s2);
    const Matrix m = s1 * g.e1 * g.e1.transpose() + s2 * g.e2 * g.e2.transpose() +
                     eps * g.normal * g.normal.transpose();
    // Symmetric up to rounding; the solver requires symmetry to 1e-10.
    return FT(0.5) * (m + m.transpose());
  }

  /// The tensor `MV` at point `x`, from the level set through `x`. Constant time.
  /// \throws Invalid_input naming `x` where the gradient of the oracle vanishes or is not finite.
  Matrix tensor(const Coordinates& x) const { return tensor(compute_implicit_geometry(o_, x)); }

  /// The tensor at node `n` of coordinates `x`: `tensor(x)`.
  template <class Node_index>
  Matrix operator()(Node_index /* n */, const Coordinates& x) const
  {
    return tensor(x);
  }
  /// @}

  /// \name Access
  /// @{

  /// The oracle.
  const Oracle& oracle() const { return o_; }
  /// The absolute offset `delta` used (after the relative scaling, if any).
  FT delta() const { return delta_; }
  /// The exponent `p`.
  FT exponent() const { return p_; }
  /// Whether `eps` is absolute (`set_normal_speed()`) rather than relative.
  bool has_absolute_normal_speed() const { return absolute_; }
  /// The normal factor (relative mode).
  FT normal_factor() const { return factor_; }
  /// The absolute normal speed (absolute mode).
  FT normal_speed() const { return eps_; }
  /// @}

private:
  static void check_positive(const char* name, const FT& v)
  {
    const double d = CGAL::to_double(v);
    if(!std::isfinite(d) || !(d > 0)) {
      throw Invalid_input(internal::precise_error_message("Implicit_curvature_tensor_metric: ", name, " = ", d,
          " must be finite and positive"));
    }
  }

  Oracle o_;
  FT delta_, p_;
  FT factor_ = FT(0.1);
  FT eps_ = FT(0);
  bool absolute_ = false;
};

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_METRIC_IMPLICIT_CURVATURE_TENSOR_H
