// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// The solver's view of a loaded mesh (Loaded_mesh::Impl): the domain and the AABB locator, and
// the library types the mesh subcommands (distance, path, segment) share.

#ifndef AG_CLI_MESH_DOMAIN_H
#define AG_CLI_MESH_DOMAIN_H

#include "domains/mesh_problem.h"
#include "render/surface_picture.h"

#include <CGAL/Anisotropic_geodesic/Discretization/Triangle_mesh_domain.h>
#include <CGAL/Anisotropic_geodesic/Local_update/Triangle_mesh_hopf_lax_update.h>
#include <CGAL/Anisotropic_geodesic/Metric/Mesh_curvature_tensor.h>
#include <CGAL/Anisotropic_geodesic/Metric/Mesh_difference_curvature_tensor.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/locate.h>

namespace ag_cli {

namespace AG = CGAL::Anisotropic_geodesic;
namespace PMP = CGAL::Polygon_mesh_processing;

/// The solver's domain on a command-line mesh.
typedef AG::Triangle_mesh_domain<Cli_mesh> Cli_mesh_domain;
/// The AABB tree that locates points on it.
typedef CGAL::AABB_tree<CGAL::AABB_traits<Cli_mesh_domain::Mesh_kernel, CGAL::AABB_face_graph_triangle_primitive<Cli_mesh>>>
  Cli_mesh_tree;

/// The domain and the locator of a Loaded_mesh.
struct Loaded_mesh::Impl
{
  explicit Impl(const Cli_mesh& m) : domain(m) { PMP::build_AABB_tree(m, tree); }
  Cli_mesh_domain domain;
  Cli_mesh_tree tree;
  /// Components (face count per component id), for the summary.
  std::size_t components = 0;
  std::size_t border_edges = 0;
};

/// The delta of `m` for a mesh of bounding-box diagonal `diagonal`.
inline double effective_delta(const Mesh_metric_spec& m, double diagonal)
{
  return m.delta ? *m.delta : m.delta_relative / diagonal;
}

/// Mesh vertex `i`.
inline Cli_mesh::Vertex_index vertex_of(std::size_t i) { return Cli_mesh::Vertex_index(static_cast<Cli_mesh::size_type>(i)); }

/// The axis `up` drawn upwards: a cyclic permutation of the coordinates (a rotation) that takes
/// it to z, where the renderer's camera has its vertical.
inline Vec3 view_point(const Cli_mesh_domain::Coordinates& x, int up)
{
  if(up == 0) return Vec3{x[1], x[2], x[0]};
  if(up == 1) return Vec3{x[2], x[0], x[1]};
  return Vec3{x[0], x[1], x[2]};
}

/// A panel with the vertices (vertex i of the mesh is vertex i of the panel, `up` drawn upwards)
/// and the triangles of `m`, nothing drawn on it yet.
inline Surface_panel mesh_panel_geometry(const Cli_mesh& m, int up)
{
  Surface_panel panel;
  panel.vertices.reserve(m.number_of_vertices());
  for(auto v : m.vertices()) {
    const auto& x = m.point(v);
    panel.vertices.push_back(view_point(Cli_mesh_domain::Coordinates(x.x(), x.y(), x.z()), up));
  }
  for(auto f : m.faces()) {
    std::array<int, 3> t;
    int k = 0;
    for(auto v : CGAL::vertices_around_face(m.halfedge(f), m)) t[k++] = int(std::size_t(v));
    panel.triangles.push_back(t);
  }
  return panel;
}

} // namespace ag_cli

#endif // AG_CLI_MESH_DOMAIN_H
