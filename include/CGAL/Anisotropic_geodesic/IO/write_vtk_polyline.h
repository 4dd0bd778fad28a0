// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_IO_WRITE_VTK_POLYLINE_H
#define CGAL_ANISOTROPIC_GEODESIC_IO_WRITE_VTK_POLYLINE_H

#include <CGAL/number_utils.h>

#include <CGAL/Anisotropic_geodesic/Errors.h>

#include <cmath>
#include <cstddef>
#include <fstream>
#include <iterator>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Anisotropic_geodesic {
namespace IO {

/*!
\ingroup PkgAnisotropicGeodesicIO

\brief Writes polylines (geodesic paths) to `os` as a VTK XML poly data file (`.vtp`,
`PolyData`, ASCII), readable by ParaView and any VTK-based reader.

Each non-empty polyline becomes one line cell; empty ones are skipped. Every point carries the
point-data array `arc_length` (`Float64`): the 3D length along its polyline from the polyline's
first point. If `scalars` is not empty, it holds one array per polyline with one value per
point, written as the point-data array `scalars_name` (`Float64`, for instance the distance
along the path; non-finite values are written as `nan`), which is then the active scalar.

\tparam PolylineRange a range of polylines, each a range of `CGAL` 3D points (`x()`, `y()`,
        `z()` convertible with `CGAL::to_double()`)

\returns `os.good()` after writing.
\throws Invalid_input if `scalars` is neither empty nor one array per polyline of the
        polyline's size (the message names the polyline).

Complexity: linear in the number of points.
*/
template <class PolylineRange>
bool write_vtk_polylines(std::ostream& os, const PolylineRange& polylines,
                         const std::vector<std::vector<double>>& scalars = std::vector<std::vector<double>>(),
                         const std::string& scalars_name = "distance")
{
  std::vector<double> xyz, arc, values;
  std::vector<std::size_t> offsets;
  std::size_t line = 0, count = 0;
  for(const auto& polyline : polylines) {
    const std::size_t first = count;
    for(const auto& p : polyline) {
      const double q[3] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
      double s = 0;
      if(count > first) {
        const double* r = &xyz[3 * (count - 1)];
        s = arc.back() + std::sqrt((q[0] - r[0]) * (q[0] - r[0]) + (q[1] - r[1]) * (q[1] - r[1]) +
                                   (q[2] - r[2]) * (q[2] - r[2]));
      }
      xyz.insert(xyz.end(), q, q + 3);
      arc.push_back(s);
      ++count;
    }
    if(!scalars.empty()) {
      if(line >= scalars.size() || scalars[line].size() != count - first)
        throw Invalid_input("write_vtk_polylines: polyline " + std::to_string(line) + " has " +
                            std::to_string(count - first) + " points but " +
                            (line < scalars.size() ? std::to_string(scalars[line].size()) : std::string("no")) +
                            " scalars");
      values.insert(values.end(), scalars[line].begin(), scalars[line].end());
    }
    if(count > first) offsets.push_back(count);
    ++line;
  }
  if(!scalars.empty() && scalars.size() != line)
    throw Invalid_input("write_vtk_polylines: " + std::to_string(scalars.size()) + " scalar arrays for " +
                        std::to_string(line) + " polylines");

  const auto write_values = [&os](const std::vector<double>& v, std::size_t per_line) {
    for(std::size_t i = 0; i < v.size(); ++i) {
      os << (i % per_line == 0 ? "\n          " : " ");
      if(std::isfinite(v[i])) os << v[i];
      else os << "nan";
    }
    os << "\n";
  };
  const auto old_precision = os.precision(17);
  os << "<?xml version=\"1.0\"?>\n"
     << "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
     << "  <PolyData>\n"
     << "    <Piece NumberOfPoints=\"" << count << "\" NumberOfVerts=\"0\" NumberOfLines=\"" << offsets.size()
     << "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
     << "      <PointData Scalars=\"" << (scalars.empty() ? std::string("arc_length") : scalars_name) << "\">\n";
  if(!scalars.empty()) {
    os << "        <DataArray type=\"Float64\" Name=\"" << scalars_name << "\" format=\"ascii\">";
    write_values(values, 6);
    os << "        </DataArray>\n";
  }
  os << "        <DataArray type=\"Float64\" Name=\"arc_length\" format=\"ascii\">";
  write_values(arc, 6);
  os << "        </DataArray>\n"
     << "      </PointData>\n"
     << "      <Points>\n"
     << "        <DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\" format=\"ascii\">";
  write_values(xyz, 3);
  os << "        </DataArray>\n"
     << "      </Points>\n"
     << "      <Lines>\n"
     << "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">";
  // Points are stored polyline after polyline, so the connectivity is 0, 1, ..., count - 1.
  for(std::size_t i = 0; i < count; ++i) os << (i % 12 == 0 ? "\n          " : " ") << i;
  os << "\n        </DataArray>\n"
     << "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">";
  for(std::size_t i = 0; i < offsets.size(); ++i) os << (i % 12 == 0 ? "\n          " : " ") << offsets[i];
  os << "\n        </DataArray>\n"
     << "      </Lines>\n"
     << "    </Piece>\n"
     << "  </PolyData>\n"
     << "</VTKFile>\n";
  os.precision(old_precision);
  return os.good();
}

/*!
\ingroup PkgAnisotropicGeodesicIO

Writes `polylines` to the file `filename` (conventionally `*.vtp`) as
`write_vtk_polylines(os, polylines, scalars, scalars_name)` does.
\throws Invalid_input as the stream version does, and if the file cannot be opened or written
        (naming it).
*/
template <class PolylineRange>
void write_vtk_polylines(const std::string& filename, const PolylineRange& polylines,
                         const std::vector<std::vector<double>>& scalars = std::vector<std::vector<double>>(),
                         const std::string& scalars_name = "distance")
{
  std::ofstream os(filename);
  if(!os)
    throw Invalid_input("cannot open '" + filename + "' for writing");
  if(!write_vtk_polylines(os, polylines, scalars, scalars_name) || !os.flush())
    throw Invalid_input("cannot write '" + filename + "'");
}

/*!
\ingroup PkgAnisotropicGeodesicIO

Writes the single polyline `polyline` to the file `filename` (conventionally `*.vtp`) with the
optional per-point `scalars` (one per point, or empty), as `write_vtk_polylines()` does.
\tparam PointRange a range of `CGAL` 3D points
\throws Invalid_input if the file cannot be written or `scalars` has the wrong size.
*/
template <class PointRange>
void write_vtk_polyline(const std::string& filename, const PointRange& polyline,
                        const std::vector<double>& scalars = std::vector<double>(),
                        const std::string& scalars_name = "distance")
{
  const std::vector<PointRange> lines(1, polyline);
  write_vtk_polylines(filename, lines,
                      scalars.empty() ? std::vector<std::vector<double>>() : std::vector<std::vector<double>>(1, scalars),
                      scalars_name);
}

} // namespace IO
} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_IO_WRITE_VTK_POLYLINE_H
