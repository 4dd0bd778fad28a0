// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_IO_WRITE_VTK_IMAGE_H
#define CGAL_ANISOTROPIC_GEODESIC_IO_WRITE_VTK_IMAGE_H

#include <CGAL/number_utils.h>

#include <CGAL/Anisotropic_geodesic/Discretization/Regular_grid.h>
#include <CGAL/Anisotropic_geodesic/Errors.h>
#include <CGAL/Anisotropic_geodesic/Field/Distance_field.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <ostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Anisotropic_geodesic {
namespace IO {

namespace internal {

// Base64 of a byte string (RFC 4648, with padding), as VTK XML "binary" data expects.
inline std::string base64(const std::vector<unsigned char>& bytes)
{
  static const char table[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for(; i + 2 < bytes.size(); i += 3) {
    const std::uint32_t v = (std::uint32_t(bytes[i]) << 16) | (std::uint32_t(bytes[i + 1]) << 8) | bytes[i + 2];
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += table[(v >> 6) & 63];
    out += table[v & 63];
  }
  const std::size_t rest = bytes.size() - i;
  if(rest > 0) {
    std::uint32_t v = std::uint32_t(bytes[i]) << 16;
    if(rest == 2) v |= std::uint32_t(bytes[i + 1]) << 8;
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += rest == 2 ? table[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

inline bool host_is_little_endian()
{
  const std::uint16_t one = 1;
  unsigned char first;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

template <class T> struct Vtk_type_name;
template <> struct Vtk_type_name<double> { static const char* get() { return "Float64"; } };
template <> struct Vtk_type_name<float> { static const char* get() { return "Float32"; } };
template <> struct Vtk_type_name<std::int32_t> { static const char* get() { return "Int32"; } };
template <> struct Vtk_type_name<std::uint8_t> { static const char* get() { return "UInt8"; } };

} // namespace internal

/*!
\ingroup PkgAnisotropicGeodesicIO

\brief Writes point data on a `Regular_grid` (2D or 3D, full or sparse) as a VTK XML image
(`.vti`, `ImageData`), readable by ParaView and any VTK-based reader.

Each array is stored inline in base64 ("binary" format, little-endian, uncompressed, 64-bit
headers), so values such as NaN survive exactly. The image covers the bounding grid, node
`(i, j[, k])` at point index `i + n_0 (j + n_1 k)`; a 2D grid is written as an image of
thickness one (`z = 0`). On a periodic axis the seam node is not duplicated, as in the grid.
Slots of the bounding grid that are not nodes of a sparse grid get the array's `missing` value.

\tparam Grid a `Regular_grid<Traits, D>`

Complexity: linear in the number of nodes of the bounding grid, per array.
*/
template <class Grid>
class Vtk_image_writer
{
public:
  /// The node index of the grid.
  typedef typename Grid::Node_index Node_index;

  /// Prepares a writer for the nodes of `grid`, which must outlive the writer.
  explicit Vtk_image_writer(const Grid& grid) : grid_(&grid) {}

  /*!
  Adds the point-data array `name` of `components` values of type `T` per node (`T` is
  `double`, `float`, `std::int32_t` or `std::uint8_t`). `value(n, out)` writes the
  `components` values of node `n` to `out`; bounding-grid slots that are not nodes get
  `missing` in every component.
  \tparam F a functor `void(Node_index, T*)`
  */
  template <class T, class F>
  void add_point_data(const std::string& name, int components, F value, T missing)
  {
    Array a;
    a.name = name;
    a.type = internal::Vtk_type_name<T>::get();
    a.components = components;
    const std::size_t total = bounding_size() * std::size_t(components);
    std::vector<T> data(total, missing);
    for_each_bounding_index([&](std::size_t pos, Node_index n) {
      if(n != Grid::null_node) value(n, &data[pos * std::size_t(components)]);
    });
    a.bytes.resize(total * sizeof(T));
    std::memcpy(a.bytes.data(), data.data(), a.bytes.size());
    if(!internal::host_is_little_endian()) swap_bytes(a.bytes, sizeof(T));
    arrays_.push_back(std::move(a));
  }

  /// Adds a scalar array from `value(n)` (a functor `T(Node_index)`); non-nodes get `missing`.
  template <class T, class F>
  void add_scalars(const std::string& name, F value, T missing)
  {
    add_point_data<T>(name, 1, [&](Node_index n, T* out) { *out = value(n); }, missing);
  }

  /// Writes the image with every array added so far to `os`. Returns `os.good()`.
  bool write(std::ostream& os) const
  {
    const auto& sizes = grid_->sizes();
    std::ostringstream extent, origin, spacing;
    origin.precision(17);
    spacing.precision(17);
    for(int a = 0; a < 3; ++a) {
      const bool real = a < Grid::dimension;
      extent << (a ? " " : "") << 0 << " " << (real ? sizes[a] - 1 : 0);
      origin << (a ? " " : "") << (real ? CGAL::to_double(grid_->origin()[a]) : 0.0);
      spacing << (a ? " " : "") << (real ? CGAL::to_double(grid_->spacing()[a]) : 1.0);
    }
    os << "<?xml version=\"1.0\"?>\n"
       << "<VTKFile type=\"ImageData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
       << "  <ImageData WholeExtent=\"" << extent.str() << "\" Origin=\"" << origin.str()
       << "\" Spacing=\"" << spacing.str() << "\">\n"
       << "    <Piece Extent=\"" << extent.str() << "\">\n"
       << "      <PointData" << (arrays_.empty() ? "" : " Scalars=\"" + arrays_.front().name + "\"") << ">\n";
    for(const Array& a : arrays_) write_array(os, a);
    os << "      </PointData>\n"
       << "      <CellData>\n      </CellData>\n"
       << "    </Piece>\n"
       << "  </ImageData>\n"
       << "</VTKFile>\n";
    return os.good();
  }

  /// Writes the image to the file `filename` (conventionally `*.vti`). Returns `true` on success.
  bool write(const std::string& filename) const
  {
    std::ofstream os(filename, std::ios::binary);
    if(!os) return false;
    return write(os) && bool(os.flush());
  }

private:
  struct Array
  {
    std::string name;
    const char* type;
    int components;
    std::vector<unsigned char> bytes;
  };

  std::size_t bounding_size() const
  {
    std::size_t n = 1;
    for(int a = 0; a < Grid::dimension; ++a) n *= std::size_t(grid_->sizes()[a]);
    return n;
  }

  // Visits the bounding grid in VTK point order (x fastest): f(point position, node or null_node).
  template <class F>
  void for_each_bounding_index(F f) const
  {
    const auto& sizes = grid_->sizes();
    typename Grid::Grid_index idx{};
    for(std::size_t pos = 0, total = bounding_size(); pos < total; ++pos) {
      f(pos, grid_->node(idx));
      for(int a = 0; a < Grid::dimension; ++a) {
        if(++idx[a] < sizes[a]) break;
        idx[a] = 0;
      }
    }
  }

  static void swap_bytes(std::vector<unsigned char>& b, std::size_t word)
  {
    for(std::size_t i = 0; i + word <= b.size(); i += word)
      for(std::size_t k = 0; k < word / 2; ++k) std::swap(b[i + k], b[i + word - 1 - k]);
  }

  static void write_array(std::ostream& os, const Array& a)
  {
    // Uncompressed binary data: one base64 stream of the byte count (UInt64) then the bytes.
    std::vector<unsigned char> payload(8);
    std::uint64_t count = a.bytes.size();
    for(int k = 0; k < 8; ++k) payload[k] = (unsigned char)((count >> (8 * k)) & 0xff);
    payload.insert(payload.end(), a.bytes.begin(), a.bytes.end());
    os << "        <DataArray type=\"" << a.type << "\" Name=\"" << a.name << "\"";
    if(a.components != 1) os << " NumberOfComponents=\"" << a.components << "\"";
    os << " format=\"binary\">\n          " << internal::base64(payload) << "\n        </DataArray>\n";
  }

  const Grid* grid_;
  std::vector<Array> arrays_;
};

/*!
\ingroup PkgAnisotropicGeodesicIO

\brief Writes the distance field `field` on a `Regular_grid` to `os` as a VTK XML image
(`.vti`) with three point-data arrays:
- `distance` (`Float64`): the distance; `unreached` (NaN by default) at nodes that were not
  reached and at bounding-grid slots that are not nodes of a sparse grid;
- `label` (`Int32`): the label of the nearest source, -1 where unreached;
- `reached` (`UInt8`): 1 at reached nodes, 0 elsewhere (threshold on it to hide the rest).

Returns `os.good()`. See `Vtk_image_writer` for the layout; use it directly to add arrays.
*/
template <class Traits, int D>
bool write_vtk_image(std::ostream& os, const Distance_field<Regular_grid<Traits, D>>& field,
                     double unreached = std::numeric_limits<double>::quiet_NaN())
{
  typedef Regular_grid<Traits, D> Grid;
  typedef typename Grid::Node_index Node_index;
  Vtk_image_writer<Grid> w(field.discretization());
  w.template add_scalars<double>("distance", [&](Node_index n) {
    return field.is_reached(n) ? CGAL::to_double(field.value(n)) : unreached;
  }, unreached);
  w.template add_scalars<std::int32_t>("label", [&](Node_index n) { return std::int32_t(field.label(n)); },
                                       std::int32_t(-1));
  w.template add_scalars<std::uint8_t>("reached", [&](Node_index n) {
    return std::uint8_t(field.is_reached(n) ? 1 : 0);
  }, std::uint8_t(0));
  return w.write(os);
}

/*!
\ingroup PkgAnisotropicGeodesicIO

Writes `field` to the file `filename` (conventionally `*.vti`) as `write_vtk_image(os, field,
unreached)` does.
\throws Invalid_input if the file cannot be opened or written, naming it.
*/
template <class Traits, int D>
void write_vtk_image(const std::string& filename, const Distance_field<Regular_grid<Traits, D>>& field,
                     double unreached = std::numeric_limits<double>::quiet_NaN())
{
  std::ofstream os(filename, std::ios::binary);
  if(!os)
    throw Invalid_input("cannot open '" + filename + "' for writing");
  if(!write_vtk_image(os, field, unreached) || !os.flush())
    throw Invalid_input("cannot write '" + filename + "'");
}

} // namespace IO
} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_IO_WRITE_VTK_IMAGE_H
