// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// `match`: the clusters of shape A against those of one or more shapes B (paper section 5.2),
// from the signatures that `segment` wrote to their summary.json; the optimal assignment, its
// scores, and a scatter of (lambda_1, lambda_2) of every cluster like the paper's Fig. 7.

#include "commands/cli_error.h"
#include "commands/commands.h"
#include "commands/segment_command.h"
#include "commands/common_options.h"
#include "commands/match_summary.h"
#include "output/output.h"
#include "commands/parse_arguments.h"
#include "render/surface_picture.h"

#include <CGAL/Anisotropic_geodesic/Signature/match_shape_clusters.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh/IO/PLY.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <filesystem>
#include <map>
#include <iostream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "render/cimg.h"

namespace ag_cli {

namespace AG = CGAL::Anisotropic_geodesic;

namespace {

typedef AG::Shape_cluster_signature<double> Signature;

// The summaries are read through checked access (commands/match_summary.cpp).
typedef Match_shape Shape;

Shape read_shape(const std::string& option, const std::string& given, int level)
{
  return read_match_shape(option, given, level);
}

po::options_description match_options()
{
  po::options_description d("Matching");
  d.add_options()
    ("help,h", "print this help and exit")
    ("a", po::value<std::string>(), "the first shape: an output folder of `segment` (or its summary.json)")
    ("b", po::value<std::vector<std::string>>(), "a shape to match against the first; repeatable")
    ("level", po::value<std::string>(), "the segmentation level to compare (default: each shape's finest)")
    ("max-distance", po::value<std::string>(), "partial matching: keep only the pairs whose signature distance is "
                                               "below D, in (0, 1] (default 0.15, measured in the manual; 1 pairs every cluster it can)")
    ("title", po::value<std::string>(), "caption of the scatter picture")
    ("out", po::value<std::string>(), "output directory");
  return d;
}

#ifdef AG_HAVE_CIMG
// (lambda_1, lambda_2) of every cluster of every shape, one colour per shape, lines between the
// pairs of the matching of A with each B; log-log axes, as eigenvalues span decades.
void write_scatter_png(const std::vector<Shape>& shapes, const std::vector<AG::Shape_cluster_matching<double>>& matchings,
                       const std::string& title, const std::string& path)
{
  using cimg_library::CImg;
  cimg_library::cimg::exception_mode(0);
  const int W = 720, H = 600, left = 80, right = 190, top = 40, bottom = 60;
  double lo1 = std::numeric_limits<double>::infinity(), hi1 = 0, lo2 = lo1, hi2 = 0;
  auto floor_of = [](double v) { return std::max(v, 1e-12); };
  for(const Shape& s : shapes)
    for(const Signature& c : s.clusters) {
      lo1 = std::min(lo1, floor_of(c.eigenvalues[0]));
      hi1 = std::max(hi1, floor_of(c.eigenvalues[0]));
      lo2 = std::min(lo2, floor_of(c.eigenvalues[1]));
      hi2 = std::max(hi2, floor_of(c.eigenvalues[1]));
    }
  const double a1 = std::floor(std::log10(lo1)), b1 = std::max(a1 + 1, std::ceil(std::log10(hi1)));
  const double a2 = std::floor(std::log10(lo2)), b2 = std::max(a2 + 1, std::ceil(std::log10(hi2)));
  auto px = [&](double l1) { return left + (std::log10(floor_of(l1)) - a1) / (b1 - a1) * (W - left - right); };
  auto py = [&](double l2) { return H - bottom - (std::log10(floor_of(l2)) - a2) / (b2 - a2) * (H - top - bottom); };
  CImg<unsigned char> img(W, H, 1, 3, 255);
  const unsigned char black[3] = {0, 0, 0}, grey[3] = {210, 210, 210};
  for(double e = a1; e <= b1 + 1e-9; e += 1) {
    const int x = int(std::lround(px(std::pow(10.0, e))));
    img.draw_line(x, top, x, H - bottom, grey);
    char buf[32];
    std::snprintf(buf, sizeof buf, "1e%d", int(e));
    img.draw_text(x - 14, H - bottom + 6, buf, black, 0, 1, 16);
  }
  for(double e = a2; e <= b2 + 1e-9; e += 1) {
    const int y = int(std::lround(py(std::pow(10.0, e))));
    img.draw_line(left, y, W - right, y, grey);
    char buf[32];
    std::snprintf(buf, sizeof buf, "1e%d", int(e));
    img.draw_text(left - 44, y - 8, buf, black, 0, 1, 16);
  }
  img.draw_rectangle(left, top, W - right, H - bottom, black, 1.f, ~0U);
  img.draw_text((W - right + left) / 2 - 40, H - 26, "lambda_1 (log)", black, 0, 1, 18);
  img.draw_text(6, top - 30, "lambda_2 (log)", black, 0, 1, 18);
  if(!title.empty()) img.draw_text(left + 120, 8, title.c_str(), black, 0, 1, 20);
  auto colour = [](std::size_t i) {
    const Rgb8 c = label_colour(int(i) + 1);
    return std::array<unsigned char, 3>{{c[0], c[1], c[2]}};
  };
  for(std::size_t b = 0; b < matchings.size(); ++b)
    for(const auto& pr : matchings[b].pairs) {
      const Signature& ca = shapes[0].clusters[std::size_t(pr.first)];
      const Signature& cb = shapes[b + 1].clusters[std::size_t(pr.second)];
      img.draw_line(int(px(ca.eigenvalues[0])), int(py(ca.eigenvalues[1])), int(px(cb.eigenvalues[0])),
                    int(py(cb.eigenvalues[1])), grey);
    }
  // The shapes B as filled dots, then A as thick rings on top, so that a perfect match shows both.
  auto mark = [&](std::size_t i, int x, int y) {
    const auto c = colour(i);
    if(i == 0) {
      for(int r = 7; r <= 9; ++r) img.draw_circle(x, y, r, c.data(), 1.f, ~0U);
      img.draw_circle(x, y, 10, black, 1.f, ~0U);
    } else {
      img.draw_circle(x, y, 5, black);
      img.draw_circle(x, y, 4, c.data());
    }
  };
  for(std::size_t k = shapes.size(); k-- > 0;) {
    for(const Signature& s : shapes[k].clusters)
      mark(k, int(std::lround(px(s.eigenvalues[0]))), int(std::lround(py(s.eigenvalues[1]))));
  }
  for(std::size_t i = 0; i < shapes.size(); ++i) {
    const int ly = top + 10 + int(i) * 24;
    mark(i, W - right + 16, ly + 8);
    std::string name = (i == 0 ? "A: " : "B: ") + shapes[i].name;
    if(name.size() > 22) name = name.substr(0, 21) + "~";
    img.draw_text(W - right + 28, ly, name.c_str(), black, 0, 1, 16);
  }
  try {
    img.save_png(path.c_str());
  } catch(const cimg_library::CImgException&) {
    throw std::runtime_error("cannot write '" + path + "'");
  }
}
#endif

// The shape's segments.ply (written by `segment`: the finest level's label per vertex) as a panel
// whose labels are recoloured by `colour_of_label` (-1: grey). False if the file is missing or
// has no labels.
bool read_label_panel(const Shape& s, const std::map<int, int>& colour_of_label, Surface_panel& panel)
{
  typedef CGAL::Simple_cartesian<double>::Point_3 Point;
  typedef CGAL::Surface_mesh<Point> Mesh;
  const std::string dir = std::ifstream(join_path(s.source, "summary.json")).good()
                              ? s.source
                              : std::filesystem::path(s.source).parent_path().string();
  std::ifstream in(join_path(dir, "segments.ply"), std::ios::binary);
  Mesh mesh;
  if(!in || !CGAL::IO::read_PLY(in, mesh)) return false;
  auto labels = mesh.property_map<Mesh::Vertex_index, int>("v:label");
  if(!labels.second) return false;
  std::map<Mesh::Vertex_index, int> index;
  for(auto v : mesh.vertices()) {
    index[v] = int(panel.vertices.size());
    const Point& p = mesh.point(v);
    panel.vertices.push_back(Vec3{p.x(), p.y(), p.z()});
    const auto it = colour_of_label.find(labels.first[v]);
    panel.label.push_back(it == colour_of_label.end() ? -1 : it->second);
  }
  for(auto f : mesh.faces()) {
    std::array<int, 3> t{};
    int k = 0;
    for(auto v : vertices_around_face(mesh.halfedge(f), mesh))
      if(k < 3) t[std::size_t(k++)] = index[v];
    if(k == 3) panel.triangles.push_back(t);
  }
  return !panel.triangles.empty();
}

// A and B side by side, each matched pair of clusters in one colour on both, the unmatched grey
// (paper Fig. 9). False (no picture) unless both shapes were compared at their finest level,
// whose labels segments.ply holds.
bool write_matched_png(const Shape& a, const Shape& b, const AG::Shape_cluster_matching<double>& m,
                       const std::string& path)
{
  if(a.level != a.finest_level || b.level != b.finest_level || !pictures_available()) return false;
  std::map<int, int> ca, cb;
  int colour = 0;
  for(const auto& pr : m.pairs) {
    ca[a.clusters[std::size_t(pr.first)].label] = colour;
    cb[b.clusters[std::size_t(pr.second)].label] = colour++;
  }
  std::vector<Surface_panel> panels(2);
  if(!read_label_panel(a, ca, panels[0]) || !read_label_panel(b, cb, panels[1])) return false;
  panels[0].title = "A: " + a.name + ", " + std::to_string(m.unmatched_first.size()) + " unmatched (grey)";
  panels[1].title = "B: " + b.name + ", " + std::to_string(m.unmatched_second.size()) + " unmatched (grey)";
  View view;
  view.panel_size = 480;
  write_surface_png(panels, path, view);
  return true;
}

} // namespace

Json match_shapes(const std::string& a, const std::vector<std::string>& bs, int level, const std::string& title,
                  const Output_target& out, double max_distance)
{
  const std::string& dir = out.directory;
  std::vector<Shape> shapes{read_shape("a", a, level)};
  for(const std::string& b : bs) shapes.push_back(read_shape("b", b, level));
  prepare_output_directory(dir);

  std::vector<AG::Shape_cluster_matching<double>> matchings;
  Json matches = Json::array();
  Json files = {"summary.json"};
  for(std::size_t i = 1; i < shapes.size(); ++i) {
    matchings.push_back(AG::match_shape_clusters(shapes[0].clusters, shapes[i].clusters,
                                                 CGAL::Anisotropic_geodesic::parameters::maximum_distance(max_distance)));
    const auto& m = matchings.back();
    Json pairs = Json::array();
    for(const auto& pr : m.pairs)
      pairs.push_back({{"a", shapes[0].clusters[std::size_t(pr.first)].label},
                       {"b", shapes[i].clusters[std::size_t(pr.second)].label},
                       {"distance", pr.distance},
                       {"similarity", pr.similarity}});
    Json ua = Json::array(), ub = Json::array();
    for(int k : m.unmatched_first) ua.push_back(shapes[0].clusters[std::size_t(k)].label);
    for(int k : m.unmatched_second) ub.push_back(shapes[i].clusters[std::size_t(k)].label);
    const std::string picture = "matched_" + std::to_string(i) + ".png";
    const bool drawn = write_matched_png(shapes[0], shapes[i], m, join_path(dir, picture));
    if(drawn) files.push_back(picture);
    matches.push_back({{"b", shapes[i].source},
                       {"picture", drawn ? Json(picture) : Json()},
                       {"b_name", shapes[i].name},
                       {"b_level", shapes[i].level},
                       {"pairs", pairs},
                       {"unmatched_a", ua},
                       {"unmatched_b", ub},
                       {"total_distance", m.total_distance},
                       {"similarity", m.similarity}});
  }
  Json j;
  j["program"] = {{"name", "anisotropic_geodesic"}, {"subcommand", "match"}};
  j["command"] = out.command_line;
  j["a"] = {{"source", shapes[0].source}, {"name", shapes[0].name}, {"level", shapes[0].level},
            {"clusters", shapes[0].clusters.size()}};
  j["distance"] = "|lambda_a - lambda_b| / (|lambda_a| + |lambda_b|) of the sorted signature eigenvalues";
  j["max_distance"] = max_distance;
  j["matches"] = matches;
  // The same in words: which parts have a counterpart, which have none.
  std::ostringstream text;
  text << "A: " << shapes[0].name << " (level " << shapes[0].level << ", " << shapes[0].clusters.size()
       << " clusters); pairs kept below the signature distance " << max_distance << "\n";
  for(const auto& m : matches) {
    text << "\nB: " << m["b_name"].get<std::string>() << " (level " << m["b_level"].get<int>() << "): "
         << m["pairs"].size() << " matched pairs, similarity " << m["similarity"].get<double>() << "\n";
    for(const auto& pr : m["pairs"])
      text << "  A cluster " << pr["a"].get<int>() << " <-> B cluster " << pr["b"].get<int>() << "  distance "
           << pr["distance"].get<double>() << "\n";
    auto list = [](const Json& l) {
      std::string r;
      for(const auto& x : l) r += (r.empty() ? "" : ", ") + std::to_string(x.get<int>());
      return r.empty() ? std::string("none") : r;
    };
    text << "  unmatched in A: " << list(m["unmatched_a"]) << "\n  unmatched in B: " << list(m["unmatched_b"]) << "\n";
  }
  write_text(join_path(dir, "matches.txt"), text.str());
  files.push_back("matches.txt");
#ifdef AG_HAVE_CIMG
  write_scatter_png(shapes, matchings, title, join_path(dir, "scatter.png"));
  files.push_back("scatter.png");
  j["picture"] = {{"file", "scatter.png"}};
#endif
  j["files"] = files;
  write_json(join_path(dir, "summary.json"), j);
  return j;
}

int run_match(const Invocation& in)
{
  const po::variables_map vm = parse_options(in.args, match_options());
  if(vm.count("help")) {
    std::cout << "usage: anisotropic_geodesic match --a DIR_A --b DIR_B [--b DIR_C ...] [--level L] --out DIR\n\n"
                 "Matches the clusters of shape A with those of every shape B by their signatures (paper\n"
                 "section 5.2): the optimal assignment minimising the sum of the relative distances of the\n"
                 "eigenvalue vectors, with a similarity 1 - distance per pair and its mean per shape. Only pairs\n"
                 "below --max-distance are kept (partial matching): the other clusters of both shapes are\n"
                 "reported unmatched. The shapes are output folders of `segment`. Writes DIR/summary.json\n"
                 "(matches, unmatched clusters), DIR/matches.txt (the same in words), DIR/matched_K.png (A and\n"
                 "the K-th B with each matched pair in one colour, unmatched grey) and DIR/scatter.png\n"
                 "((lambda_1, lambda_2) of every cluster, one colour per shape).\n\n"
              << match_options() << "\nexample:\n"
              << "  anisotropic_geodesic segment --surface torus:2,1 --out seg_a\n"
                 "  anisotropic_geodesic segment --surface torus:4,2 --out seg_b\n"
                 "  anisotropic_geodesic match --a seg_a --b seg_b --out match_ab\n";
    return 0;
  }
  const int level = vm.count("level") ? parse_count("level", vm["level"].as<std::string>()) : -1;
  double max_distance = default_match_max_distance;
  if(vm.count("max-distance")) {
    const std::string t = vm["max-distance"].as<std::string>();
    max_distance = parse_number("max-distance", t);
    if(!(max_distance > 0 && max_distance <= 1))
      throw Usage_error(bad_argument("max-distance", t, "the signature distance is relative: give D in (0, 1]"));
  }
  const std::string a = required_option(vm, "a", "give the first shape, an output folder of `segment`");
  const std::vector<std::string> bs = repeated_option(vm, "b");
  if(bs.empty()) throw Usage_error("missing --b: give at least one shape to match against --a");
  Output_target out;
  out.directory = required_option(vm, "out", "give the output directory, for instance --out result");
  out.command_line = in.command_line;
  const Json j = match_shapes(a, bs, level, vm.count("title") ? vm["title"].as<std::string>() : "cluster signatures", out,
                              max_distance);
  for(const auto& m : j["matches"])
    std::cout << "match: " << j["a"]["name"].get<std::string>() << " vs " << m["b_name"].get<std::string>() << ": "
              << m["pairs"].size() << " pairs below " << max_distance << ", similarity " << m["similarity"].get<double>()
              << ", unmatched " << m["unmatched_a"].size() << " in A and " << m["unmatched_b"].size() << " in B\n";
  for(const auto& f : j["files"]) std::cout << "wrote " << join_path(out.directory, f.get<std::string>()) << "\n";
  return 0;
}

} // namespace ag_cli
