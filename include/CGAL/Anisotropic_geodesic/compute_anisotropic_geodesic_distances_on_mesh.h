// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_COMPUTE_ANISOTROPIC_GEODESIC_DISTANCES_ON_MESH_H
#define CGAL_ANISOTROPIC_GEODESIC_COMPUTE_ANISOTROPIC_GEODESIC_DISTANCES_ON_MESH_H

#include <CGAL/Anisotropic_geodesic/Discretization/Triangle_mesh_domain.h>
#include <CGAL/Anisotropic_geodesic/Errors.h>
#include <CGAL/Anisotropic_geodesic/Field/Distance_field.h>
#include <CGAL/Anisotropic_geodesic/Local_update/Triangle_mesh_hopf_lax_update.h>
#include <CGAL/Anisotropic_geodesic/Solver/Fast_iterative_method.h>
#include <CGAL/Anisotropic_geodesic/Solver/internal/fim_named_parameters.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/property_map.h>

#include <type_traits>

namespace CGAL {
namespace Anisotropic_geodesic {

/*!
\ingroup PkgAnisotropicGeodesicFunctions

\brief Writes the distances of a field on a `Triangle_mesh_domain` to a vertex property map:
`put(vertex_distance_map, v, field.value(d.node(v)))` for every vertex `v` (`+infinity` for
unreached vertices). Linear time.

\tparam Domain a `Triangle_mesh_domain`
\tparam VertexDistanceMap a writable property map from the vertices to `FT`
*/
template <class Domain, class VertexDistanceMap>
void copy_to_vertex_map(const Distance_field<Domain>& field, VertexDistanceMap vertex_distance_map)
{
  const Domain& d = field.discretization();
  for(typename Domain::Node_index n = 0; n < typename Domain::Node_index(d.number_of_nodes()); ++n)
    put(vertex_distance_map, d.vertex(n), field.value(n));
}

/*!
\ingroup PkgAnisotropicGeodesicFunctions

\brief Computes the anisotropic geodesic distance on a triangle mesh from source vertices and
writes it to a vertex property map: the one-shot form of `Fast_iterative_method` on a
`Triangle_mesh_domain`.

The `i`-th source vertex gets the label `i`: the returned field's labels form the generalised
Voronoi diagram of the sources. Vertices of a connected component without a source get
`+infinity`.

\tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or `CGAL::Parallel_if_available_tag`
\tparam Domain a `Triangle_mesh_domain`
\tparam TensorField a model of `TensorField` on `Domain` (3 x 3 tangent tensors:
`Isotropic_mesh_metric`, `Mesh_curvature_tensor_metric`, `Mesh_vertex_tensor_metric`, ...)
\tparam VertexRange a range of `Domain::vertex_descriptor`
\tparam VertexDistanceMap a writable property map from the vertices to `FT`
\tparam NamedParameters a sequence of named parameters

\param d the mesh domain
\param m the tensor field
\param sources the source vertices
\param vertex_distance_map receives the distance of every vertex
\param np an optional sequence of named parameters among the ones listed below

\cgalNamedParamsBegin
  \cgalParamNBegin{tolerance}
    \cgalParamDescription{`Fim_options::tolerance`: a node whose value drops by more is revisited}
    \cgalParamType{`FT`}
    \cgalParamDefault{1e-12}
  \cgalParamNEnd
  \cgalParamNBegin{stop_distance}
    \cgalParamDescription{`Fim_options::stop_distance`: vertices farther stay unreached}
    \cgalParamType{`FT`}
    \cgalParamDefault{no limit}
  \cgalParamNEnd
  \cgalParamNBegin{number_of_iterations}
    \cgalParamDescription{`Fim_options::max_iterations`, the cap on the outer iterations}
    \cgalParamType{`std::size_t`}
    \cgalParamDefault{no cap}
  \cgalParamNEnd
  \cgalParamNBegin{callback}
    \cgalParamDescription{`Fim_options::progress`, a callback `bool(const Fim_progress&)`; returning `false` stops the solve}
    \cgalParamType{a functor}
    \cgalParamDefault{none}
  \cgalParamNEnd
\cgalNamedParamsEnd

\returns the distance field (indexed by node; `d.node(v)` is the node of vertex `v`)
\throws Invalid_input if `sources` is empty, and as `Fast_iterative_method`
*/
template <class ConcurrencyTag = CGAL::Parallel_if_available_tag, class Domain, class TensorField,
          class VertexRange, class VertexDistanceMap, class NamedParameters = CGAL::parameters::Default_named_parameters>
Distance_field<Domain>
compute_anisotropic_geodesic_distances_on_mesh(const Domain& d, const TensorField& m, const VertexRange& sources,
                                               VertexDistanceMap vertex_distance_map,
                                               const NamedParameters& np = CGAL::parameters::default_values())
{
  const Fim_options<typename Domain::FT> o = internal::fim_options_from_named_parameters<typename Domain::FT>(np);
  Fast_iterative_method<Domain, TensorField, ConcurrencyTag> fim(d, m);
  int label = 0;
  for(const auto& v : sources)
    fim.add_source_node(d.node(v), label++);
  if(label == 0)
    throw Invalid_input("compute_anisotropic_geodesic_distances_on_mesh: no source vertex");
  Distance_field<Domain> field = fim.solve(o);
  copy_to_vertex_map(field, vertex_distance_map);
  return field;
}

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_COMPUTE_ANISOTROPIC_GEODESIC_DISTANCES_ON_MESH_H
