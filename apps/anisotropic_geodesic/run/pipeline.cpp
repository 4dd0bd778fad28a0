// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#include "run/pipeline.h"

#include <CGAL/Simple_cartesian.h>

#include <CGAL/Anisotropic_geodesic/IO/write_ply.h>
#include <CGAL/Anisotropic_geodesic/IO/write_vtk_polyline.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>

namespace ag_cli {

namespace AG = CGAL::Anisotropic_geodesic;

namespace {

typedef CGAL::Simple_cartesian<double>::Point_3 Point_3;

} // namespace

Json path_json(Json start, const Traced_path& p, bool with_points)
{
  Json j = std::move(start);
  j["reached"] = p.reached;
  if(!p.reached) j["reason"] = p.reason;
  j["source"] = p.source;
  j["g_target"] = p.g_target;
  j["ag_length"] = p.ag_length;
  j["length_3d"] = p.length_3d;
  j["steps"] = p.steps;
  if(p.discrete_steps) j["discrete_steps"] = *p.discrete_steps;
  if(with_points) {
    Json points = Json::array();
    for(const Vec3& q : p.points) points.push_back(vec3_json(q));
    j["points"] = points;
    if(!p.points_uv.empty()) {
      Json uv = Json::array();
      for(const auto& q : p.points_uv) uv.push_back({q[0], q[1]});
      j["points_uv"] = uv;
    }
  }
  return j;
}

double polyline_hausdorff_distance(const std::vector<Vec3>& a, const std::vector<Vec3>& b)
{
  if(a.empty() || b.empty()) return std::numeric_limits<double>::infinity();
  auto to_polyline = [](const Vec3& q, const std::vector<Vec3>& l) {
    double best = std::numeric_limits<double>::infinity();
    for(std::size_t k = 0; k < l.size(); ++k) {
      const std::size_t e = k + 1 < l.size() ? k + 1 : k;
      double d[3], t = 0, dd = 0;
      for(int c = 0; c < 3; ++c) {
        d[c] = l[e][c] - l[k][c];
        dd += d[c] * d[c];
        t += (q[c] - l[k][c]) * d[c];
      }
      t = dd > 0 ? std::min(1.0, std::max(0.0, t / dd)) : 0.0;
      double r = 0;
      for(int c = 0; c < 3; ++c) r += (q[c] - l[k][c] - t * d[c]) * (q[c] - l[k][c] - t * d[c]);
      best = std::min(best, r);
    }
    return std::sqrt(best);
  };
  double h = 0;
  for(const Vec3& q : a) h = std::max(h, to_polyline(q, b));
  for(const Vec3& q : b) h = std::max(h, to_polyline(q, a));
  return h;
}

void write_paths(const std::vector<Traced_path>& paths, const std::string& directory, Json& files)
{
  if(paths.empty()) return;
  std::vector<std::vector<Point_3>> lines;
  for(const Traced_path& p : paths) {
    std::vector<Point_3> line;
    for(const Vec3& q : p.points) line.emplace_back(q[0], q[1], q[2]);
    lines.push_back(std::move(line));
  }
  AG::IO::write_vtk_polylines(join_path(directory, "path.vtp"), lines);
  files.push_back("path.vtp");
}

void write_panel_ply(const std::string& path, const Surface_panel& panel, const std::string& comments)
{
  std::vector<Point_3> points;
  for(const Vec3& q : panel.vertices) points.emplace_back(q[0], q[1], q[2]);
  AG::IO::Ply_distance_options po;
  for(const Rgb8& c : vertex_colours(panel.value)) po.colours.push_back(CGAL::IO::Color(c[0], c[1], c[2]));
  po.comments = comments;
  AG::IO::write_distance_PLY(path, points, panel.triangles, panel.value, po);
}

void add_surface_pictures(Json& summary, const Json& pictures)
{
  summary["pictures"] = pictures;
  if(pictures.contains("surface") || pictures.contains("comparison"))
    summary["picture"] = {{"file", pictures.contains("comparison") ? "compare.png" : "distance.png"}};
}

void print_summary(const Json& s, const std::string& directory, const std::string& headline)
{
  std::cout << headline << "\n";
  for(const auto& q : s["probes"])
    std::cout << "probe " << q["at"].dump() << (q.contains("point") ? " at " + q["point"].dump() : "")
              << ": distance " << q["distance"].dump() << (q.contains("exact") ? ", exact " + q["exact"].dump() : "")
              << "\n";
  if(s.contains("paths"))
    for(const auto& q : s["paths"])
      std::cout << "path from " << q["at"].dump() << ": " << (q["reached"].get<bool>() ? "reached seed " : "NOT reached ")
                << q["source"] << ", AG length " << q["ag_length"] << " (distance " << q["g_target"] << "), 3D length "
                << q["length_3d"] << ", " << q["points"].size() << " points\n";
  for(const auto& f : s["files"]) std::cout << "wrote " << join_path(directory, f.get<std::string>()) << "\n";
}

} // namespace ag_cli
