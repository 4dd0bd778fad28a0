// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_IO_WRITE_PLY_H
#define CGAL_ANISOTROPIC_GEODESIC_IO_WRITE_PLY_H

#include <CGAL/IO/Color.h>
#include <CGAL/IO/io.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh/IO/PLY.h>
#include <CGAL/number_utils.h>

#include <CGAL/Anisotropic_geodesic/Errors.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Anisotropic_geodesic {
namespace IO {

/*!
\ingroup PkgAnisotropicGeodesicIO

\brief Optional per-vertex data and settings of `write_distance_PLY()`.
*/
struct Ply_distance_options
{
  /// One colour per vertex (written as `uchar red green blue alpha`), or empty: no colour.
  std::vector<CGAL::IO::Color> colours;
  /// One label per vertex (written as `int label`), or empty: no label.
  std::vector<int> labels;
  /// The value written as `distance` where the distance is not finite (unreached vertices).
  /// NaN survives binary files exactly; some ASCII readers (CGAL's among them) do not parse
  /// `nan`, so choose for instance -1 for ASCII files meant for them.
  double unreached = std::numeric_limits<double>::quiet_NaN();
  /// Binary little-endian (`true`) or ASCII (`false`) PLY.
  bool binary = true;
  /// Comment lines for the header (one per line of the string), or empty.
  std::string comments;
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// Adds the package's per-vertex properties to `sm` (whose vertices are visited in the order of
// the data) and writes it with CGAL's PLY writer, which writes every property with a simple
// type: `v:distance` (float) as `distance`, `v:color` as red green blue alpha, `v:label` as int.
template <class P, class DistanceOf, class IndexOf>
bool write_distance_mesh_PLY(std::ostream& os, Surface_mesh<P>& sm, DistanceOf distance_of, IndexOf index_of,
                             const Ply_distance_options& options)
{
  typedef typename Surface_mesh<P>::Vertex_index Vertex;
  auto dist = sm.template add_property_map<Vertex, float>("v:distance", 0.f).first;
  for(Vertex v : sm.vertices()) {
    const double d = distance_of(v);
    put(dist, v, float(std::isfinite(d) ? d : options.unreached));
  }
  if(!options.colours.empty()) {
    auto col = sm.template add_property_map<Vertex, CGAL::IO::Color>("v:color").first;
    for(Vertex v : sm.vertices()) put(col, v, options.colours[index_of(v)]);
  }
  if(!options.labels.empty()) {
    auto lab = sm.template add_property_map<Vertex, std::int32_t>("v:label", -1).first;
    for(Vertex v : sm.vertices()) put(lab, v, std::int32_t(options.labels[index_of(v)]));
  }
  if(options.binary) CGAL::IO::set_binary_mode(os);
  else CGAL::IO::set_ascii_mode(os);
  return CGAL::IO::write_PLY(os, sm, options.comments, CGAL::parameters::stream_precision(17)) && os.good();
}

inline void check_vertex_data_sizes(std::size_t n, const Ply_distance_options& options)
{
  if(!options.colours.empty() && options.colours.size() != n)
    throw Invalid_input("write_distance_PLY: " + std::to_string(options.colours.size()) + " colours for " +
                        std::to_string(n) + " vertices");
  if(!options.labels.empty() && options.labels.size() != n)
    throw Invalid_input("write_distance_PLY: " + std::to_string(options.labels.size()) + " labels for " +
                        std::to_string(n) + " vertices");
}

template <class Writer>
void write_file(const std::string& filename, bool binary, Writer writer)
{
  std::ofstream os(filename, binary ? std::ios::out | std::ios::binary : std::ios::out);
  if(!os)
    throw Invalid_input("cannot open '" + filename + "' for writing");
  if(!writer(os) || !os.flush())
    throw Invalid_input("cannot write '" + filename + "'");
}

} // namespace internal
/// \endcond

/*!
\ingroup PkgAnisotropicGeodesicIO

\brief Writes the triangle surface (`points`, `triangles`) with one distance per vertex to `os`
as a PLY file: vertex properties `x y z` (double), `distance` (float) and, when given in
`options`, `red green blue alpha` (uchar) and `label` (int); faces as `vertex_indices`.

The surface goes through a `CGAL::Surface_mesh` and `CGAL::IO::write_PLY()`, so it must be an
oriented 2-manifold (with or without boundary) as `Surface_mesh` accepts it; vertex `i` of the
file is `points[i]`. The stream is set to binary or ASCII mode (`CGAL::IO::set_binary_mode()`)
as `options.binary` says; open file streams with `std::ios::binary` for binary output.

\tparam PointRange a random access range of `CGAL` 3D points (`Point_3` of a kernel)
\tparam TriangleRange a range of triangles, each a range of three integer vertex indices
\tparam DistanceRange a random access range of numbers convertible with `CGAL::to_double()`,
        one per point; non-finite values are written as `options.unreached`

\returns `os.good()` after writing.
\throws Invalid_input if a size does not match the number of points, if a triangle has an index
        out of range or a repeated index, or if a triangle cannot be added to a manifold surface
        (the message names the triangle).

Complexity: linear in the size of the surface.
*/
template <class PointRange, class TriangleRange, class DistanceRange>
bool write_distance_PLY(std::ostream& os, const PointRange& points, const TriangleRange& triangles,
                        const DistanceRange& distances, const Ply_distance_options& options = Ply_distance_options())
{
  typedef typename std::iterator_traits<decltype(std::begin(points))>::value_type Point;
  typedef Surface_mesh<Point> Mesh;
  typedef typename Mesh::Vertex_index Vertex;
  const std::size_t n = std::size_t(std::distance(std::begin(points), std::end(points)));
  if(std::size_t(std::distance(std::begin(distances), std::end(distances))) != n)
    throw Invalid_input("write_distance_PLY: " +
                        std::to_string(std::distance(std::begin(distances), std::end(distances))) +
                        " distances for " + std::to_string(n) + " vertices");
  internal::check_vertex_data_sizes(n, options);
  Mesh sm;
  sm.reserve(typename Mesh::size_type(n), 0, 0);
  std::vector<Vertex> vertex;
  vertex.reserve(n);
  for(const Point& p : points) vertex.push_back(sm.add_vertex(p));
  std::size_t t = 0;
  for(const auto& tri : triangles) {
    std::array<long long, 3> idx;
    std::size_t k = 0;
    for(const auto& i : tri) {
      if(k < 3) idx[k] = (long long)(i);
      ++k;
    }
    const std::string name = "write_distance_PLY: triangle " + std::to_string(t);
    if(k != 3) throw Invalid_input(name + " has " + std::to_string(k) + " vertices");
    for(long long i : idx)
      if(i < 0 || std::size_t(i) >= n)
        throw Invalid_input(name + " refers to vertex " + std::to_string(i) + " of " + std::to_string(n));
    if(idx[0] == idx[1] || idx[1] == idx[2] || idx[0] == idx[2])
      throw Invalid_input(name + " has a repeated vertex (" + std::to_string(idx[0]) + ", " +
                          std::to_string(idx[1]) + ", " + std::to_string(idx[2]) + ")");
    if(sm.add_face(vertex[idx[0]], vertex[idx[1]], vertex[idx[2]]) == Mesh::null_face())
      throw Invalid_input(name + " (" + std::to_string(idx[0]) + ", " + std::to_string(idx[1]) + ", " +
                          std::to_string(idx[2]) +
                          ") makes the surface non-manifold or inconsistently oriented");
    ++t;
  }
  const auto d0 = std::begin(distances);
  return internal::write_distance_mesh_PLY(
    os, sm, [&](Vertex v) { return CGAL::to_double(*(d0 + std::ptrdiff_t(std::size_t(v)))); },
    [](Vertex v) { return std::size_t(v); }, options);
}

/*!
\ingroup PkgAnisotropicGeodesicIO

Writes the surface to the file `filename` (conventionally `*.ply`) as
`write_distance_PLY(os, points, triangles, distances, options)` does.
\throws Invalid_input as the stream version does, and if the file cannot be opened or written
        (naming it).
*/
template <class PointRange, class TriangleRange, class DistanceRange>
void write_distance_PLY(const std::string& filename, const PointRange& points, const TriangleRange& triangles,
                        const DistanceRange& distances, const Ply_distance_options& options = Ply_distance_options())
{
  internal::write_file(filename, options.binary, [&](std::ostream& os) {
    return write_distance_PLY(os, points, triangles, distances, options);
  });
}

/*!
\ingroup PkgAnisotropicGeodesicIO

\brief Writes the surface mesh `mesh` with the per-vertex distances `distance` to `os` as a PLY
file with the properties described in the range version of `write_distance_PLY()`, together
with the properties that `mesh` already has (CGAL's PLY writer writes them all).

`options.colours` and `options.labels`, when not empty, are indexed by `std::size_t(v)` for the
vertex `v` and have `mesh.num_vertices()` entries. The mesh is copied (it is not changed).

\tparam P the point type of the mesh
\tparam VertexDistanceMap a readable property map from `Surface_mesh<P>::Vertex_index` to a
        number convertible with `CGAL::to_double()`

\returns `os.good()` after writing.
\throws Invalid_input if a size in `options` does not match the mesh.

Complexity: linear in the size of the mesh.
*/
template <class P, class VertexDistanceMap>
bool write_distance_PLY(std::ostream& os, const Surface_mesh<P>& mesh, VertexDistanceMap distance,
                        const Ply_distance_options& options = Ply_distance_options())
{
  typedef typename Surface_mesh<P>::Vertex_index Vertex;
  internal::check_vertex_data_sizes(mesh.num_vertices(), options);
  Surface_mesh<P> copy = mesh; // the copy keeps the vertex indices of `mesh`
  auto old = copy.template property_map<Vertex, float>("v:distance");
  if(old.second) copy.remove_property_map(old.first);
  return internal::write_distance_mesh_PLY(
    os, copy, [&](Vertex v) { return CGAL::to_double(get(distance, v)); }, [](Vertex v) { return std::size_t(v); },
    options);
}

/*!
\ingroup PkgAnisotropicGeodesicIO

Writes `mesh` to the file `filename` as `write_distance_PLY(os, mesh, distance, options)` does.
\throws Invalid_input as the stream version does, and if the file cannot be opened or written.
*/
template <class P, class VertexDistanceMap>
void write_distance_PLY(const std::string& filename, const Surface_mesh<P>& mesh, VertexDistanceMap distance,
                        const Ply_distance_options& options = Ply_distance_options())
{
  internal::write_file(filename, options.binary,
                       [&](std::ostream& os) { return write_distance_PLY(os, mesh, distance, options); });
}

} // namespace IO
} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_IO_WRITE_PLY_H
