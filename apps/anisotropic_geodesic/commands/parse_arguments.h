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
#include <string>
#include <vector>

namespace ag_cli {

/// A symmetric d x d matrix, row-major, d = 2 or 3.
typedef std::vector<std::vector<double>> Matrix;

/// A finite floating-point number ("2", "-1.5e-3"); `option` names the option in errors.
double parse_number(const std::string& option, const std::string& text);

/// A non-negative integer that fits an int.
int parse_count(const std::string& option, const std::string& text);

/// A comma-separated list of finite numbers.
std::vector<double> parse_numbers(const std::string& option, const std::string& text);

/// Grid sizes "NxN", "NUxNV" or "NxNxN": 2 or 3 integers >= 2.
std::vector<int> parse_grid_sizes(const std::string& option, const std::string& text);

/// A point of `dimension` comma-separated coordinates.
std::vector<double> parse_point(const std::string& option, const std::string& text, int dimension);

/// The extent: "a,b" (every axis) or "x0,x1,y0,y1[,z0,z1]", each interval with x0 < x1.
std::vector<std::array<double, 2>> parse_extent(const std::string& option, const std::string& text,
                                                int dimension);

/// The periodic axes: "none" or letters among "x", "y", "z" (for instance "xy").
std::vector<bool> parse_periodic_axes(const std::string& option, const std::string& text, int dimension);

/*!
A constant metric: "isotropic" (the identity), or "constant[:m11=..,m12=..,m22=..]" in 2D and
"constant[:m11=..,m12=..,m13=..,m22=..,m23=..,m33=..]" in 3D. Entries not given are those of the
identity. Only the upper triangle is named; the matrix is symmetric. Whether it is positive
definite is checked by the library, which names the tensor.
*/
Matrix parse_constant_metric(const std::string& option, const std::string& text, int dimension);

} // namespace ag_cli

#endif // AG_CLI_PARSE_ARGUMENTS_H
