// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_PREDICATES_SIDE_OF_IMPLICIT_SURFACE_3_H
#define CGAL_ANISOTROPIC_GEODESIC_PREDICATES_SIDE_OF_IMPLICIT_SURFACE_3_H

#include <CGAL/Anisotropic_geodesic/Errors.h>
#include <CGAL/Anisotropic_geodesic/internal/check_parameters.h>

#include <CGAL/Algebraic_structure_traits.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/Lazy_exact_nt.h>
#include <CGAL/Uncertain.h>
#include <CGAL/enum.h>
#include <CGAL/number_utils.h>

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>
#include <type_traits>

namespace CGAL {
namespace Anisotropic_geodesic {

/// \cond SKIP_IN_MANUAL
namespace internal {

// The exact number type in which the coordinates of a kernel point are represented exactly:
// the exact type of a lazy number, the type itself if it is exact, `Exact_rational` for doubles
// (every finite double is a rational number).
template <class FT, bool exact = CGAL::Algebraic_structure_traits<FT>::Is_exact::value>
struct Exact_coordinate
{
  typedef CGAL::Exact_rational type;
  static type convert(const FT& x) { return type(CGAL::to_double(x)); }
};

template <class FT>
struct Exact_coordinate<FT, true>
{
  typedef FT type;
  static const FT& convert(const FT& x) { return x; }
};

template <class ET>
struct Exact_coordinate<CGAL::Lazy_exact_nt<ET>, true>
{
  typedef ET type;
  static const ET& convert(const CGAL::Lazy_exact_nt<ET>& x) { return CGAL::exact(x); }
};

} // namespace internal
/// \endcond

/*!
\ingroup PkgAnisotropicGeodesicPredicates

\brief The certified side of a point with respect to the iso-surface `f = iso` of an oracle:
`ON_POSITIVE_SIDE` inside (where `f - iso > 0`, the package's convention),
`ON_ORIENTED_BOUNDARY` exactly on the surface, `ON_NEGATIVE_SIDE` outside.

The oracle's `evaluate()` is run first with interval arithmetic (`CGAL::Interval_nt<false>`
under `CGAL::Protect_FPU_rounding`); only when the interval contains 0 is it run again in an
exact number type (the exact type of the kernel's lazy `FT` for
`CGAL::Exact_predicates_exact_constructions_kernel`, `CGAL::Exact_rational` for a kernel on
`double`, whose coordinates are rational numbers exactly), as `CGAL::Filtered_predicate` does.
The answer is therefore exact for the point's coordinates *as represented*: the double nearest
to 0.6 is not 3/5, and `(0.6, 0.8, 0)` in doubles is outside the unit sphere, while
`(3/5, 4/5, 0)` built with an exact kernel is on it.

The object counts its calls and its exact re-evaluations (not thread-safe: use one object per thread).

\tparam Oracle a model of `ImplicitSurfaceOracleWithExactSign_3` (its parameters are doubles)
\tparam Kernel the kernel of the query points; default `Oracle::Traits::Kernel`
*/
template <class Oracle, class Kernel = typename Oracle::Traits::Kernel>
class Side_of_implicit_surface_3
{
public:
  /// \name Types
  /// @{

  /// The point type of the queries.
  typedef typename Kernel::Point_3 Point_3;
  /// The result type.
  typedef CGAL::Oriented_side result_type;
  /// @}

  /// Creates the predicate for `oracle` (copied).
  explicit Side_of_implicit_surface_3(const Oracle& oracle) : o_(oracle) {}

  /// \name Predicates
  /// @{

  /*!
  The side of `p`: `ON_POSITIVE_SIDE` inside, `ON_ORIENTED_BOUNDARY` on, `ON_NEGATIVE_SIDE`
  outside. Constant time (exact arithmetic only in the rare ambiguous cases).
  \throws Invalid_input naming `p` if a coordinate is not finite.
  */
  CGAL::Oriented_side operator()(const Point_3& p) const { return side(p.x(), p.y(), p.z()); }

  /*!
  The side of the point of coordinates `x` (the oracle's vector type).
  \throws Invalid_input naming `x` if a coordinate is not finite.
  */
  CGAL::Oriented_side operator()(const typename Oracle::Vector& x) const { return side(x[0], x[1], x[2]); }

  /// The sign of `f - iso` at `p`: `POSITIVE` inside, `ZERO` on the surface, `NEGATIVE` outside.
  CGAL::Sign sign(const Point_3& p) const { return CGAL::Sign(int(side(p.x(), p.y(), p.z()))); }
  /// @}

  /// \name Statistics
  /// @{

  /// The number of queries so far.
  std::size_t number_of_calls() const { return calls_; }
  /// The number of queries that the interval filter could not decide (evaluated exactly).
  std::size_t number_of_exact_evaluations() const { return exact_; }
  /// Resets both counters.
  void reset_statistics() const { calls_ = exact_ = 0; }
  /// @}

  /// The oracle.
  const Oracle& oracle() const { return o_; }

private:
  template <class T>
  CGAL::Oriented_side side(const T& x, const T& y, const T& z) const
  {
    const std::pair<double, double> ix = CGAL::to_interval(x), iy = CGAL::to_interval(y), iz = CGAL::to_interval(z);
    if(!(std::isfinite(ix.first) && std::isfinite(ix.second) && std::isfinite(iy.first) && std::isfinite(iy.second) &&
         std::isfinite(iz.first) && std::isfinite(iz.second))) {
      throw Invalid_input(internal::precise_error_message("Side_of_implicit_surface_3: the point (",
          CGAL::to_double(x), ", ", CGAL::to_double(y), ", ", CGAL::to_double(z), ") has a non-finite coordinate"));
    }
    ++calls_;
    {
      // Interval_nt<false> needs the rounding mode towards +infinity, set here once for the whole
      // evaluation (and restored at the end of the block).
      CGAL::Protect_FPU_rounding<true> protect;
      try {
        typedef CGAL::Interval_nt<false> I;
        const CGAL::Uncertain<CGAL::Sign> s = CGAL::sign(o_.template evaluate<I>(I(ix), I(iy), I(iz)));
        if(CGAL::is_certain(s))
          return CGAL::Oriented_side(int(CGAL::get_certain(s)));
      } catch(CGAL::Uncertain_conversion_exception&) {
      }
    }
    ++exact_;
    typedef internal::Exact_coordinate<T> EC;
    typedef typename EC::type ET;
    const ET v = o_.template evaluate<ET>(ET(EC::convert(x)), ET(EC::convert(y)), ET(EC::convert(z)));
    return CGAL::Oriented_side(int(CGAL::sign(v)));
  }

  Oracle o_;
  mutable std::size_t calls_ = 0, exact_ = 0;
};

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_PREDICATES_SIDE_OF_IMPLICIT_SURFACE_3_H
