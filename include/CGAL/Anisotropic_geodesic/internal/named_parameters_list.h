// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// The named parameters of the package (see Named_parameters.h), as CGAL_AG_NAMED_PARAMETER(name,
// tag): included twice there, for the member functions that chain them and for the free functions.
// No include guard, on purpose.

// The package's own names.
CGAL_AG_NAMED_PARAMETER(tolerance, internal::np_tags::tolerance_t)
CGAL_AG_NAMED_PARAMETER(stop_distance, internal::np_tags::stop_distance_t)
CGAL_AG_NAMED_PARAMETER(path_step, internal::np_tags::path_step_t)
CGAL_AG_NAMED_PARAMETER(finish_radius, internal::np_tags::finish_radius_t)
CGAL_AG_NAMED_PARAMETER(number_of_levels, internal::np_tags::number_of_levels_t)
CGAL_AG_NAMED_PARAMETER(cluster_radius, internal::np_tags::cluster_radius_t)
CGAL_AG_NAMED_PARAMETER(maximum_distance, internal::np_tags::maximum_distance_t)
// CGAL's names that the package reads with CGAL's meaning.
CGAL_AG_NAMED_PARAMETER(number_of_iterations, CGAL::internal_np::number_of_iterations_t)
CGAL_AG_NAMED_PARAMETER(callback, CGAL::internal_np::callback_t)
CGAL_AG_NAMED_PARAMETER(algorithm, CGAL::internal_np::algorithm_t)
CGAL_AG_NAMED_PARAMETER(projection_functor, CGAL::internal_np::projection_functor_t)
CGAL_AG_NAMED_PARAMETER(scalar_map, CGAL::internal_np::scalar_t)
CGAL_AG_NAMED_PARAMETER(vertex_point_map, CGAL::internal_np::vertex_point_t)
