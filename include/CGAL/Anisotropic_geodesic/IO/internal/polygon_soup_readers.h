// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_IO_INTERNAL_POLYGON_SOUP_READERS_H
#define CGAL_ANISOTROPIC_GEODESIC_IO_INTERNAL_POLYGON_SOUP_READERS_H

// Readers of OFF (ASCII), OBJ and PLY (ASCII and binary) into a polygon soup, from the bytes of
// the file. Every count of a header is checked against the bytes that remain before anything is
// reserved, every index against the number of points, every coordinate for finiteness; errors
// name the file, the line (or the element) and the field. CGAL 5.5's own readers do not: an OBJ
// index 0 or a PLY index one past the end reached Euler::add_face, an OFF header of 10^9
// vertices was allocated before the file ran out, a PLY list of size -1 was resized to 2^64.

#include <CGAL/Anisotropic_geodesic/Errors.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Anisotropic_geodesic {
namespace internal {

struct Polygon_soup
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::vector<std::size_t>> polygons;
};

[[noreturn]] inline void soup_error(const std::string& name, const std::string& where, const std::string& what)
{
  throw Invalid_input("read_triangle_mesh('" + name + "'): " + (where.empty() ? "" : where + ": ") + what);
}

inline std::string line_where(std::size_t line) { return "line " + std::to_string(line); }

// The lines of a text file, '#' comments removed, split into tokens on demand.
class Text_lines
{
public:
  explicit Text_lines(const std::string& data, std::size_t begin = 0) : data_(data), pos_(begin) {}

  // The tokens of the next line that has any; false at the end.
  bool next(std::vector<std::string>& tokens)
  {
    while(pos_ < data_.size()) {
      std::size_t end = data_.find('\n', pos_);
      if(end == std::string::npos) end = data_.size();
      ++line_;
      std::size_t stop = data_.find('#', pos_);
      if(stop == std::string::npos || stop > end) stop = end;
      tokens.clear();
      std::size_t i = pos_;
      while(i < stop) {
        while(i < stop && is_space(data_[i])) ++i;
        const std::size_t b = i;
        while(i < stop && !is_space(data_[i])) ++i;
        if(i > b) tokens.emplace_back(data_, b, i - b);
      }
      pos_ = end + 1;
      if(!tokens.empty()) return true;
    }
    return false;
  }
  std::size_t line() const { return line_; }
  std::size_t remaining() const { return pos_ < data_.size() ? data_.size() - pos_ : 0; }

private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f' || c == '\0'; }
  const std::string& data_;
  std::size_t pos_;
  std::size_t line_ = 0;
};

inline bool parse_soup_double(const std::string& t, double& x)
{
  const char* b = t.c_str();
  char* e = nullptr;
  errno = 0;
  x = std::strtod(b, &e);
  return e != b && *e == '\0';
}

inline bool parse_soup_integer(const std::string& t, long long& x)
{
  const char* b = t.c_str();
  char* e = nullptr;
  errno = 0;
  x = std::strtoll(b, &e, 10);
  return e != b && *e == '\0' && errno != ERANGE;
}

inline void read_soup_coordinates(const std::string& name, const std::string& where,
                                  const std::vector<std::string>& t, std::size_t first,
                                  std::array<double, 3>& p)
{
  static const char* axis[3] = {"x", "y", "z"};
  if(t.size() < first + 3) soup_error(name, where, "a vertex needs three coordinates x y z");
  for(int k = 0; k < 3; ++k) {
    const std::string& s = t[first + std::size_t(k)];
    if(!parse_soup_double(s, p[std::size_t(k)])) soup_error(name, where, std::string("coordinate ") + axis[k] + " = '" + s + "' is not a number");
    if(!std::isfinite(p[std::size_t(k)])) soup_error(name, where, std::string("coordinate ") + axis[k] + " = " + s + " is not finite");
  }
}

inline void check_soup_count(const std::string& name, const std::string& where, const char* what,
                             long long count, std::size_t remaining, std::size_t min_bytes)
{
  if(count < 0) soup_error(name, where, std::string("the number of ") + what + " is " + std::to_string(count));
  if(std::uint64_t(count) > remaining / min_bytes) {
    std::ostringstream s;
    s << "truncated: the header announces " << count << " " << what << ", but only " << remaining
      << " bytes follow (each needs at least " << min_bytes << ")";
    soup_error(name, where, s.str());
  }
}

inline std::size_t check_soup_index(const std::string& name, const std::string& where, long long index,
                                    std::size_t number_of_points, const char* convention, long long shown)
{
  if(index < 0 || std::uint64_t(index) >= number_of_points) {
    std::ostringstream s;
    s << "vertex index " << shown << " is out of range (" << number_of_points << " vertices, " << convention << ")";
    soup_error(name, where, s.str());
  }
  return std::size_t(index);
}

// OFF, ASCII: "[ST][C][N][4][n]OFF", then "nv nf ne", nv vertex lines "x y z ...", nf faces "n i_1 ... i_n ...".
inline void read_off_soup(const std::string& data, const std::string& name, Polygon_soup& soup)
{
  Text_lines lines(data);
  std::vector<std::string> t;
  if(!lines.next(t)) soup_error(name, "", "empty file (expected an OFF header)");
  const std::string& key = t[0];
  if(key.size() < 3 || key.compare(key.size() - 3, 3, "OFF") != 0)
    soup_error(name, line_where(lines.line()), "expected the OFF header keyword, got '" + key + "'");
  if(key.find('4') != std::string::npos || key.find('n') != std::string::npos)
    soup_error(name, line_where(lines.line()), "'" + key + "': only 3D OFF files are supported");
  if(t.size() > 1 && t[1] == "BINARY") soup_error(name, line_where(lines.line()), "binary OFF is not supported (write it as ASCII)");
  std::vector<std::string> counts(t.begin() + 1, t.end());
  if(counts.empty()) {
    if(!lines.next(counts)) soup_error(name, "", "truncated: no vertex and face counts after the header");
  }
  const std::string where = line_where(lines.line());
  long long nv = 0, nf = 0;
  if(counts.size() < 2 || !parse_soup_integer(counts[0], nv) || !parse_soup_integer(counts[1], nf))
    soup_error(name, where, "expected the counts 'vertices faces edges'");
  check_soup_count(name, where, "vertices", nv, lines.remaining(), 6);   // "0 0 0\n"
  check_soup_count(name, where, "faces", nf, lines.remaining(), 8);      // "3 0 1 2\n"
  soup.points.resize(std::size_t(nv));
  for(long long i = 0; i < nv; ++i) {
    if(!lines.next(t)) soup_error(name, "", "truncated: vertex " + std::to_string(i) + " of " + std::to_string(nv) + " is missing");
    read_soup_coordinates(name, line_where(lines.line()), t, 0, soup.points[std::size_t(i)]);
  }
  soup.polygons.resize(std::size_t(nf));
  for(long long f = 0; f < nf; ++f) {
    if(!lines.next(t)) soup_error(name, "", "truncated: face " + std::to_string(f) + " of " + std::to_string(nf) + " is missing");
    const std::string w = line_where(lines.line());
    long long n = 0;
    if(!parse_soup_integer(t[0], n) || n < 0 || std::uint64_t(n) + 1 > t.size())
      soup_error(name, w, "face " + std::to_string(f) + ": expected 'n i_1 ... i_n', got " + std::to_string(t.size()) + " numbers starting with '" + t[0] + "'");
    std::vector<std::size_t>& poly = soup.polygons[std::size_t(f)];
    poly.resize(std::size_t(n));
    for(long long k = 0; k < n; ++k) {
      long long idx = 0;
      if(!parse_soup_integer(t[std::size_t(k + 1)], idx)) soup_error(name, w, "vertex index '" + t[std::size_t(k + 1)] + "' is not an integer");
      poly[std::size_t(k)] = check_soup_index(name, w, idx, soup.points.size(), "indices from 0", idx);
    }
  }
}

// OBJ: "v x y z [w]" and "f a b c ..." with a = "i", "i/t", "i//n" or "i/t/n"; indices from 1,
// negative ones relative to the end. Other statements (vt, vn, g, o, s, usemtl, l, ...) are skipped.
inline void read_obj_soup(const std::string& data, const std::string& name, Polygon_soup& soup)
{
  Text_lines lines(data);
  std::vector<std::string> t;
  while(lines.next(t)) {
    const std::string w = line_where(lines.line());
    if(t[0] == "v") {
      std::array<double, 3> p;
      read_soup_coordinates(name, w, t, 1, p);
      soup.points.push_back(p);
    } else if(t[0] == "f") {
      if(t.size() < 4) soup_error(name, w, "a face needs at least three vertices");
      std::vector<std::size_t> poly;
      poly.reserve(t.size() - 1);
      for(std::size_t k = 1; k < t.size(); ++k) {
        const std::string v = t[k].substr(0, t[k].find('/'));
        long long idx = 0;
        if(!parse_soup_integer(v, idx)) soup_error(name, w, "vertex index '" + t[k] + "' is not an integer");
        if(idx == 0) soup_error(name, w, "vertex index 0 is invalid (OBJ indices start at 1)");
        const long long n = static_cast<long long>(soup.points.size());
        poly.push_back(check_soup_index(name, w, idx > 0 ? idx - 1 : n + idx, soup.points.size(),
                                        "indices from 1, negative ones from the end, vertices defined so far", idx));
      }
      soup.polygons.push_back(std::move(poly));
    }
  }
}

// PLY header: elements with their counts and properties.
struct Ply_property
{
  std::string name;
  int type = 0;        // bytes of the value (1, 2, 4, 8); for a list, of its items
  bool is_signed = false, is_float = false;
  bool is_list = false;
  int count_type = 0;  // bytes of the list size
  bool count_signed = false;
};

struct Ply_element
{
  std::string name;
  long long count = 0;
  std::vector<Ply_property> properties;
};

inline bool ply_type(const std::string& s, int& bytes, bool& is_signed, bool& is_float)
{
  struct T { const char* a; const char* b; int bytes; bool s; bool f; };
  static const T types[] = {{"char", "int8", 1, true, false},     {"uchar", "uint8", 1, false, false},
                            {"short", "int16", 2, true, false},   {"ushort", "uint16", 2, false, false},
                            {"int", "int32", 4, true, false},     {"uint", "uint32", 4, false, false},
                            {"float", "float32", 4, true, true},  {"double", "float64", 8, true, true}};
  for(const T& x : types)
    if(s == x.a || s == x.b) {
      bytes = x.bytes;
      is_signed = x.s;
      is_float = x.f;
      return true;
    }
  return false;
}

// Reads PLY values one at a time, from text tokens or from binary words.
class Ply_values
{
public:
  Ply_values(const std::string& data, std::size_t begin, int format, const std::string& name)
    : data_(data), pos_(begin), format_(format), name_(name) {}

  double read(int bytes, bool is_signed, bool is_float, const std::string& what)
  {
    if(format_ == 0) {
      while(pos_ < data_.size() && std::isspace(static_cast<unsigned char>(data_[pos_]))) ++pos_;
      const std::size_t b = pos_;
      while(pos_ < data_.size() && !std::isspace(static_cast<unsigned char>(data_[pos_]))) ++pos_;
      if(pos_ == b) soup_error(name_, what, "truncated: the value is missing");
      double x = 0;
      if(!parse_soup_double(data_.substr(b, pos_ - b), x)) soup_error(name_, what, "'" + data_.substr(b, std::min<std::size_t>(pos_ - b, 40)) + "' is not a number");
      return x;
    }
    if(data_.size() - pos_ < std::size_t(bytes)) soup_error(name_, what, "truncated: the value is missing");
    unsigned char w[8];
    std::memcpy(w, data_.data() + pos_, std::size_t(bytes));
    pos_ += std::size_t(bytes);
    const bool little = format_ == 1;
    std::uint64_t u = 0;
    for(int k = 0; k < bytes; ++k) u |= std::uint64_t(w[little ? k : bytes - 1 - k]) << (8 * k);
    if(is_float) {
      if(bytes == 4) {
        std::uint32_t u32 = std::uint32_t(u);
        float f;
        std::memcpy(&f, &u32, 4);
        return double(f);
      }
      double d;
      std::memcpy(&d, &u, 8);
      return d;
    }
    if(is_signed && bytes < 8 && (u >> (8 * bytes - 1)) != 0) return double(std::int64_t(u) - (std::int64_t(1) << (8 * bytes)));
    return double(u);
  }
  std::size_t remaining() const { return data_.size() - pos_; }
  int min_bytes(const Ply_property& p) const { return format_ == 0 ? 2 : (p.is_list ? p.count_type : p.type); }

private:
  const std::string& data_;
  std::size_t pos_;
  int format_;  // 0 ASCII, 1 binary little endian, 2 binary big endian
  const std::string& name_;
};

inline void read_ply_soup(const std::string& data, const std::string& name, Polygon_soup& soup)
{
  Text_lines lines(data);
  std::vector<std::string> t;
  if(!lines.next(t) || t[0] != "ply") soup_error(name, "line 1", "not a PLY file (no 'ply' at the start)");
  int format = -1;
  std::vector<Ply_element> elements;
  std::size_t header_end = std::string::npos;
  // The header is text; its end is the byte after "end_header\n".
  while(lines.next(t)) {
    const std::string w = line_where(lines.line());
    if(t[0] == "format") {
      if(t.size() < 2) soup_error(name, w, "the format is missing");
      if(t[1] == "ascii") format = 0;
      else if(t[1] == "binary_little_endian") format = 1;
      else if(t[1] == "binary_big_endian") format = 2;
      else soup_error(name, w, "unknown format '" + t[1] + "'");
    } else if(t[0] == "element") {
      Ply_element e;
      if(t.size() != 3 || !parse_soup_integer(t[2], e.count) || e.count < 0)
        soup_error(name, w, "expected 'element NAME COUNT' with COUNT >= 0");
      e.name = t[1];
      elements.push_back(e);
    } else if(t[0] == "property") {
      if(elements.empty()) soup_error(name, w, "a property before any element");
      Ply_property p;
      bool ok = false;
      if(t.size() == 5 && t[1] == "list") {
        p.is_list = true;
        bool f1 = false;
        ok = ply_type(t[2], p.count_type, p.count_signed, f1) && !f1 && ply_type(t[3], p.type, p.is_signed, p.is_float);
        p.name = t[4];
      } else if(t.size() == 3) {
        ok = ply_type(t[1], p.type, p.is_signed, p.is_float);
        p.name = t[2];
      }
      if(!ok) soup_error(name, w, "expected 'property TYPE NAME' or 'property list COUNT_TYPE TYPE NAME' with PLY types");
      elements.back().properties.push_back(p);
    } else if(t[0] == "end_header") {
      const std::size_t at = data.find("end_header");
      header_end = data.find('\n', at);
      header_end = header_end == std::string::npos ? data.size() : header_end + 1;
      break;
    } else if(t[0] != "comment" && t[0] != "obj_info") {
      soup_error(name, w, "unknown header line '" + t[0] + "'");
    }
  }
  if(format < 0) soup_error(name, "header", "no 'format' line");
  if(header_end == std::string::npos) soup_error(name, "header", "truncated: no 'end_header'");
  Ply_values in(data, header_end, format, name);
  bool have_vertices = false;
  for(const Ply_element& e : elements) {
    std::size_t min_bytes = 0;
    for(const Ply_property& p : e.properties) min_bytes += std::size_t(in.min_bytes(p));
    check_soup_count(name, "element " + e.name, ("items of element " + e.name).c_str(), e.count, in.remaining(),
                     std::max<std::size_t>(1, min_bytes));
    const bool vertex = e.name == "vertex", face = e.name == "face";
    int xyz[3] = {-1, -1, -1}, indices = -1;
    for(std::size_t k = 0; k < e.properties.size(); ++k) {
      const Ply_property& p = e.properties[k];
      if(vertex && !p.is_list && (p.name == "x" || p.name == "y" || p.name == "z")) xyz[p.name[0] - 'x'] = int(k);
      if(face && p.is_list && (p.name == "vertex_indices" || p.name == "vertex_index")) indices = int(k);
    }
    if(vertex) {
      if(xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0) soup_error(name, "element vertex", "needs the properties x, y and z");
      if(have_vertices) soup_error(name, "element vertex", "a second vertex element");
      have_vertices = true;
      soup.points.resize(std::size_t(e.count));
    }
    if(face && indices < 0) soup_error(name, "element face", "needs the list property vertex_indices");
    if(face && !have_vertices) soup_error(name, "element face", "comes before the vertices");
    for(long long i = 0; i < e.count; ++i) {
      const std::string where = "element " + e.name + " " + std::to_string(i);
      for(std::size_t k = 0; k < e.properties.size(); ++k) {
        const Ply_property& p = e.properties[k];
        if(!p.is_list) {
          const double x = in.read(p.type, p.is_signed, p.is_float, where + " property " + p.name);
          if(vertex && (int(k) == xyz[0] || int(k) == xyz[1] || int(k) == xyz[2])) {
            if(!std::isfinite(x)) soup_error(name, where, "coordinate " + p.name + " is not finite");
            soup.points[std::size_t(i)][std::size_t(p.name[0] - 'x')] = x;
          }
          continue;
        }
        const double n = in.read(p.count_type, p.count_signed, false, where + " list size of " + p.name);
        const std::size_t item = std::size_t(format == 0 ? 2 : p.type);
        if(!(n >= 0) || n > double(in.remaining() / item)) {
          std::ostringstream s;
          s << "list " << p.name << " announces " << n << " items, but " << in.remaining() << " bytes remain";
          soup_error(name, where, s.str());
        }
        std::vector<std::size_t> poly;
        if(int(k) == indices) poly.reserve(std::size_t(n));
        for(std::size_t j = 0; j < std::size_t(n); ++j) {
          const double v = in.read(p.type, p.is_signed, p.is_float, where + " property " + p.name);
          if(int(k) != indices) continue;
          if(!(v == std::floor(v)) || !(std::abs(v) < 9e15)) soup_error(name, where, "vertex index is not an integer");
          poly.push_back(check_soup_index(name, where, static_cast<long long>(v), soup.points.size(), "indices from 0", static_cast<long long>(v)));
        }
        if(int(k) == indices) soup.polygons.push_back(std::move(poly));
      }
    }
  }
  if(!have_vertices) soup_error(name, "header", "no vertex element");
}

} // namespace internal
} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_IO_INTERNAL_POLYGON_SOUP_READERS_H
