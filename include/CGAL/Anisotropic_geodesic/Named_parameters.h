// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_NAMED_PARAMETERS_H
#define CGAL_ANISOTROPIC_GEODESIC_NAMED_PARAMETERS_H

/// \file Named_parameters.h
/// The named parameters of the package's free functions.

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <type_traits>
#include <utility>

namespace CGAL {
namespace Anisotropic_geodesic {

/// \cond SKIP_IN_MANUAL
// The tags of the package's own names (CGAL's are in CGAL::internal_np).
namespace internal {
namespace np_tags {
enum tolerance_t { tolerance };
enum stop_distance_t { stop_distance };
enum path_step_t { path_step };
enum finish_radius_t { finish_radius };
enum number_of_levels_t { number_of_levels };
enum cluster_radius_t { cluster_radius };
enum maximum_distance_t { maximum_distance };
} // namespace np_tags
} // namespace internal

// CGAL's named-parameter list, with the package's names as members too, so that the names of
// both chain in any order: `AG::parameters::tolerance(1e-10).callback(f).stop_distance(2)`.
template <class T, class Tag, class Base = CGAL::internal_np::No_property>
struct Named_parameters : CGAL::Named_function_parameters<T, Tag, Base>
{
  typedef CGAL::Named_function_parameters<T, Tag, Base> Cgal_parameters;
  Named_parameters(const T& v) : Cgal_parameters(v) {}
  Named_parameters(const T& v, const Base& b) : Cgal_parameters(v, b) {}

#define CGAL_AG_NAMED_PARAMETER(NAME, TAG)                                        \
  template <class K>                                                                 \
  Named_parameters<K, TAG, Cgal_parameters> NAME(const K& k) const                   \
  {                                                                                  \
    return Named_parameters<K, TAG, Cgal_parameters>(k, *this);                      \
  }
#include <CGAL/Anisotropic_geodesic/internal/named_parameters_list.h>
#undef CGAL_AG_NAMED_PARAMETER
};
/// \endcond

/*!
\ingroup PkgAnisotropicGeodesicFunctions

The named parameters of the package's free functions. Each function maps them onto the fields
of its option struct, which holds the defaults and the documentation (`Fim_options`,
`Shape_cluster_options`); the functions list which names they read. The package's own names:

| name               | meaning                                                      | read by |
|--------------------|--------------------------------------------------------------|---------|
| `tolerance`        | `Fim_options::tolerance`, the solver's convergence tolerance | `compute_anisotropic_geodesic_distances()`, `compute_anisotropic_geodesic_distances_on_mesh()`, `segment_into_shape_clusters()` |
| `stop_distance`    | `Fim_options::stop_distance`, the distance where the front stops | the `compute_*()` functions |
| `path_step`        | the largest step of a path tracer (in cells on a grid, as a fraction of the longest edge of a face on a mesh) | `trace_anisotropic_geodesic_path()`, `trace_anisotropic_geodesic_path_on_mesh()` |
| `finish_radius`    | the radius, in cells, of a path's straight finish to a source | `trace_anisotropic_geodesic_path()` |
| `number_of_levels` | `Shape_cluster_options::number_of_levels` | `segment_into_shape_clusters()` |
| `cluster_radius`   | `Shape_cluster_options::epsilons`, the radius of the clusters: an `FT`, or a range of `FT` (one per level) | `segment_into_shape_clusters()` |
| `maximum_distance` | the largest signature distance of a matched pair (partial matching) | `match_shape_clusters()` |

They chain with CGAL's names that keep CGAL's meaning: `number_of_iterations` (a cap on the
iterations or steps), `callback` (the solver's progress callback), `algorithm` (a choice among
variants: the direction field of a path, `Path_direction`, or the reading of the default radius of
a segmentation, `Shape_cluster_radius`), `projection_functor` (the projection of a path onto a surface), `scalar_map`
(the seed key of a segmentation) and `vertex_point_map`. CGAL names used by the package before
with other meanings (`accuracy`, `threshold_distance`, `maximum_number`) are rejected at compile
time with a message naming the replacement.

\code
namespace AG = CGAL::Anisotropic_geodesic;
auto field = AG::compute_anisotropic_geodesic_distances(grid, metric, sources,
                                                        AG::parameters::tolerance(1e-10).stop_distance(2.0));
\endcode
*/
namespace parameters {

/// \cond SKIP_IN_MANUAL
#define CGAL_AG_NAMED_PARAMETER(NAME, TAG)       \
  template <class K>                                \
  Named_parameters<K, TAG> NAME(const K& k)         \
  {                                                 \
    return Named_parameters<K, TAG>(k);             \
  }
#include <CGAL/Anisotropic_geodesic/internal/named_parameters_list.h>
#undef CGAL_AG_NAMED_PARAMETER

// CGAL's defaults and accessors, so that `parameters::` means the same in the package's namespace.
using CGAL::parameters::choose_parameter;
using CGAL::parameters::default_values;
using CGAL::parameters::Default_named_parameters;
using CGAL::parameters::get_parameter;
/// \endcond

} // namespace parameters

/// \cond SKIP_IN_MANUAL
namespace internal {

// Whether the named parameters `NP` contain the tag `Tag`.
template <class NP, class Tag>
constexpr bool has_named_parameter =
    !std::is_same<std::decay_t<decltype(CGAL::parameters::get_parameter(std::declval<const NP&>(), std::declval<Tag>()))>,
                  CGAL::internal_np::Param_not_found>::value;

// CGAL's names that the package read before with another meaning: a compile-time error names
// their replacement.
template <class NP>
constexpr void reject_renamed_parameters()
{
  static_assert(!has_named_parameter<NP, CGAL::internal_np::accuracy_t>,
                "Anisotropic_geodesic: the named parameter accuracy() is gone: use "
                "CGAL::Anisotropic_geodesic::parameters::tolerance() for the solver's tolerance and path_step() for "
                "the step of a path");
  static_assert(!has_named_parameter<NP, CGAL::internal_np::threshold_distance_t>,
                "Anisotropic_geodesic: the named parameter threshold_distance() is gone: use "
                "CGAL::Anisotropic_geodesic::parameters::stop_distance() for the solver, finish_radius() for a path "
                "and cluster_radius() for a segmentation");
  static_assert(!has_named_parameter<NP, CGAL::internal_np::maximum_number_t>,
                "Anisotropic_geodesic: the named parameter maximum_number() is gone: use "
                "CGAL::Anisotropic_geodesic::parameters::number_of_levels()");
}

} // namespace internal
/// \endcond

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_NAMED_PARAMETERS_H
