// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// The surface rasteriser. A deferred renderer: pass 1 keeps, per (supersampled) pixel, the
// nearest triangle and the pixel's barycentric coordinates in it; pass 2 shades each visible
// pixel once (Lambert + ambient + a little specular, normals interpolated from the vertices),
// colours it by the interpolated value and darkens it near isolines. The isoline test divides
// the distance to the nearest level by the value's screen-space gradient over the triangle, so
// isolines have the same width in pixels everywhere. Paths and marks are then drawn over it with
// a depth test against the surface. CImg only writes the PNG and draws the text.

#include "render/surface_picture.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "render/cimg.h"

namespace ag_cli {

namespace {

Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec3 scale(const Vec3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 cross(const Vec3& a, const Vec3& b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3 normalized(const Vec3& a)
{
  const double n = std::sqrt(dot(a, a));
  return n > 0 ? scale(a, 1 / n) : Vec3{0, 0, 0};
}

// floor(x) clamped to [lo, hi]; NaN gives lo (a plain int conversion of NaN or of a huge value
// is undefined behaviour).
int clamped_floor(double x, int lo, int hi)
{
  if(!(x > lo)) return lo;
  if(!(x < hi)) return hi;
  return int(std::floor(x));
}

bool finite_point(const Vec3& p) { return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]); }

const Rgb8 default_path_colours[] = {{220, 30, 30}, {30, 90, 230}, {230, 30, 200}, {0, 200, 220}, {255, 150, 0}};

void check_panel(const Surface_panel& p)
{
  const std::size_t n = p.vertices.size();
  for(std::size_t t = 0; t < p.triangles.size(); ++t)
    for(int v : p.triangles[t])
      if(v < 0 || std::size_t(v) >= n)
        throw std::invalid_argument("surface picture: triangle " + std::to_string(t) + " refers to vertex " +
                                    std::to_string(v) + " of " + std::to_string(n));
  if(!p.value.empty() && p.value.size() != n)
    throw std::invalid_argument("surface picture: " + std::to_string(p.value.size()) + " values for " +
                                std::to_string(n) + " vertices");
  if(!p.label.empty() && p.label.size() != n)
    throw std::invalid_argument("surface picture: " + std::to_string(p.label.size()) + " labels for " +
                                std::to_string(n) + " vertices");
}

double largest_finite(const std::vector<double>& v)
{
  double m = 0;
  for(double x : v)
    if(std::isfinite(x)) m = std::max(m, x);
  return m;
}

// The camera: world point -> (screen x, screen y, depth), fitted to the vertices of a panel.
struct Camera
{
  Vec3 eye, right, up, forward;
  bool perspective;
  double s = 1, cx = 0, cy = 0, half_w = 0, half_h = 0;
  double aspect = 1; // height / width of the projected vertices
  double radius = 1; // of the scene, for depth offsets

  Camera(const Surface_panel& p, const View& view, int width, int height)
  {
    const double deg = 3.14159265358979323846 / 180;
    Vec3 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
            std::numeric_limits<double>::infinity()};
    Vec3 hi = scale(lo, -1);
    for(const Vec3& v : p.vertices)
      for(int k = 0; k < 3 && finite_point(v); ++k) {
        lo[k] = std::min(lo[k], v[k]);
        hi[k] = std::max(hi[k], v[k]);
      }
    if(!(lo[0] <= hi[0])) lo = hi = Vec3{0, 0, 0}; // no finite vertex
    const Vec3 centre = scale(add(lo, hi), 0.5);
    radius = std::max(0.5 * std::sqrt(dot(sub(hi, lo), sub(hi, lo))), 1e-300);
    const double az = view.azimuth * deg, el = std::clamp(view.elevation, -89.9, 89.9) * deg;
    const Vec3 to_eye{std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
    forward = scale(to_eye, -1);
    right = normalized(cross(forward, Vec3{0, 0, 1}));
    up = cross(right, forward);
    perspective = view.perspective;
    // Far enough that the bounding sphere fits in a 30 degree cone.
    eye = add(centre, scale(to_eye, radius / std::sin(15 * deg)));
    // Fit the projected vertices in the panel with a 4% margin.
    double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
    for(const Vec3& v : p.vertices) {
      if(!finite_point(v)) continue;
      const Vec3 q = camera_xyz(v);
      x0 = std::min(x0, q[0]), x1 = std::max(x1, q[0]), y0 = std::min(y0, q[1]), y1 = std::max(y1, q[1]);
    }
    if(!(x0 <= x1)) x0 = x1 = y0 = y1 = 0;
    aspect = (y1 - y0) / std::max(x1 - x0, 1e-300);
    s = 0.92 * std::min(width / std::max(x1 - x0, 1e-300), height / std::max(y1 - y0, 1e-300));
    cx = 0.5 * (x0 + x1);
    cy = 0.5 * (y0 + y1);
    half_w = 0.5 * width;
    half_h = 0.5 * height;
  }

  // Camera-plane coordinates (before the fit) and depth along the view direction.
  Vec3 camera_xyz(const Vec3& v) const
  {
    const Vec3 d = sub(v, eye);
    const double z = dot(d, forward);
    double x = dot(d, right), y = dot(d, up);
    if(perspective) {
      x /= z;
      y /= z;
    }
    return {x, y, z};
  }

  Vec3 project(const Vec3& v) const
  {
    const Vec3 q = camera_xyz(v);
    return {half_w + s * (q[0] - cx), half_h - s * (q[1] - cy), q[2]};
  }

  // The unit vector from `v` towards the eye.
  Vec3 to_viewer(const Vec3& v) const { return perspective ? normalized(sub(eye, v)) : scale(forward, -1); }
};

struct Gbuffer
{
  int w, h;
  std::vector<float> depth;
  std::vector<int> tri;
  std::vector<float> b1, b2; // barycentric weights of the triangle's 2nd and 3rd vertices
  Gbuffer(int width, int height)
    : w(width), h(height), depth(std::size_t(w) * h, std::numeric_limits<float>::infinity()),
      tri(std::size_t(w) * h, -1), b1(std::size_t(w) * h), b2(std::size_t(w) * h)
  {
  }
};

void rasterise(const std::vector<Vec3>& screen, const std::vector<std::array<int, 3>>& triangles, Gbuffer& g)
{
  const int n = g.w, m = g.h;
  for(std::size_t t = 0; t < triangles.size(); ++t) {
    const Vec3 &a = screen[triangles[t][0]], &b = screen[triangles[t][1]], &c = screen[triangles[t][2]];
    // Behind the eye (cannot happen with the fit) or not finite (bad input): skipped.
    if(!(a[2] > 0 && b[2] > 0 && c[2] > 0) || !finite_point(a) || !finite_point(b) || !finite_point(c)) continue;
    const double area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    if(!(std::abs(area) > 1e-12)) continue; // seen edge-on or degenerate: covers no pixel centre
    const int xa = -clamped_floor(0.5 - std::min({a[0], b[0], c[0]}), -n, 0); // ceil(min - 0.5)
    const int xb = clamped_floor(std::max({a[0], b[0], c[0]}) - 0.5, -1, n - 1);
    const int ya = -clamped_floor(0.5 - std::min({a[1], b[1], c[1]}), -m, 0);
    const int yb = clamped_floor(std::max({a[1], b[1], c[1]}) - 0.5, -1, m - 1);
    const double inv = 1 / area;
    // Barycentrics are affine in the pixel position: step them along the row.
    const double d1x = (c[1] - a[1]) * inv, d2x = (a[1] - b[1]) * inv;
    for(int y = ya; y <= yb; ++y) {
      const double py = y + 0.5, px = xa + 0.5;
      double w1 = ((px - a[0]) * (c[1] - a[1]) - (py - a[1]) * (c[0] - a[0])) * inv;
      double w2 = ((b[0] - a[0]) * (py - a[1]) - (b[1] - a[1]) * (px - a[0])) * inv;
      for(int x = xa; x <= xb; ++x, w1 += d1x, w2 += d2x) {
        const double w0 = 1 - w1 - w2;
        const double eps = -1e-9;
        if(w0 < eps || w1 < eps || w2 < eps) continue;
        const float z = float(w0 * a[2] + w1 * b[2] + w2 * c[2]);
        const std::size_t i = std::size_t(y) * n + x;
        if(z < g.depth[i]) {
          g.depth[i] = z;
          g.tri[i] = int(t);
          g.b1[i] = float(w1);
          g.b2[i] = float(w2);
        }
      }
    }
  }
}

// A thick polyline with a dark rim, drawn where it is not behind the surface.
void draw_path(std::vector<float>& rgb, const Gbuffer& g, const std::vector<Vec3>& pts, const Rgb8& colour,
               double radius, double rim, double bias)
{
  const int n = g.w, m = g.h;
  const Rgb8 dark{20, 20, 20};
  for(int pass = 0; pass < 2; ++pass) {
    const double r = pass == 0 ? radius : std::max(0.5, radius - rim);
    const Rgb8& col = pass == 0 ? dark : colour;
    for(std::size_t k = 0; k + 1 < pts.size() || (k == 0 && pts.size() == 1); ++k) {
      const Vec3& p = pts[k];
      const Vec3& q = pts.size() == 1 ? pts[k] : pts[k + 1];
      if(!finite_point(p) || !finite_point(q) || !(p[2] > 0 && q[2] > 0)) continue;
      const int xa = clamped_floor(std::min(p[0], q[0]) - r, 0, n);
      const int xb = clamped_floor(std::max(p[0], q[0]) + r + 1, -1, n - 1);
      const int ya = clamped_floor(std::min(p[1], q[1]) - r, 0, m);
      const int yb = clamped_floor(std::max(p[1], q[1]) + r + 1, -1, m - 1);
      const double dx = q[0] - p[0], dy = q[1] - p[1], len2 = dx * dx + dy * dy;
      for(int y = ya; y <= yb; ++y)
        for(int x = xa; x <= xb; ++x) {
          const double px = x + 0.5 - p[0], py = y + 0.5 - p[1];
          const double t = len2 > 0 ? std::clamp((px * dx + py * dy) / len2, 0.0, 1.0) : 0.0;
          const double ex = px - t * dx, ey = py - t * dy;
          if(ex * ex + ey * ey > r * r) continue;
          const std::size_t i = std::size_t(y) * n + x;
          const double z = p[2] + t * (q[2] - p[2]) - bias;
          if(g.tri[i] >= 0 && z > g.depth[i]) continue;
          for(int c = 0; c < 3; ++c) rgb[3 * i + c] = col[c];
        }
    }
  }
}

void draw_disc(std::vector<float>& rgb, int n, int m, double cx, double cy, double r, const Rgb8& col)
{
  for(int y = clamped_floor(cy - r - 1, 0, m); y <= clamped_floor(cy + r + 1, -1, m - 1); ++y)
    for(int x = clamped_floor(cx - r - 1, 0, n); x <= clamped_floor(cx + r + 1, -1, n - 1); ++x) {
      const double dx = x + 0.5 - cx, dy = y + 0.5 - cy;
      if(dx * dx + dy * dy > r * r) continue;
      for(int c = 0; c < 3; ++c) rgb[3 * (std::size_t(y) * n + x) + c] = col[c];
    }
}

} // namespace

Rgb8 label_colour(int l)
{
  // Tableau 10 followed by lighter variants: neighbouring labels differ clearly.
  static const Rgb8 palette[] = {{31, 119, 180},  {255, 127, 14},  {44, 160, 44},   {214, 39, 40},
                                 {148, 103, 189}, {140, 86, 75},   {227, 119, 194}, {188, 189, 34},
                                 {23, 190, 207},  {174, 199, 232}, {255, 187, 120}, {152, 223, 138},
                                 {255, 152, 150}, {197, 176, 213}, {196, 156, 148}, {219, 219, 141}};
  if(l < 0) return {190, 190, 190};
  return palette[l % int(sizeof palette / sizeof palette[0])];
}

std::vector<Rgb8> vertex_colours(const std::vector<double>& value, double max_value)
{
  if(!(max_value > 0)) max_value = largest_finite(value);
  std::vector<Rgb8> c(value.size());
  for(std::size_t i = 0; i < value.size(); ++i)
    c[i] = std::isfinite(value[i]) ? colour_of(max_value > 0 ? value[i] / max_value : 0) : Rgb8{190, 190, 190};
  return c;
}

double projected_aspect(const Surface_panel& panel, const View& view)
{
  check_panel(panel);
  if(panel.vertices.empty()) return 1;
  return Camera(panel, view, 1, 1).aspect;
}

Rgb_image render_surface(const Surface_panel& panel, const View& view, int width, int height, double max_value,
                         double isoline_step)
{
  check_panel(panel);
  const int ss = std::clamp(view.supersampling, 1, 4);
  Rgb_image out;
  out.width = std::max(0, width);
  out.height = std::max(0, height);
  out.rgb.assign(std::size_t(3) * out.width * out.height, 255);
  if(panel.vertices.empty() || out.width == 0 || out.height == 0) return out;
  const int n = out.width * ss, m = out.height * ss;

  const Camera cam(panel, view, n, m);
  std::vector<Vec3> screen(panel.vertices.size());
  for(std::size_t v = 0; v < screen.size(); ++v) screen[v] = cam.project(panel.vertices[v]);

  // Vertex normals: area-weighted sums of the face normals.
  std::vector<Vec3> face_normal(panel.triangles.size());
  std::vector<Vec3> normal(panel.vertices.size(), Vec3{0, 0, 0});
  for(std::size_t t = 0; t < panel.triangles.size(); ++t) {
    const auto& tr = panel.triangles[t];
    const Vec3 nn = cross(sub(panel.vertices[tr[1]], panel.vertices[tr[0]]),
                          sub(panel.vertices[tr[2]], panel.vertices[tr[0]]));
    face_normal[t] = normalized(nn);
    for(int v : tr) normal[v] = add(normal[v], nn);
  }
  for(Vec3& v : normal) v = normalized(v);

  Gbuffer g(n, m);
  rasterise(screen, panel.triangles, g);

  // Light from the upper left, slightly behind the viewer.
  const Vec3 light = normalized(add(add(scale(cam.forward, -1), scale(cam.up, 0.55)), scale(cam.right, -0.35)));
  const bool by_label = !panel.label.empty();
  const bool by_value = !panel.value.empty();
  const double step = isoline_step;
  const double line_half_width = 0.55 * ss; // isoline half width, supersampled pixels
  std::vector<float> rgb(std::size_t(3) * n * m, 255.f);
  std::vector<int> pixel_label(by_label ? std::size_t(n) * m : 0, -2);

  for(int y = 0; y < m; ++y)
    for(int x = 0; x < n; ++x) {
      const std::size_t i = std::size_t(y) * n + x;
      const int t = g.tri[i];
      if(t < 0) continue;
      const auto& tr = panel.triangles[t];
      const double w[3] = {1.0 - g.b1[i] - g.b2[i], g.b1[i], g.b2[i]};
      Vec3 p{0, 0, 0}, nrm{0, 0, 0};
      for(int k = 0; k < 3; ++k) {
        p = add(p, scale(panel.vertices[tr[k]], w[k]));
        nrm = add(nrm, scale(normal[tr[k]], w[k]));
      }
      const Vec3 to_viewer = cam.to_viewer(p);
      nrm = normalized(nrm);
      if(dot(face_normal[t], to_viewer) < 0) nrm = scale(nrm, -1); // the back side: light it too
      if(dot(nrm, nrm) == 0) nrm = face_normal[t];

      double base[3] = {190, 190, 190};
      double line = 0; // isoline coverage
      if(by_label) {
        const int k = w[0] >= w[1] && w[0] >= w[2] ? 0 : (w[1] >= w[2] ? 1 : 2);
        const int l = panel.label[tr[k]];
        pixel_label[i] = l;
        const Rgb8 c = label_colour(l);
        for(int k2 = 0; k2 < 3; ++k2) base[k2] = c[k2];
      }
      if(by_value) {
        const double v0 = panel.value[tr[0]], v1 = panel.value[tr[1]], v2 = panel.value[tr[2]];
        if(std::isfinite(v0) && std::isfinite(v1) && std::isfinite(v2)) {
          const double v = w[0] * v0 + w[1] * v1 + w[2] * v2;
          if(!by_label) {
            const Rgb8 c = colour_of(max_value > 0 ? v / max_value : 0);
            for(int k = 0; k < 3; ++k) base[k] = c[k];
          }
          if(step > 0) {
            // Screen-space gradient of v / step over the triangle (constant: affine interpolation).
            const Vec3 &a = screen[tr[0]], &b = screen[tr[1]], &c = screen[tr[2]];
            const double area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
            const double gx = ((v1 - v0) * (c[1] - a[1]) - (v2 - v0) * (b[1] - a[1])) / area / step;
            const double gy = ((v2 - v0) * (b[0] - a[0]) - (v1 - v0) * (c[0] - a[0])) / area / step;
            const double grad = std::sqrt(gx * gx + gy * gy);
            const double level = v / step;
            const double nearest = std::round(level);
            if(grad > 0 && nearest > 0) {
              const double dist = std::abs(level - nearest) / grad; // in pixels
              line = std::clamp(line_half_width + 0.5 - dist, 0.0, 1.0);
              // Where isolines crowd closer than ~3 output pixels (grazing view) they would
              // merge into a dark band: fade them out.
              const double spacing = 1 / (grad * ss);
              line *= std::clamp((spacing - 1.5) / 2.5, 0.0, 1.0);
            }
          }
        }
      }
      const double diffuse = std::max(0.0, dot(nrm, light));
      const Vec3 h = normalized(add(light, to_viewer));
      double spec = std::max(0.0, dot(nrm, h)); // 0.15 spec^48, by squaring (pow is slow here)
      spec = spec * spec * spec;
      spec *= spec, spec *= spec, spec *= spec, spec *= spec;
      spec *= 0.15;
      const double shade = 0.36 + 0.64 * diffuse;
      for(int k = 0; k < 3; ++k) {
        const double c = base[k] * (1 - 0.82 * line);
        rgb[3 * i + k] = float(std::min(255.0, c * shade + 255 * spec * (1 - line)));
      }
    }

  // Label boundaries and the silhouette, from the pixel buffers.
  const double depth_jump = 0.04 * cam.radius;
  std::vector<float> darken(std::size_t(n) * m, 1.f);
  for(int y = 0; y < m; ++y)
    for(int x = 0; x < n; ++x) {
      const std::size_t i = std::size_t(y) * n + x;
      if(g.tri[i] < 0) continue;
      for(const std::size_t j : {x + 1 < n ? i + 1 : i, y + 1 < m ? i + n : i, x > 0 ? i - 1 : i, y > 0 ? i - n : i}) {
        if(j == i) continue;
        if(g.tri[j] < 0 || g.depth[j] - g.depth[i] > depth_jump) darken[i] = std::min(darken[i], 0.35f);
        else if(by_label && pixel_label[j] != pixel_label[i] && g.depth[j] - g.depth[i] > -depth_jump)
          darken[i] = std::min(darken[i], 0.15f);
      }
    }
  for(std::size_t i = 0; i < darken.size(); ++i)
    if(darken[i] < 1)
      for(int k = 0; k < 3; ++k) rgb[3 * i + k] *= darken[i];

  // Paths and marks, slightly in front of the surface so that they are not lost in it.
  const double bias = 0.01 * cam.radius;
  for(std::size_t k = 0; k < panel.paths.size(); ++k) {
    std::vector<Vec3> pts;
    for(const Vec3& p : panel.paths[k]) pts.push_back(cam.project(p));
    const Rgb8 col = k < panel.path_colours.size()
                         ? panel.path_colours[k]
                         : default_path_colours[k % (sizeof default_path_colours / sizeof default_path_colours[0])];
    draw_path(rgb, g, pts, col, 0.5 * view.path_width * ss, 0.8 * ss, bias);
  }
  for(const Vec3& mark : panel.marks) {
    const Vec3 q = cam.project(mark);
    if(!finite_point(q) || !(q[0] >= 0 && q[1] >= 0 && q[0] < n && q[1] < m && q[2] > 0)) continue;
    const int x = int(q[0]), y = int(q[1]);
    // Hidden behind the surface: not drawn. The mark is on the surface, so look for any pixel
    // near its centre where it is not behind.
    bool visible = false;
    for(int dy = -ss; dy <= ss && !visible; ++dy)
      for(int dx = -ss; dx <= ss && !visible; ++dx) {
        const int xx = std::clamp(x + dx, 0, n - 1), yy = std::clamp(y + dy, 0, m - 1);
        const std::size_t i = std::size_t(yy) * n + xx;
        visible = g.tri[i] < 0 || q[2] - 2 * bias <= g.depth[i];
      }
    if(!visible) continue;
    const double r = view.mark_radius * ss;
    draw_disc(rgb, n, m, q[0], q[1], r, Rgb8{0, 0, 0});
    draw_disc(rgb, n, m, q[0], q[1], r - 1.5 * ss, Rgb8{255, 255, 255});
  }

  // Box-filter down to the output size.
  const double norm = 1.0 / (ss * ss);
  for(int y = 0; y < out.height; ++y)
    for(int x = 0; x < out.width; ++x)
      for(int k = 0; k < 3; ++k) {
        double s = 0;
        for(int dy = 0; dy < ss; ++dy)
          for(int dx = 0; dx < ss; ++dx) s += rgb[3 * ((std::size_t(y) * ss + dy) * n + std::size_t(x) * ss + dx) + k];
        out.rgb[3 * (std::size_t(y) * out.width + x) + k] =
          (unsigned char)std::lround(std::clamp(s * norm, 0.0, 255.0));
      }
  return out;
}

#ifdef AG_HAVE_CIMG

Picture_info write_surface_png(const std::vector<Surface_panel>& panels, const std::string& path, const View& view)
{
  cimg_library::cimg::exception_mode(0);
  for(const Surface_panel& p : panels) check_panel(p);
  if(panels.empty()) throw std::invalid_argument("surface picture: no panel to draw in '" + path + "'");
  const int size = std::max(16, view.panel_size);
  bool any_title = false;
  for(const Surface_panel& p : panels) any_title = any_title || !p.title.empty();
  const int font = std::clamp(size / 32, 13, 24);
  // The panels' height follows the shape of the surfaces on screen (a torus seen from the side
  // is wide and low), within [0.4, 1.25] of the width.
  double aspect = 0.4;
  for(const Surface_panel& p : panels) aspect = std::max(aspect, projected_aspect(p, view));
  const int ph = int(std::lround(size * std::min(aspect, 1.25)));
  const int top = any_title ? font + 12 : 4, legend = 2 * font + 26;
  const int width = size * int(panels.size());
  cimg_library::CImg<unsigned char> img(width, top + ph + legend, 1, 3, 255);
  const unsigned char black[3] = {0, 0, 0};

  double shared_max = view.max_value;
  if(view.shared_scale && !(shared_max > 0))
    for(const Surface_panel& p : panels) shared_max = std::max(shared_max, largest_finite(p.value));

  Picture_info first;
  for(std::size_t k = 0; k < panels.size(); ++k) {
    const Surface_panel& p = panels[k];
    Picture_info info;
    info.max_value = view.shared_scale || view.max_value > 0 ? shared_max : largest_finite(p.value);
    info.isoline_step = view.isoline_step > 0   ? view.isoline_step
                        : view.isoline_step < 0 ? 0
                                                : nice_step(info.max_value, std::max(1, view.isoline_count));
    if(k == 0) first = info;
    const Rgb_image r = render_surface(p, view, size, ph, info.max_value, info.isoline_step);
    const int x0 = int(k) * size;
    for(int y = 0; y < ph; ++y)
      for(int x = 0; x < size; ++x)
        for(int c = 0; c < 3; ++c) img(x0 + x, top + y, 0, c) = r.rgb[3 * (std::size_t(y) * size + x) + c];
    if(!p.title.empty()) {
      // Centred caption (CImg's variable-width font is about 0.55 font heights per character).
      const int tw = int(0.55 * font * p.title.size());
      img.draw_text(x0 + std::max(4, (size - tw) / 2), 6, "%s", black, 0, 1.0f, font, p.title.c_str());
    }
    if(p.value.empty() || !p.label.empty()) continue; // no colour scale to show
    const int bx0 = x0 + size / 10, bx1 = x0 + size - size / 10, by = top + ph + 4, bh = std::max(10, font - 2);
    for(int x = bx0; x < bx1; ++x) {
      const Rgb8 c = colour_of(double(x - bx0) / std::max(1, bx1 - bx0 - 1));
      const double level = info.isoline_step > 0 ? info.isoline_step / info.max_value * (bx1 - bx0) : 0;
      // Isoline ticks on the bar, like the lines on the surface.
      const bool tick = level >= 3 && std::fmod(double(x - bx0) + 0.5, level) < 1.0 && x > bx0;
      for(int y = by; y < by + bh; ++y)
        for(int c2 = 0; c2 < 3; ++c2) img(x, y, 0, c2) = tick ? (unsigned char)(c[c2] * 0.2) : c[c2];
    }
    img.draw_rectangle(bx0, by, bx1 - 1, by + bh - 1, black, 1.0f, ~0U);
    const std::string lo = "0", hi = format_number(info.max_value),
                      mid = info.isoline_step > 0 ? "isolines every " + format_number(info.isoline_step) : "";
    const int ty = by + bh + 4, cw = int(0.55 * font);
    img.draw_text(bx0, ty, "%s", black, 0, 1.0f, font, lo.c_str());
    img.draw_text(std::max(bx0, bx1 - cw * int(hi.size())), ty, "%s", black, 0, 1.0f, font, hi.c_str());
    if(!mid.empty())
      img.draw_text(x0 + std::max(0, (size - cw * int(mid.size())) / 2), ty, "%s", black, 0, 1.0f, font,
                    mid.c_str());
  }
  try {
    img.save_png(path.c_str());
  } catch(const cimg_library::CImgException&) {
    throw std::runtime_error("cannot write '" + path + "'");
  }
  return first;
}

#else

Picture_info write_surface_png(const std::vector<Surface_panel>&, const std::string& path, const View&)
{
  throw std::runtime_error("cannot write '" + path + "': this build has no PNG support (CImg or libpng missing)");
}

#endif

} // namespace ag_cli
