// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// Writers of the command line's output: the output folder, summary.json and PNG pictures.
// Pictures are drawn from a Raster of sampled values, so that the drawing code knows nothing of
// grids, surfaces or dimensions: a 2D field, a slice of a 3D one or a rendered surface all
// become a Raster.

#ifndef AG_CLI_OUTPUT_H
#define AG_CLI_OUTPUT_H

#include <nlohmann/json.hpp>

#include <array>
#include <string>
#include <vector>

namespace ag_cli {

/// JSON objects keep the order in which keys are written, so that summary.json reads top-down.
typedef nlohmann::ordered_json Json;

/// `[x, y, z]` of a 3D point or vector (anything with `[0]`, `[1]`, `[2]`).
template <class V>
Json vec3_json(const V& v)
{
  return Json::array({v[0], v[1], v[2]});
}

/// Creates `directory` (and its parents) if needed and checks that a file can be written in it.
/// Throws Usage_error naming `option` and the directory otherwise.
void prepare_output_directory(const std::string& directory, const std::string& option = "out");

/// `directory/name`.
std::string join_path(const std::string& directory, const std::string& name);

/// The path of `relative` in the data cache of scripts/fetch_data.sh, or "" if absent: looked up
/// in $AG_DATA_CACHE, in data/cache below the working directory (scripts/run_demo.sh runs from
/// the repository), and in data/cache two levels above the executable (build/bin/).
std::string find_data(const std::string& relative);

/// Writes `j` pretty-printed to `path`; throws std::runtime_error naming the file on failure.
void write_json(const std::string& path, const Json& j);

/// Writes `text` to `path`; throws std::runtime_error naming the file on failure.
void write_text(const std::string& path, const std::string& text);

/// A picture to draw: values and labels per pixel, row 0 at the top.
struct Raster
{
  int width = 0;
  int height = 0;
  /// The distance per pixel; not finite where unreached or outside the domain.
  std::vector<double> value;
  /// The label per pixel (-1: none). Boundaries between labels are drawn when there are several.
  std::vector<int> label;
  /// Points to mark (seeds), in pixel coordinates (x to the right, y down).
  std::vector<std::array<double, 2>> marks;
  /// A caption drawn under the picture (empty: none).
  std::string title;
};

/// What was drawn: the isoline spacing and the largest finite value (the colour scale's top).
struct Picture_info
{
  double isoline_step = 0;
  double max_value = 0;
};

/// Whether this build can write PNG files (CImg and libpng were found).
bool pictures_available();

/*!
Draws `r` to the PNG file `path`: values coloured from dark blue (0) to yellow (the largest value),
dark isolines at a round spacing (about 15 of them), label boundaries in white, marks as white
dots, unreached pixels grey, and a colour bar with the range and the isoline spacing.
Throws std::runtime_error if the file cannot be written or pictures are not available.
*/
Picture_info write_distance_png(const Raster& r, const std::string& path);

/// A round spacing ("1, 2, 2.5 or 5 times a power of ten") giving about `count` steps up to `max`.
double nice_step(double max, int count);

/// The colour map of the pictures (viridis): `t` in [0, 1] from dark blue to yellow, clamped.
std::array<unsigned char, 3> colour_of(double t);

/// `v` with four significant digits ("%.4g"), as the pictures' legends print numbers.
std::string format_number(double v);

} // namespace ag_cli

#endif // AG_CLI_OUTPUT_H
