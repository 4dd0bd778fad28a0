// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_H
#define CGAL_ANISOTROPIC_GEODESIC_H

/// \file Anisotropic_geodesic.h
/// Convenience header: includes every public header of the package, layer by layer (domain,
/// geometry, metric, discretization, local update, solver, field, path, segmentation,
/// signature; IO beside), as the manual's section Architecture describes and
/// scripts/check_layers.py checks.

// Base: the traits, the error types and the resource limits
#include <CGAL/Anisotropic_geodesic/Anisotropic_geodesic_traits.h>
#include <CGAL/Anisotropic_geodesic/Errors.h>
#include <CGAL/Anisotropic_geodesic/Resource_limits.h>
#include <CGAL/Anisotropic_geodesic/Named_parameters.h>

// Domain: parametric and implicit surfaces, volume images
#include <CGAL/Anisotropic_geodesic/Domain/Parametric_surface_jet.h>
#include <CGAL/Anisotropic_geodesic/Domain/Parametric_surfaces.h>
#include <CGAL/Anisotropic_geodesic/Domain/Compound_cylinder.h>
#include <CGAL/Anisotropic_geodesic/Domain/Parametric_surface_from_point_map.h>
#include <CGAL/Anisotropic_geodesic/Domain/Height_field_surface.h>
#include <CGAL/Anisotropic_geodesic/Domain/Bspline_surface.h>
#include <CGAL/Anisotropic_geodesic/Domain/Nurbs_surface.h>
#include <CGAL/Anisotropic_geodesic/Domain/Geometry_image_surface.h>
#include <CGAL/Anisotropic_geodesic/Domain/Implicit_surfaces.h>
#include <CGAL/Anisotropic_geodesic/Domain/Implicit_surface_from_functor.h>
#include <CGAL/Anisotropic_geodesic/Domain/Volume_image.h>
#include <CGAL/Anisotropic_geodesic/Domain/Bspline_volume_oracle.h>

// Geometry: differential geometry of the domains, predicates
#include <CGAL/Anisotropic_geodesic/Geometry/Parametric_geometry.h>
#include <CGAL/Anisotropic_geodesic/Geometry/Implicit_geometry.h>
#include <CGAL/Anisotropic_geodesic/Geometry/Mesh_principal_curvatures.h>
#include <CGAL/Anisotropic_geodesic/Predicates/Side_of_implicit_surface_3.h>

// Metric: tensor fields
#include <CGAL/Anisotropic_geodesic/Metric/Constant_tensor_field.h>
#include <CGAL/Anisotropic_geodesic/Metric/Tensor_field_from_functor.h>
#include <CGAL/Anisotropic_geodesic/Metric/Curvature_tensor.h>
#include <CGAL/Anisotropic_geodesic/Metric/Difference_curvature_tensor.h>
#include <CGAL/Anisotropic_geodesic/Metric/Tangent_tensor_field.h>
#include <CGAL/Anisotropic_geodesic/Metric/Implicit_curvature_tensor.h>
#include <CGAL/Anisotropic_geodesic/Metric/Mesh_curvature_tensor.h>
#include <CGAL/Anisotropic_geodesic/Metric/Mesh_difference_curvature_tensor.h>

// Discretization: grids, bands, meshes and their stencils
#include <CGAL/Anisotropic_geodesic/Discretization/Regular_grid.h>
#include <CGAL/Anisotropic_geodesic/Discretization/Parameter_grid.h>
#include <CGAL/Anisotropic_geodesic/Discretization/Grid_stencil.h>
#include <CGAL/Anisotropic_geodesic/Discretization/Implicit_band.h>
#include <CGAL/Anisotropic_geodesic/Discretization/Triangle_mesh_domain.h>

// Local update: the Hopf-Lax update of each discretization
#include <CGAL/Anisotropic_geodesic/Local_update/Hopf_lax_update.h>
#include <CGAL/Anisotropic_geodesic/Local_update/Regular_grid_hopf_lax_update.h>
#include <CGAL/Anisotropic_geodesic/Local_update/Selling_update.h>
#include <CGAL/Anisotropic_geodesic/Local_update/Triangle_mesh_hopf_lax_update.h>

// Solver: the Fast Iterative Method
#include <CGAL/Anisotropic_geodesic/Solver/Fim_options.h>
#include <CGAL/Anisotropic_geodesic/Solver/Fast_iterative_method.h>

// Field: the distance field and the one-shot functions that return it
#include <CGAL/Anisotropic_geodesic/Field/Distance_field.h>
#include <CGAL/Anisotropic_geodesic/compute_anisotropic_geodesic_distances.h>
#include <CGAL/Anisotropic_geodesic/compute_anisotropic_geodesic_distances_on_mesh.h>

// Path
#include <CGAL/Anisotropic_geodesic/Path/Path_result.h>
#include <CGAL/Anisotropic_geodesic/Path/parametric_path_to_3d.h>
#include <CGAL/Anisotropic_geodesic/Path/trace_anisotropic_geodesic_path.h>
#include <CGAL/Anisotropic_geodesic/Path/trace_anisotropic_geodesic_path_on_mesh.h>

// Segmentation
#include <CGAL/Anisotropic_geodesic/Segmentation/segment_into_shape_clusters.h>
#include <CGAL/Anisotropic_geodesic/Segmentation/parametric_grid_maps.h>
#include <CGAL/Anisotropic_geodesic/Segmentation/mesh_vertex_maps.h>

// Signature
#include <CGAL/Anisotropic_geodesic/Signature/shape_cluster_signature.h>
#include <CGAL/Anisotropic_geodesic/Signature/match_shape_clusters.h>

// IO, beside the layers: readers and writers
#include <CGAL/Anisotropic_geodesic/IO/read_triangle_mesh.h>
#include <CGAL/Anisotropic_geodesic/IO/read_volume_image.h>
#include <CGAL/Anisotropic_geodesic/IO/write_vtk_image.h>
#include <CGAL/Anisotropic_geodesic/IO/write_ply.h>
#include <CGAL/Anisotropic_geodesic/IO/write_vtk_polyline.h>

#endif // CGAL_ANISOTROPIC_GEODESIC_H
