// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_PATH_TRACE_ANISOTROPIC_GEODESIC_PATH_ON_MESH_H
#define CGAL_ANISOTROPIC_GEODESIC_PATH_TRACE_ANISOTROPIC_GEODESIC_PATH_ON_MESH_H

#include <CGAL/Anisotropic_geodesic/Discretization/Triangle_mesh_domain.h>
#include <CGAL/Anisotropic_geodesic/Errors.h>
#include <CGAL/Anisotropic_geodesic/Field/Distance_field.h>
#include <CGAL/Anisotropic_geodesic/Named_parameters.h>
#include <CGAL/Anisotropic_geodesic/Path/Path_result.h>
#include <CGAL/Anisotropic_geodesic/Path/internal/mesh_path_face_walk.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

namespace CGAL {
namespace Anisotropic_geodesic {

/*!
\ingroup PkgAnisotropicGeodesicPath

\brief Traces the anisotropic geodesic path on a triangle mesh from `target` back to the nearest
of `sources` through the distance field `field` of the metric `metric`, face to face, and writes
its 3D points to `out`: the mesh counterpart of `trace_anisotropic_geodesic_path()`.

The path follows the characteristic `dx/dtau = -M(x) grad g` (method notes, section 6), where
on each face `grad g` is the (constant) gradient of the linear interpolant of the vertex
distances and `M` the barycentric interpolation of the vertex tensors `metric(n, x_n)` (a convex
combination of SPD tensors); the velocity is projected onto the face's plane. The state is a
`CGAL::Polygon_mesh_processing::Face_location`: inside a face the path takes straight steps of
at most `path_step` times the face's longest edge, each with the velocity of the midpoint rule
(second order in the variation of `M`), up to the edge where it leaves the face, and continues
in the face across that edge (`CGAL::Polygon_mesh_processing::locate_in_adjacent_face()`).
- Where the velocities of the two faces of an edge point into each other (a valley of the
  interpolated field along the edge), and where the path meets a border edge, the path slides
  along the edge to its endpoint of lower distance.
- At a vertex, the path continues in the incident face whose angle contains its velocity (the
  steepest in the metric if several do); if none does it takes a discrete step along the edge to
  the ring vertex `m` of lower distance minimising `g(m) + |m - x|` with `M` frozen at the vertex
  (the solver's edge update), counted in `Path_result::number_of_discrete_steps`.
Every step decreases `g`. The path ends with a straight segment to the source as soon as it
reaches a face incident to a vertex of the source's face (for a source at a vertex: its one
ring), or a vertex adjacent to such a vertex; the source chosen is the nearest one, in the
metric at the current point, among those in reach.

`Path_result::ag_length` is the path's own cost, the sum over its segments `d` of the integral of
`sqrt(d^T M^-1 d)` with `M` interpolated along the segment (composite midpoint rule, refined until
two levels agree to 1e-4); it equals the distance at the target up to the discretization error.
`Path_result::coordinate_length` is the 3D length of the polyline.

The points are written from the target to the source: the target first (as given), the source
last. Each point lies on the mesh (on an edge where the path crosses one), except the target
if it is off the mesh by less than the locator's tolerance.

\tparam TriangleMesh, Traits, VertexPointMap the parameters of the `Triangle_mesh_domain`
\tparam TensorField a model of `TensorField` on that domain, the metric the field was solved with
\tparam PointRange a range of `Triangle_mesh_domain::Coordinates` (3D positions), the solve's
sources, in the order of their labels if `source_index` should match the labels (for a source
vertex `v` of a domain `d`, pass `d.coordinates(d.node(v))`)
\tparam OutputIterator an output iterator accepting `Triangle_mesh_domain::Coordinates`
\tparam NamedParameters a sequence of named parameters

\param field the solved distance field on a `Triangle_mesh_domain`
\param metric the tensor field the distance was computed with
\param sources the sources of the solve
\param target the start of the path, a point on the mesh
\param out receives the path's points
\param np an optional sequence of named parameters among the ones listed below

\cgalNamedParamsBegin
  \cgalParamNBegin{algorithm}
    \cgalParamDescription{the direction field: `Path_direction::CHARACTERISTIC` or
    `Path_direction::STEEPEST_DESCENT`}
    \cgalParamType{`Path_direction`}
    \cgalParamDefault{`Path_direction::CHARACTERISTIC`}
  \cgalParamNEnd
  \cgalParamNBegin{number_of_iterations}
    \cgalParamDescription{the cap on the number of steps}
    \cgalParamType{`std::size_t`}
    \cgalParamDefault{`1000 + 4 * num_faces(mesh)`}
  \cgalParamNEnd
  \cgalParamNBegin{path_step}
    \cgalParamDescription{the largest step inside a face, as a fraction of its longest edge}
    \cgalParamType{`FT`}
    \cgalParamDefault{0.5}
  \cgalParamNEnd
\cgalNamedParamsEnd

\returns what the tracer found (`Path_result`). When `reached` is `false` the points up to where it
stopped are written, and `status` and `reason` say why.
\throws Invalid_input if `sources` is empty, a source or the target is not finite or not on the
mesh, the field is not reached at the target (for instance a target on a connected component
without a source), or `path_step` is not finite and positive; the message names the point or the
value.

Complexity: linear in the number of faces crossed (times the number of steps per face), plus
one `O(log n)` location per source and for the target.
*/
template <class TriangleMesh, class Traits, class VertexPointMap, class TensorField, class PointRange,
          class OutputIterator, class NamedParameters = CGAL::parameters::Default_named_parameters>
Path_result<typename Triangle_mesh_domain<TriangleMesh, Traits, VertexPointMap>::FT>
trace_anisotropic_geodesic_path_on_mesh(
    const Distance_field<Triangle_mesh_domain<TriangleMesh, Traits, VertexPointMap>>& field,
    const TensorField& metric, const PointRange& sources,
    const typename Triangle_mesh_domain<TriangleMesh, Traits, VertexPointMap>::Coordinates& target,
    OutputIterator out, const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef Triangle_mesh_domain<TriangleMesh, Traits, VertexPointMap> Domain;
  typedef typename Domain::FT FT;

  // The named parameters onto the tracer's options (the defaults are those of the struct).
  internal::reject_renamed_parameters<NamedParameters>();
  internal::Mesh_path_options<FT> o;
  o.direction = choose_parameter(get_parameter(np, CGAL::internal_np::algorithm), o.direction);
  o.max_steps = choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations),
                                 std::size_t(1000) + 4 * std::size_t(num_faces(field.discretization().mesh())));
  o.step_fraction = choose_parameter(get_parameter(np, internal::np_tags::path_step), o.step_fraction);

  internal::Mesh_path_face_walk<Domain, TensorField> walk(field, metric, o);
  for(const auto& p : sources) walk.add_source(p);
  return walk.trace(target, out);
}

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_PATH_TRACE_ANISOTROPIC_GEODESIC_PATH_ON_MESH_H
