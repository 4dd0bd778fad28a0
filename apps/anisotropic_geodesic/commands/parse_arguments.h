// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// Parsers for the values of command-line options ("101x101", "1.5,-2", "constant:m11=2,m12=1").
// Every parser throws Usage_error with a message that names the option and the bad value, so
// the subcommands never have to phrase errors themselves.

#ifndef AG_CLI_PARSE_ARGUMENTS_H
#define AG_CLI_PARSE_ARGUMENTS_H

#include <array>
#include <cstdint>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace ag_cli {

/// A point as the messages print it ("1.5,-2"): the inverse of parse_point().
template <class Point>
std::string point_text(const Point& p)
{
  std::ostringstream s;
  for(std::size_t i = 0; i < p.size(); ++i) s << (i ? "," : "") << p[i];
  return s.str();
}

/// A symmetric d x d matrix, row-major, d = 2 or 3.
typedef std::vector<std::vector<double>> Matrix;

/// A finite floating-point number ("2", "-1.5e-3"); `option` names the option in errors.
double parse_number(const std::string& option, const std::string& text);

/// A non-negative integer that fits an int.
int parse_count(const std::string& option, const std::string& text);

/// A memory size: bytes ("1e9"), with a binary unit ("512M", "4G": K, M, G, T) or a percentage of
/// the physical memory ("25%").
std::uint64_t parse_memory_size(const std::string& option, const std::string& text);

/// A comma-separated list of finite numbers.
std::vector<double> parse_numbers(const std::string& option, const std::string& text);

/// Grid sizes "NxN", "NUxNV" or "NxNxN": 2 or 3 integers >= 2.
std::vector<int> parse_grid_sizes(const std::string& option, const std::string& text);

/// A point of `dimension` comma-separated coordinates.
std::vector<double> parse_point(const std::string& option, const std::string& text, int dimension);

/// A point of `N` comma-separated coordinates, as an array.
template <std::size_t N>
std::array<double, N> parse_point_array(const std::string& option, const std::string& text)
{
  const std::vector<double> v = parse_point(option, text, int(N));
  std::array<double, N> p;
  for(std::size_t i = 0; i < N; ++i) p[i] = v[i];
  return p;
}

/// The extent: "a,b" (every axis) or "x0,x1,y0,y1[,z0,z1]", each interval with x0 < x1.
std::vector<std::array<double, 2>> parse_extent(const std::string& option, const std::string& text,
                                                int dimension);

/// The periodic axes: "none" or letters among "x", "y", "z" (for instance "xy").
std::vector<bool> parse_periodic_axes(const std::string& option, const std::string& text, int dimension);

/// A metric of a surface, "TYPE[:key=value,...]", split: its type and its settings (key, value) in
/// order (a setting without '=' has an empty value). Each domain checks the names.
struct Metric_text
{
  std::string type;
  std::vector<std::pair<std::string, std::string>> settings;
};

Metric_text split_metric_text(const std::string& text);

/*!
A constant metric: "isotropic" (the identity), or "constant[:m11=..,m12=..,m22=..]" in 2D and
"constant[:m11=..,m12=..,m13=..,m22=..,m23=..,m33=..]" in 3D. Entries not given are those of the
identity. Only the upper triangle is named; the matrix is symmetric. Whether it is positive
definite is checked by the library, which names the tensor.
*/
Matrix parse_constant_metric(const std::string& option, const std::string& text, int dimension);

} // namespace ag_cli

#endif // AG_CLI_PARSE_ARGUMENTS_H
