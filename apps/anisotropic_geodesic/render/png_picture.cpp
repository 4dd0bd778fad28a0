// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// PNG pictures of rasters with CImg (render/cimg.h); the colour map and the number format of
// every picture.

#include "output/output.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "render/cimg.h"

namespace ag_cli {

// Viridis (matplotlib), sampled at nine points: perceptually uniform and readable in grey.
// Outside the CImg block: surface_picture.cpp and the PLY colours use it too.
std::array<unsigned char, 3> colour_of(double t)
{
  static const double table[9][3] = {{68, 1, 84},    {71, 44, 122},  {59, 81, 139},  {44, 113, 142}, {33, 144, 141},
                                     {39, 173, 129}, {92, 200, 99},  {170, 220, 50}, {253, 231, 37}};
  t = std::isfinite(t) ? std::clamp(t, 0.0, 1.0) * 8 : 0.0;
  const int i = std::min(int(t), 7);
  const double f = t - i;
  std::array<unsigned char, 3> c;
  for(int k = 0; k < 3; ++k) c[k] = (unsigned char)std::lround((1 - f) * table[i][k] + f * table[i + 1][k]);
  return c;
}

std::string format_number(double v)
{
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

#ifdef AG_HAVE_CIMG

namespace {

typedef std::array<unsigned char, 3> Rgb;

double largest_finite(const std::vector<double>& v)
{
  double m = 0;
  for(double x : v)
    if(std::isfinite(x)) m = std::max(m, x);
  return m;
}

bool several_labels(const std::vector<int>& labels)
{
  int first = -1;
  for(int l : labels) {
    if(l < 0) continue;
    if(first < 0) first = l;
    else if(l != first) return true;
  }
  return false;
}

// The colour of pixel (x, y): the colour map, darkened on isolines, white on label boundaries.
Rgb pixel_colour(const Raster& r, int x, int y, const Picture_info& info, bool boundaries)
{
  const std::size_t i = std::size_t(y) * r.width + x;
  const double v = r.value[i];
  if(!std::isfinite(v)) return {200, 200, 200};
  if(boundaries) {
    for(std::size_t j : {x + 1 < r.width ? i + 1 : i, y + 1 < r.height ? i + r.width : i})
      if(r.label[j] >= 0 && r.label[i] >= 0 && r.label[j] != r.label[i]) return {255, 255, 255};
  }
  Rgb c = colour_of(info.max_value > 0 ? v / info.max_value : 0);
  const double level = std::floor(v / info.isoline_step);
  for(std::size_t j : {x + 1 < r.width ? i + 1 : i, y + 1 < r.height ? i + r.width : i})
    if(std::isfinite(r.value[j]) && std::floor(r.value[j] / info.isoline_step) != level) {
      for(auto& k : c) k = (unsigned char)(k * 0.25);
      break;
    }
  return c;
}

} // namespace

bool pictures_available() { return true; }

Picture_info write_distance_png(const Raster& r, const std::string& path)
{
  cimg_library::cimg::exception_mode(0); // errors become exceptions, nothing printed
  Picture_info info;
  info.max_value = largest_finite(r.value);
  info.isoline_step = nice_step(info.max_value, 15);
  const bool boundaries = several_labels(r.label);
  const int legend = r.title.empty() ? 40 : 56;
  cimg_library::CImg<unsigned char> img(r.width, r.height + legend, 1, 3, 255);
  for(int y = 0; y < r.height; ++y)
    for(int x = 0; x < r.width; ++x) {
      const Rgb c = pixel_colour(r, x, y, info, boundaries);
      for(int k = 0; k < 3; ++k) img(x, y, 0, k) = c[k];
    }
  const unsigned char black[3] = {0, 0, 0}, white[3] = {255, 255, 255};
  for(const auto& m : r.marks) {
    img.draw_circle(int(std::lround(m[0])), int(std::lround(m[1])), 5, black);
    img.draw_circle(int(std::lround(m[0])), int(std::lround(m[1])), 3, white);
  }
  // Colour bar from 0 to the largest value, its range and the isoline spacing under it.
  const int bar_x0 = 8, bar_x1 = std::max(bar_x0 + 1, r.width - 8), bar_y = r.height + 6;
  for(int x = bar_x0; x < bar_x1; ++x) {
    const Rgb c = colour_of(double(x - bar_x0) / (bar_x1 - bar_x0 - 1 > 0 ? bar_x1 - bar_x0 - 1 : 1));
    for(int y = bar_y; y < bar_y + 12; ++y)
      for(int k = 0; k < 3; ++k) img(x, y, 0, k) = c[k];
  }
  const std::string lo = "0", hi = format_number(info.max_value),
                    mid = "isolines every " + format_number(info.isoline_step);
  img.draw_text(bar_x0, bar_y + 15, "%s", black, 0, 1.0f, 13, lo.c_str());
  img.draw_text(std::max(bar_x0, bar_x1 - 7 * int(hi.size())), bar_y + 15, "%s", black, 0, 1.0f, 13, hi.c_str());
  img.draw_text(std::max(bar_x0, (r.width - 7 * int(mid.size())) / 2), bar_y + 15, "%s", black, 0, 1.0f, 13,
                mid.c_str());
  if(!r.title.empty()) img.draw_text(bar_x0, bar_y + 32, "%s", black, 0, 1.0f, 13, r.title.c_str());
  try {
    img.save_png(path.c_str());
  } catch(const cimg_library::CImgException&) {
    throw std::runtime_error("cannot write '" + path + "'");
  }
  return info;
}

#else // no CImg: the rest of the output is still written.

bool pictures_available() { return false; }

Picture_info write_distance_png(const Raster&, const std::string& path)
{
  throw std::runtime_error("cannot write '" + path + "': this build has no PNG support (CImg or libpng missing)");
}

#endif

} // namespace ag_cli
