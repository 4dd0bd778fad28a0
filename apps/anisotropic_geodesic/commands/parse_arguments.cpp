// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#include "commands/parse_arguments.h"

#include "commands/cli_error.h"

#include <CGAL/Anisotropic_geodesic/Resource_limits.h>

#include <cctype>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace ag_cli {

namespace AG = CGAL::Anisotropic_geodesic;

std::uint64_t parse_memory_size(const std::string& option, const std::string& text)
{
  std::string number = text;
  double unit = 1;
  const bool percent = !number.empty() && number.back() == '%';
  if(percent) {
    number.pop_back();
  } else if(!number.empty() && std::string("kKmMgGtT").find(number.back()) != std::string::npos) {
    const char c = char(std::toupper(static_cast<unsigned char>(number.back())));
    unit = c == 'K' ? 1024.0 : c == 'M' ? 1048576.0 : c == 'G' ? 1073741824.0 : 1099511627776.0;
    number.pop_back();
  }
  const double v = parse_number(option, number);
  if(!(v > 0)) throw Usage_error(bad_argument(option, text, "the memory limit must be positive"));
  double bytes = v * unit;
  if(percent) {
    const std::uint64_t physical = AG::physical_memory();
    if(physical == 0) throw Usage_error(bad_argument(option, text, "the physical memory is unknown here: give bytes"));
    if(v > 100) throw Usage_error(bad_argument(option, text, "a percentage of the physical memory is at most 100%"));
    bytes = double(physical) * v / 100;
  }
  if(!(bytes >= 1 && bytes < 1.8e19)) throw Usage_error(bad_argument(option, text, "out of range"));
  return std::uint64_t(bytes);
}


namespace {

std::vector<std::string> split(const std::string& text, char separator)
{
  std::vector<std::string> parts;
  std::string::size_type start = 0;
  while(true) {
    const std::string::size_type end = text.find(separator, start);
    parts.push_back(text.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if(end == std::string::npos) return parts;
    start = end + 1;
  }
}

// A number inside a larger value: the error quotes the whole value and names the bad part.
double number_in(const std::string& option, const std::string& whole, const std::string& part)
{
  const char* begin = part.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  // strtod skips leading blanks and accepts "nan" and "inf": we refuse both.
  const bool complete = !part.empty() && end == begin + part.size() && part.find(' ') == std::string::npos;
  if(!complete)
    throw Usage_error(bad_argument(option, whole, "'" + part + "' is not a number"));
  if(!std::isfinite(v) || errno == ERANGE)
    throw Usage_error(bad_argument(option, whole, "'" + part + "' is not a finite number"));
  return v;
}

std::string axis_name(int a) { return std::string(1, "xyz"[a]); }

} // namespace

double parse_number(const std::string& option, const std::string& text)
{
  return number_in(option, text, text);
}

int parse_count(const std::string& option, const std::string& text)
{
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(begin, &end, 10);
  if(text.empty() || end != begin + text.size() || text[0] == ' ' || text[0] == '+')
    throw Usage_error(bad_argument(option, text, "not an integer"));
  if(errno == ERANGE || v < 0 || v > INT_MAX)
    throw Usage_error(bad_argument(option, text, "expected an integer between 0 and " + std::to_string(INT_MAX)));
  return int(v);
}

std::vector<double> parse_numbers(const std::string& option, const std::string& text)
{
  std::vector<double> values;
  for(const std::string& part : split(text, ','))
    values.push_back(number_in(option, text, part));
  return values;
}

std::vector<int> parse_grid_sizes(const std::string& option, const std::string& text)
{
  const std::vector<std::string> parts = split(text, 'x');
  if(parts.size() != 2 && parts.size() != 3)
    throw Usage_error(bad_argument(option, text, "expected NxN (2D) or NxNxN (3D)"));
  std::vector<int> sizes;
  for(const std::string& part : parts) {
    int n;
    try {
      n = parse_count(option, part);
    } catch(const Usage_error&) {
      throw Usage_error(bad_argument(option, text, "'" + part + "' is not a positive integer; expected NxN or NxNxN"));
    }
    if(n < 2)
      throw Usage_error(bad_argument(option, text, "every size must be at least 2, got " + part));
    sizes.push_back(n);
  }
  return sizes;
}

std::vector<double> parse_point(const std::string& option, const std::string& text, int dimension)
{
  std::vector<double> p = parse_numbers(option, text);
  if(int(p.size()) != dimension) {
    std::ostringstream s;
    s << "expected " << dimension << " coordinates for a " << dimension << "D grid, got " << p.size();
    throw Usage_error(bad_argument(option, text, s.str()));
  }
  return p;
}

std::vector<std::array<double, 2>> parse_extent(const std::string& option, const std::string& text,
                                                int dimension)
{
  const std::vector<double> v = parse_numbers(option, text);
  if(v.size() != 2 && int(v.size()) != 2 * dimension) {
    std::ostringstream s;
    s << "expected 2 numbers (a,b for every axis) or " << 2 * dimension << " (min,max per axis), got " << v.size();
    throw Usage_error(bad_argument(option, text, s.str()));
  }
  std::vector<std::array<double, 2>> extent;
  for(int a = 0; a < dimension; ++a) {
    const std::size_t k = v.size() == 2 ? 0 : std::size_t(2 * a);
    if(!(v[k] < v[k + 1]))
      throw Usage_error(bad_argument(option, text, "the " + axis_name(a) + " interval is empty (min must be < max)"));
    extent.push_back({v[k], v[k + 1]});
  }
  return extent;
}

std::vector<bool> parse_periodic_axes(const std::string& option, const std::string& text, int dimension)
{
  std::vector<bool> periodic(dimension, false);
  if(text == "none") return periodic;
  if(text.empty())
    throw Usage_error(bad_argument(option, text, "expected axis letters such as x, y or xy, or none"));
  for(char c : text) {
    const std::string letters = std::string("xyz").substr(0, dimension);
    const std::string::size_type a = letters.find(c);
    if(a == std::string::npos)
      throw Usage_error(bad_argument(option, text, std::string("'") + c + "' is not an axis of a " +
                                                       std::to_string(dimension) + "D grid (expected letters among " +
                                                       letters + ")"));
    if(periodic[a])
      throw Usage_error(bad_argument(option, text, std::string("axis ") + c + " is given twice"));
    periodic[a] = true;
  }
  return periodic;
}

Metric_text split_metric_text(const std::string& text)
{
  Metric_text m;
  const std::size_t colon = text.find(':');
  m.type = text.substr(0, colon);
  if(colon == std::string::npos) return m;
  std::stringstream items(text.substr(colon + 1));
  std::string item;
  while(std::getline(items, item, ',')) {
    const std::size_t eq = item.find('=');
    m.settings.emplace_back(item.substr(0, eq), eq == std::string::npos ? "" : item.substr(eq + 1));
  }
  return m;
}

Matrix parse_constant_metric(const std::string& option, const std::string& text, int dimension)
{
  Matrix m(dimension, std::vector<double>(dimension, 0.0));
  for(int i = 0; i < dimension; ++i) m[i][i] = 1.0;
  if(text == "isotropic" || text == "constant") return m;
  const std::string prefix = "constant:";
  if(text.compare(0, prefix.size(), prefix) != 0)
    throw Usage_error(bad_argument(option, text, "unknown metric; expected isotropic or constant:m11=..,m12=..,..."));
  std::vector<bool> seen(9, false);
  for(const std::string& item : split(text.substr(prefix.size()), ',')) {
    const std::string::size_type eq = item.find('=');
    const std::string key = item.substr(0, eq);
    if(eq == std::string::npos)
      throw Usage_error(bad_argument(option, text, "'" + item + "' is not of the form mij=value"));
    const bool well_formed = key.size() == 3 && key[0] == 'm' && key[1] >= '1' && key[1] <= '3' &&
                             key[2] >= '1' && key[2] <= '3';
    if(!well_formed)
      throw Usage_error(bad_argument(option, text, "unknown entry '" + key + "' (expected m11, m12, ...)"));
    const int i = key[1] - '1', j = key[2] - '1';
    if(i >= dimension || j >= dimension)
      throw Usage_error(bad_argument(option, text, "entry " + key + " needs a 3D grid (the grid is " +
                                                       std::to_string(dimension) + "D)"));
    if(i > j)
      throw Usage_error(bad_argument(option, text, "entry " + key + ": name the upper triangle only (m" +
                                                       key.substr(2, 1) + key.substr(1, 1) + ")"));
    if(seen[3 * i + j])
      throw Usage_error(bad_argument(option, text, "entry " + key + " is given twice"));
    seen[3 * i + j] = true;
    const double v = number_in(option, text, item.substr(eq + 1));
    m[i][j] = m[j][i] = v;
  }
  return m;
}

} // namespace ag_cli
