// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_IO_READ_TRIANGLE_MESH_H
#define CGAL_ANISOTROPIC_GEODESIC_IO_READ_TRIANGLE_MESH_H

#include <CGAL/Anisotropic_geodesic/Errors.h>
#include <CGAL/Anisotropic_geodesic/Resource_limits.h>
#include <CGAL/Anisotropic_geodesic/IO/internal/polygon_soup_readers.h>
#include <CGAL/Anisotropic_geodesic/IO/internal/volume_file_checks.h>

#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/boost/graph/helpers.h>

#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Anisotropic_geodesic {

/// \cond SKIP_IN_MANUAL
namespace internal {

// The soup of the file's bytes `data`, by the format of `path`'s extension.
inline void read_polygon_soup_from_bytes(const std::string& data, const std::string& path, Polygon_soup& soup)
{
  if(ends_with_ci(path, ".off")) read_off_soup(data, path, soup);
  else if(ends_with_ci(path, ".obj")) read_obj_soup(data, path, soup);
  else if(ends_with_ci(path, ".ply")) read_ply_soup(data, path, soup);
  else soup_error(path, "", "unknown extension (expected .off, .obj or .ply)");
}

// Triangles only, each of three distinct vertices: what the mesh domain accepts.
inline void check_triangle_soup(const std::string& path, const Polygon_soup& soup)
{
  if(soup.points.empty()) soup_error(path, "", "the mesh has no vertex");
  if(soup.polygons.empty()) soup_error(path, "", "the mesh has no face");
  for(std::size_t f = 0; f < soup.polygons.size(); ++f) {
    const std::vector<std::size_t>& p = soup.polygons[f];
    if(p.size() != 3) {
      std::ostringstream s;
      s << "face " << f << " has " << p.size() << " vertices; only triangle meshes are supported (triangulate it first, "
        << "for instance with CGAL::Polygon_mesh_processing::triangulate_faces)";
      soup_error(path, "", s.str());
    }
  }
}

// The mesh of the file's bytes `data` (named `path`, whose extension gives the format): the
// whole of IO::read_triangle_mesh() but the reading of the file, for the fuzzer.
template <class TriangleMesh>
void read_triangle_mesh_from_bytes(const std::string& data, const std::string& path, TriangleMesh& mesh)
{
  namespace detail = CGAL::Anisotropic_geodesic::internal;  // (this is it; kept for the bodies' names)
  namespace PMP = CGAL::Polygon_mesh_processing;
  typedef typename boost::property_traits<typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type>::value_type
      Point;
  detail::Polygon_soup soup;
  detail::read_polygon_soup_from_bytes(data, path, soup);
  detail::check_triangle_soup(path, soup);
  std::vector<Point> points;
  points.reserve(soup.points.size());
  for(const auto& p : soup.points) points.push_back(Point(p[0], p[1], p[2]));
  PMP::repair_polygon_soup(points, soup.polygons);
  PMP::orient_polygon_soup(points, soup.polygons);
  if(soup.polygons.empty()) detail::soup_error(path, "", "no face is left after removing the degenerate ones");
  if(!PMP::is_polygon_soup_a_polygon_mesh(soup.polygons))
    detail::soup_error(path, "", "the polygons do not form an orientable surface (a non-manifold edge or vertex that "
                                 "orient_polygon_soup cannot split)");
  mesh.clear();
  PMP::polygon_soup_to_polygon_mesh(points, soup.polygons, mesh);
}

} // namespace internal
/// \endcond

namespace IO {

/*!
\ingroup PkgAnisotropicGeodesicIO

\brief Reads a triangle mesh from an OFF (ASCII), OBJ or PLY (ASCII or binary) file into `mesh`,
checking everything it reads.

The file is read as a polygon soup first; every count of its header is checked against the
bytes that follow before anything is allocated, every vertex index against the number of
vertices (OBJ's start at 1, negative ones count from the end; OFF's and PLY's start at 0) and
every coordinate for finiteness. Only then is the soup repaired, oriented and built into `mesh`
as `CGAL::IO::read_polygon_mesh()` does (`CGAL::Polygon_mesh_processing::repair_polygon_soup()`,
`orient_polygon_soup()`, `polygon_soup_to_polygon_mesh()`), so that nothing invalid reaches
`CGAL::Euler::add_face()`.

\tparam TriangleMesh a model of `MutableFaceGraph` whose points are constructible from three doubles.
\throws Invalid_input naming the file, the line or element and the field: a missing or unreadable
file, an unknown extension, a malformed or truncated header or body, an index out of range, a
coordinate that is not finite, a face that is not a triangle, or a soup that does not form an
orientable surface.
\throws Resource_limit if the file is larger than `memory_limit()` allows reading.
*/
template <class TriangleMesh>
void read_triangle_mesh(const std::string& path, TriangleMesh& mesh)
{
  namespace detail = CGAL::Anisotropic_geodesic::internal;
  std::ifstream in(path, std::ios::binary);
  if(!in) detail::soup_error(path, "", "cannot open the file");
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0);
  if(size < 0) detail::soup_error(path, "", "cannot read the file");
  // The bytes and the soup (a point and a face per 6-8 bytes at most): a few times the file.
  detail::check_memory_estimate("read_triangle_mesh('" + path + "')", 12.0 * double(size));
  std::string data(static_cast<std::size_t>(size), '\0');
  in.read(&data[0], size);
  if(in.gcount() != size) detail::soup_error(path, "", "cannot read the file");
  detail::read_triangle_mesh_from_bytes(data, path, mesh);
}

} // namespace IO
} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_IO_READ_TRIANGLE_MESH_H
