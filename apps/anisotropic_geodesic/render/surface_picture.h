// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// Pictures of 3D surfaces (paper Fig. 1, 2, 5, 10, 11): a triangle mesh shaded and coloured by
// distance with crisp isolines, label regions, paths and seed dots, rendered without a display
// by a small z-buffer rasteriser; several panels side by side (isotropic | MC | MDC).

#ifndef AG_CLI_SURFACE_PICTURE_H
#define AG_CLI_SURFACE_PICTURE_H

#include "output/output.h"

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace ag_cli {

typedef std::array<double, 3> Vec3;
typedef std::array<unsigned char, 3> Rgb8;

/// One panel: a triangle surface and what is drawn on it.
struct Surface_panel
{
  std::vector<Vec3> vertices;
  /// Vertex indices; the orientation does not matter (two-sided lighting).
  std::vector<std::array<int, 3>> triangles;
  /// The distance per vertex; not finite where unreached (drawn grey). Empty: plain grey surface.
  std::vector<double> value;
  /// The label per vertex (-1: none); non-empty: regions in distinct colours, boundaries dark.
  std::vector<int> label;
  /// Polylines on the surface, drawn thick with depth test.
  std::vector<std::vector<Vec3>> paths;
  /// The colour of each path (missing entries: red, then blue, magenta, cyan, ...).
  std::vector<Rgb8> path_colours;
  /// Points to mark (seeds, targets): white dots with a dark rim.
  std::vector<Vec3> marks;
  /// The caption above the panel (empty: none).
  std::string title;
};

/// How to look at the panels and how to colour them.
struct View
{
  /// The camera turns around the z axis by `azimuth` (0: looking from +x) and rises by `elevation`
  /// above the xy plane, both in degrees; it looks at the centre of the bounding box.
  double azimuth = 35;
  double elevation = 30;
  /// Perspective (field of view about 30 degrees) or orthographic projection.
  bool perspective = true;
  /// The width in pixels of each panel.
  int panel_size = 600;
  /// Supersampling factor per axis (anti-aliasing); 1 disables it.
  int supersampling = 2;
  /// One colour scale for all panels (the largest value over all): set it when the panels show
  /// comparable values; otherwise each panel has its own scale.
  bool shared_scale = false;
  /// The top of the colour scale; 0: the largest finite value.
  double max_value = 0;
  /// The isoline spacing; 0: a round value giving about `isoline_count` isolines; negative: none.
  double isoline_step = 0;
  int isoline_count = 15;
  /// Path width and mark radius in output pixels.
  double path_width = 5;
  double mark_radius = 5;
};

/// The default view with the camera at `azimuth` and `elevation` (degrees).
inline View camera_view(double azimuth, double elevation)
{
  View v;
  v.azimuth = azimuth;
  v.elevation = elevation;
  return v;
}

/// An RGB picture, row 0 at the top, 3 bytes per pixel.
struct Rgb_image
{
  int width = 0;
  int height = 0;
  std::vector<unsigned char> rgb;
};

/*!
Renders `panel` (without caption or colour bar) to a `width` x `height` picture on a white
background, the surface fitted to it, coloured with `max_value` as the top of the scale and isolines every `isoline_step`
(no isolines if it is not positive). Needs no display and no CImg.
Throws std::invalid_argument if a triangle refers to a missing vertex or a per-vertex array has
the wrong size.
*/
Rgb_image render_surface(const Surface_panel& panel, const View& view, int width, int height, double max_value,
                         double isoline_step);

/// The height / width ratio of `panel`'s vertices as `view` projects them.
double projected_aspect(const Surface_panel& panel, const View& view);

/*!
Draws `panels` side by side to the PNG file `path`, each `view.panel_size` pixels wide and as
high as the surfaces need on screen (0.4 to 1.25 times the width), with its caption above and a colour bar with the range and the isoline spacing under it.
Returns the isoline spacing and the scale's top of the first panel (of all with a shared scale).
Throws std::runtime_error if the file cannot be written or pictures are not available, and
std::invalid_argument for inconsistent panels.
*/
Picture_info write_surface_png(const std::vector<Surface_panel>& panels, const std::string& path,
                               const View& view = View());

/// The colour of label `l` in label pictures (a palette of distinct colours; grey for l < 0).
Rgb8 label_colour(int l);

/// Per-vertex colours for `value` with the pictures' colour map (`max_value` 0: the largest
/// finite value), grey where not finite: the colours of the PLY output.
std::vector<Rgb8> vertex_colours(const std::vector<double>& value, double max_value = 0);

/*!
A triangle mesh of an `nu` x `nv` grid of points: vertex `i + nu * j` is `point_of(i, j)`,
two triangles per grid cell; a periodic axis gets the cells that wrap around (last to first
column or row), so that a torus or a cylinder is closed. Returned as a panel with only vertices
and triangles filled.
\tparam F a functor `Vec3(int i, int j)`
*/
template <class F>
Surface_panel grid_surface_mesh(int nu, int nv, bool periodic_u, bool periodic_v, F point_of)
{
  Surface_panel p;
  if(nu < 2 || nv < 2) return p;
  p.vertices.reserve(std::size_t(nu) * nv);
  for(int j = 0; j < nv; ++j)
    for(int i = 0; i < nu; ++i) p.vertices.push_back(point_of(i, j));
  const int cu = periodic_u ? nu : nu - 1, cv = periodic_v ? nv : nv - 1;
  p.triangles.reserve(std::size_t(2) * cu * cv);
  for(int j = 0; j < cv; ++j)
    for(int i = 0; i < cu; ++i) {
      const int i1 = (i + 1) % nu, j1 = (j + 1) % nv;
      const int a = i + nu * j, b = i1 + nu * j, c = i1 + nu * j1, d = i + nu * j1;
      p.triangles.push_back({a, b, c});
      p.triangles.push_back({a, c, d});
    }
  return p;
}

} // namespace ag_cli

#endif // AG_CLI_SURFACE_PICTURE_H
