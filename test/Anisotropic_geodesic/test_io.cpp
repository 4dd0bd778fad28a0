// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers
//
// Tests of the surface and path writers: PLY with per-vertex distance, colour and label
// (read back with CGAL's own PLY reader, and the ASCII header parsed by hand), and VTK XML
// poly data polylines (parsed with Boost.PropertyTree's XML parser: well-formed, point and cell
// counts, coordinates, connectivity, and the arc length against its closed form).

#include <CGAL/Anisotropic_geodesic/IO/write_ply.h>
#include <CGAL/Anisotropic_geodesic/IO/write_vtk_polyline.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include "test_support.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace {

namespace AGIO = CGAL::Anisotropic_geodesic::IO;

const double pi = 3.14159265358979323846;
const double nan_value = std::numeric_limits<double>::quiet_NaN();

template <class K>
class IoTest : public ::testing::Test
{
};
typedef ::testing::Types<CGAL::Simple_cartesian<double>, CGAL::Exact_predicates_inexact_constructions_kernel>
  Kernels;
TYPED_TEST_SUITE(IoTest, Kernels);

// A closed torus (R = 1, r = 0.4) on an nu x nv periodic grid, two triangles per cell.
template <class Point>
void torus_mesh(int nu, int nv, std::vector<Point>& points, std::vector<std::array<int, 3>>& triangles)
{
  for(int j = 0; j < nv; ++j)
    for(int i = 0; i < nu; ++i) {
      const double u = 2 * pi * i / nu, v = 2 * pi * j / nv;
      points.push_back(Point((1 + 0.4 * std::cos(v)) * std::cos(u), (1 + 0.4 * std::cos(v)) * std::sin(u),
                             0.4 * std::sin(v)));
    }
  for(int j = 0; j < nv; ++j)
    for(int i = 0; i < nu; ++i) {
      const int a = i + nu * j, b = (i + 1) % nu + nu * j, c = (i + 1) % nu + nu * ((j + 1) % nv),
                d = i + nu * ((j + 1) % nv);
      triangles.push_back({a, b, c});
      triangles.push_back({a, c, d});
    }
}

std::filesystem::path temp_file(const std::string& name)
{
  return std::filesystem::temp_directory_path() / ("ag_test_io_" + std::to_string(::getpid()) + "_" + name);
}

// The header lines of a PLY file (up to end_header).
std::vector<std::string> ply_header(const std::string& text)
{
  std::vector<std::string> lines;
  std::istringstream is(text);
  std::string line;
  while(std::getline(is, line)) {
    lines.push_back(line);
    if(line == "end_header") break;
  }
  return lines;
}

struct Surface_data
{
  std::vector<double> distance;
  std::vector<CGAL::IO::Color> colours;
  std::vector<int> labels;
};

// Distances from vertex 0 in 3D (finite, with a few NaN "unreached" vertices), a colour and a
// label per vertex that differ from vertex to vertex.
template <class Point>
Surface_data surface_data(const std::vector<Point>& points)
{
  Surface_data d;
  for(std::size_t i = 0; i < points.size(); ++i) {
    d.distance.push_back(i % 17 == 5 ? nan_value : std::sqrt(CGAL::to_double(CGAL::squared_distance(points[i], points[0]))));
    d.colours.push_back(CGAL::IO::Color((unsigned char)(i % 256), (unsigned char)(3 * i % 256), (unsigned char)(255 - i % 256)));
    d.labels.push_back(int(i % 7) - 1);
  }
  return d;
}

} // namespace

// Binary PLY read back by CGAL::IO::read_PLY: the same counts, points, and float distances
// (exactly: the file stores the float that the writer rounded to), NaN kept, colours, labels.
TYPED_TEST(IoTest, PlyBinaryRoundTripThroughCgalReader)
{
  typedef typename TypeParam::Point_3 Point;
  std::vector<Point> points;
  std::vector<std::array<int, 3>> triangles;
  torus_mesh(24, 12, points, triangles);
  const Surface_data d = surface_data(points);
  AGIO::Ply_distance_options options;
  options.colours = d.colours;
  options.labels = d.labels;
  const auto file = temp_file("binary.ply");
  AGIO::write_distance_PLY(file.string(), points, triangles, d.distance, options);

  CGAL::Surface_mesh<Point> sm;
  std::ifstream is(file, std::ios::binary);
  ASSERT_TRUE(CGAL::IO::read_PLY(is, sm));
  ASSERT_EQ(sm.number_of_vertices(), points.size());
  ASSERT_EQ(sm.number_of_faces(), triangles.size());
  typedef typename CGAL::Surface_mesh<Point>::Vertex_index V;
  auto dist = sm.template property_map<V, float>("v:distance");
  auto col = sm.template property_map<V, CGAL::IO::Color>("v:color");
  auto lab = sm.template property_map<V, int>("v:label");
  ASSERT_TRUE(dist.second);
  ASSERT_TRUE(col.second);
  ASSERT_TRUE(lab.second);
  std::size_t nan_count = 0;
  for(V v : sm.vertices()) {
    const std::size_t i = std::size_t(v);
    EXPECT_EQ(sm.point(v), points[i]); // doubles written in binary: exact
    const float expected = float(d.distance[i]);
    if(std::isnan(d.distance[i])) {
      EXPECT_TRUE(std::isnan(get(dist.first, v))) << i;
      ++nan_count;
    } else {
      EXPECT_EQ(get(dist.first, v), expected) << i;
    }
    EXPECT_EQ(get(col.first, v), d.colours[i]) << i;
    EXPECT_EQ(get(lab.first, v), d.labels[i]) << i;
  }
  EXPECT_EQ(nan_count, (points.size() + 11) / 17); // i = 5, 22, 39, ... : ceil((n - 5) / 17)
  // The faces are the written triangles, in order.
  std::size_t t = 0;
  for(auto f : sm.faces()) {
    std::vector<int> idx;
    for(V v : CGAL::vertices_around_face(sm.halfedge(f), sm)) idx.push_back(int(std::size_t(v)));
    ASSERT_EQ(idx.size(), 3u);
    // Same cyclic order, maybe starting elsewhere.
    const auto& tri = triangles[t];
    const int k = idx[0] == tri[0] ? 0 : idx[1] == tri[0] ? 1 : 2;
    EXPECT_EQ(idx[k], tri[0]);
    EXPECT_EQ(idx[(k + 1) % 3], tri[1]);
    EXPECT_EQ(idx[(k + 2) % 3], tri[2]);
    ++t;
  }
  std::filesystem::remove(file);
}

// ASCII PLY: the header lists the documented properties, and the values read back (parsed by
// hand, independently of CGAL's reader) equal the float distances, -1 where unreached.
TYPED_TEST(IoTest, PlyAsciiHeaderAndValues)
{
  typedef typename TypeParam::Point_3 Point;
  std::vector<Point> points;
  std::vector<std::array<int, 3>> triangles;
  torus_mesh(10, 6, points, triangles);
  const Surface_data d = surface_data(points);
  AGIO::Ply_distance_options options;
  options.binary = false;
  options.unreached = -1;
  options.colours = d.colours;
  options.comments = "torus 10 x 6\nsecond line";
  std::ostringstream os;
  ASSERT_TRUE(AGIO::write_distance_PLY(os, points, triangles, d.distance, options));
  const std::string text = os.str();
  const std::vector<std::string> header = ply_header(text);
  const std::vector<std::string> expected = {"ply",
                                             "format ascii 1.0",
                                             "comment Generated by the CGAL library",
                                             "comment torus 10 x 6",
                                             "comment second line",
                                             "element vertex 60",
                                             "property double x",
                                             "property double y",
                                             "property double z",
                                             "property float distance",
                                             "property uchar red",
                                             "property uchar green",
                                             "property uchar blue",
                                             "property uchar alpha",
                                             "element face 120",
                                             "property list uchar int vertex_indices",
                                             "end_header"};
  EXPECT_EQ(header, expected);

  std::istringstream is(text);
  std::string line;
  while(std::getline(is, line) && line != "end_header") {
  }
  for(std::size_t i = 0; i < points.size(); ++i) {
    double x, y, z, dist;
    int r, g, b, a;
    ASSERT_TRUE(bool(is >> x >> y >> z >> dist >> r >> g >> b >> a)) << i;
    // Doubles printed with 17 significant digits read back exactly.
    EXPECT_EQ(x, CGAL::to_double(points[i].x()));
    EXPECT_EQ(z, CGAL::to_double(points[i].z()));
    if(std::isnan(d.distance[i])) EXPECT_EQ(dist, -1.0);
    else EXPECT_EQ(float(dist), float(d.distance[i])) << i; // a float printed with 17 digits
    EXPECT_EQ(r, d.colours[i].red());
    EXPECT_EQ(b, d.colours[i].blue());
    EXPECT_EQ(a, 255);
  }
  for(std::size_t t = 0; t < triangles.size(); ++t) {
    int n, i0, i1, i2;
    ASSERT_TRUE(bool(is >> n >> i0 >> i1 >> i2)) << t;
    EXPECT_EQ(n, 3);
    EXPECT_EQ(i0 + i1 + i2, triangles[t][0] + triangles[t][1] + triangles[t][2]) << t;
  }
  int extra;
  EXPECT_FALSE(bool(is >> extra)); // nothing after the faces

  // CGAL's reader accepts the ASCII file too (no NaN in it).
  CGAL::Surface_mesh<Point> sm;
  std::istringstream is2(text);
  ASSERT_TRUE(CGAL::IO::read_PLY(is2, sm));
  EXPECT_EQ(sm.number_of_vertices(), points.size());
  EXPECT_EQ(sm.number_of_faces(), triangles.size());
}

// The Surface_mesh overload: an icosahedron with distances from a property map, other
// properties of the mesh kept.
TYPED_TEST(IoTest, PlyFromSurfaceMeshWithPropertyMap)
{
  typedef typename TypeParam::Point_3 Point;
  typedef CGAL::Surface_mesh<Point> Mesh;
  typedef typename Mesh::Vertex_index V;
  Mesh mesh;
  CGAL::make_icosahedron(mesh, Point(0, 0, 0), 1.0);
  auto quality = mesh.template add_property_map<V, double>("v:quality", 0).first;
  auto d = mesh.template add_property_map<V, double>("v:geodesic", 0).first;
  for(V v : mesh.vertices()) {
    put(d, v, 0.25 * double(std::size_t(v)));
    put(quality, v, 1.5);
  }
  std::stringstream ss;
  ASSERT_TRUE(AGIO::write_distance_PLY(ss, mesh, d));
  Mesh back;
  ASSERT_TRUE(CGAL::IO::read_PLY(ss, back));
  EXPECT_EQ(back.number_of_vertices(), 12u);
  EXPECT_EQ(back.number_of_faces(), 20u);
  auto dist = back.template property_map<V, float>("v:distance");
  auto q = back.template property_map<V, double>("v:quality");
  ASSERT_TRUE(dist.second);
  ASSERT_TRUE(q.second);
  for(V v : back.vertices()) {
    EXPECT_EQ(get(dist.first, v), float(0.25 * double(std::size_t(v)))); // exact in float
    EXPECT_EQ(get(q.first, v), 1.5);
  }
  EXPECT_FALSE((mesh.template property_map<V, float>("v:distance").second)); // the input is unchanged
}

TYPED_TEST(IoTest, PlyRejectsBadInput)
{
  typedef typename TypeParam::Point_3 Point;
  std::vector<Point> points = {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0, 0, 1), Point(1, 1, 1)};
  const std::vector<double> dist = {0, 1, 1, 1, 2};
  std::ostringstream os;
  AG_EXPECT_INVALID(AGIO::write_distance_PLY(os, points, std::vector<std::array<int, 3>>{{0, 1, 5}}, dist),
                    "triangle 0 refers to vertex 5");
  AG_EXPECT_INVALID(AGIO::write_distance_PLY(os, points, std::vector<std::array<int, 3>>{{0, 1, 1}}, dist),
                    "repeated vertex");
  AG_EXPECT_INVALID(AGIO::write_distance_PLY(os, points, std::vector<std::array<int, 3>>{{0, 1, 2}},
                                             std::vector<double>{0, 1}),
                    "2 distances for 5 vertices");
  // Three triangles on the edge (0, 1): not a manifold surface.
  AG_EXPECT_INVALID(AGIO::write_distance_PLY(os, points, std::vector<std::array<int, 3>>{{0, 1, 2}, {1, 0, 3}, {0, 1, 4}},
                                             dist),
                    "triangle 2");
  AGIO::Ply_distance_options options;
  options.labels = {1, 2};
  AG_EXPECT_INVALID(AGIO::write_distance_PLY(os, points, std::vector<std::array<int, 3>>{{0, 1, 2}}, dist, options),
                    "2 labels for 5 vertices");
  AG_EXPECT_INVALID(AGIO::write_distance_PLY("/nonexistent_dir_ag/x.ply", points,
                                             std::vector<std::array<int, 3>>{{0, 1, 2}}, dist),
                    "cannot open '/nonexistent_dir_ag/x.ply'");
}

namespace {

std::vector<double> numbers(const std::string& s)
{
  std::vector<double> v;
  std::istringstream is(s);
  std::string tok;
  while(is >> tok) v.push_back(tok == "nan" ? nan_value : std::stod(tok));
  return v;
}

// The DataArray named `name` under `parent` (a ptree of the element that holds DataArrays).
const boost::property_tree::ptree* data_array(const boost::property_tree::ptree& parent, const std::string& name)
{
  for(const auto& child : parent)
    if(child.first == "DataArray" && child.second.get<std::string>("<xmlattr>.Name", "") == name) return &child.second;
  return nullptr;
}

} // namespace

// VTK poly data: a straight polyline with uniform steps (arc length i * h in closed form), an
// empty polyline (skipped) and a helix sampled at 50 points, with per-point scalars.
TYPED_TEST(IoTest, VtkPolylinesWellFormed)
{
  typedef typename TypeParam::Point_3 Point;
  std::vector<std::vector<Point>> lines(3);
  std::vector<std::vector<double>> scalars(3);
  const double h = 0.125;
  for(int i = 0; i < 9; ++i) {
    lines[0].push_back(Point(1 + 0.6 * h * i, 2 + 0.8 * h * i, -1)); // unit direction (0.6, 0.8, 0)
    scalars[0].push_back(10 - i);
  }
  for(int i = 0; i < 50; ++i) {
    const double t = 4 * pi * i / 49;
    lines[2].push_back(Point(std::cos(t), std::sin(t), 0.1 * t));
    scalars[2].push_back(i == 7 ? nan_value : t);
  }
  std::stringstream ss;
  ASSERT_TRUE(AGIO::write_vtk_polylines(ss, lines, scalars, "distance"));

  boost::property_tree::ptree tree;
  ASSERT_NO_THROW(boost::property_tree::read_xml(ss, tree)); // well-formed XML
  const auto& vtk = tree.get_child("VTKFile");
  EXPECT_EQ(vtk.get<std::string>("<xmlattr>.type"), "PolyData");
  const auto& piece = vtk.get_child("PolyData.Piece");
  EXPECT_EQ(piece.get<int>("<xmlattr>.NumberOfPoints"), 59);
  EXPECT_EQ(piece.get<int>("<xmlattr>.NumberOfLines"), 2); // the empty polyline is skipped
  EXPECT_EQ(piece.get<int>("<xmlattr>.NumberOfPolys"), 0);

  const auto* points = data_array(piece.get_child("Points"), "Points");
  ASSERT_NE(points, nullptr);
  EXPECT_EQ(points->get<int>("<xmlattr>.NumberOfComponents"), 3);
  const std::vector<double> xyz = numbers(points->data());
  ASSERT_EQ(xyz.size(), 3u * 59);
  EXPECT_EQ(xyz[3 * 4 + 1], 2 + 0.8 * h * 4); // 17 significant digits read back exactly
  EXPECT_EQ(xyz[3 * 9 + 0], 1.0);             // the helix starts at (1, 0, 0)
  EXPECT_EQ(xyz[3 * 58 + 2], CGAL::to_double(lines[2].back().z()));

  const std::vector<double> conn = numbers(data_array(piece.get_child("Lines"), "connectivity")->data());
  const std::vector<double> off = numbers(data_array(piece.get_child("Lines"), "offsets")->data());
  ASSERT_EQ(conn.size(), 59u);
  for(std::size_t i = 0; i < conn.size(); ++i) EXPECT_EQ(conn[i], double(i));
  EXPECT_EQ(off, (std::vector<double>{9, 59}));

  const auto& pd = piece.get_child("PointData");
  EXPECT_EQ(pd.get<std::string>("<xmlattr>.Scalars"), "distance");
  const std::vector<double> dist = numbers(data_array(pd, "distance")->data());
  const std::vector<double> arc = numbers(data_array(pd, "arc_length")->data());
  ASSERT_EQ(dist.size(), 59u);
  ASSERT_EQ(arc.size(), 59u);
  EXPECT_EQ(dist[3], 7.0);
  EXPECT_TRUE(std::isnan(dist[9 + 7]));
  // Arc length restarts at 0 on each polyline; on the straight one it is i * h (the steps are
  // computed from rounded coordinates: 1e-15 relative).
  for(int i = 0; i < 9; ++i) EXPECT_NEAR(arc[i], i * h, 1e-14) << i;
  EXPECT_EQ(arc[9], 0.0);
  // The helix polygon of 49 equal chords: 49 * 2 sin(dt / 2) in the plane, 0.1 dt in z.
  const double dt = 4 * pi / 49;
  const double chord = std::sqrt(std::pow(2 * std::sin(dt / 2), 2) + std::pow(0.1 * dt, 2));
  EXPECT_NEAR(arc[58], 49 * chord, 1e-12); // sum of 49 rounded chords
}

TYPED_TEST(IoTest, VtkPolylineFileAndBadInput)
{
  typedef typename TypeParam::Point_3 Point;
  const std::vector<Point> line = {Point(0, 0, 0), Point(3, 4, 0), Point(3, 4, 12)};
  const auto file = temp_file("line.vtp");
  AGIO::write_vtk_polyline(file.string(), line);
  boost::property_tree::ptree tree;
  std::ifstream is(file);
  ASSERT_NO_THROW(boost::property_tree::read_xml(is, tree));
  const auto& piece = tree.get_child("VTKFile.PolyData.Piece");
  EXPECT_EQ(piece.get<int>("<xmlattr>.NumberOfPoints"), 3);
  EXPECT_EQ(piece.get<int>("<xmlattr>.NumberOfLines"), 1);
  const auto& pd = piece.get_child("PointData");
  EXPECT_EQ(pd.get<std::string>("<xmlattr>.Scalars"), "arc_length"); // no scalars given
  EXPECT_EQ(numbers(data_array(pd, "arc_length")->data()), (std::vector<double>{0, 5, 17})); // 3-4-5, then 12
  EXPECT_EQ(data_array(pd, "distance"), nullptr);
  std::filesystem::remove(file);

  std::ostringstream os;
  AG_EXPECT_INVALID(AGIO::write_vtk_polylines(os, std::vector<std::vector<Point>>{line},
                                              std::vector<std::vector<double>>{{1, 2}}),
                    "polyline 0 has 3 points but 2 scalars");
  AG_EXPECT_INVALID(AGIO::write_vtk_polylines(os, std::vector<std::vector<Point>>{line, line},
                                              std::vector<std::vector<double>>{{1, 2, 3}}),
                    "polyline 1 has 3 points but no scalars");
  AG_EXPECT_INVALID(AGIO::write_vtk_polyline("/nonexistent_dir_ag/p.vtp", line), "cannot open");
}

// ------------------------------------------------------------------ the command line's rasteriser
// surface_picture.cpp (the command line's surface pictures) needs no CImg to render: it is
// compiled here with the colour map of png_picture.cpp (AG_HAVE_CIMG undefined, so neither
// includes CImg) and checked against the closed-form picture of a sphere seen along -x.
#ifdef AG_HAVE_NLOHMANN_JSON
#include "../../apps/anisotropic_geodesic/render/png_picture.cpp"
#include "../../apps/anisotropic_geodesic/render/surface_picture.cpp"

namespace {

// A unit sphere on a 120 x 61 (u periodic, v with pole rows) grid, value z + 1 per vertex.
ag_cli::Surface_panel unit_sphere()
{
  ag_cli::Surface_panel p = ag_cli::grid_surface_mesh(120, 61, true, false, [](int i, int j) {
    const double u = 2 * pi * i / 120, w = pi * j / 60;
    return ag_cli::Vec3{std::sin(w) * std::cos(u), std::sin(w) * std::sin(u), std::cos(w)};
  });
  for(const auto& q : p.vertices) p.value.push_back(q[2] + 1);
  return p;
}

ag_cli::View side_view()
{
  ag_cli::View v;
  v.azimuth = 0; // the camera on +x, z up on screen
  v.elevation = 0;
  v.perspective = false;
  v.supersampling = 1;
  return v;
}

double brightness(const ag_cli::Rgb_image& img, int x, int y)
{
  const std::size_t i = 3 * (std::size_t(y) * img.width + x);
  return double(img.rgb[i]) + img.rgb[i + 1] + img.rgb[i + 2];
}

} // namespace

TEST(SurfacePicture, GridMeshTopology)
{
  const auto f = [](int i, int j) { return ag_cli::Vec3{double(i), double(j), 0}; };
  EXPECT_EQ(ag_cli::grid_surface_mesh(7, 5, false, false, f).triangles.size(), 2u * 6 * 4);
  EXPECT_EQ(ag_cli::grid_surface_mesh(7, 5, true, false, f).triangles.size(), 2u * 7 * 4);
  const ag_cli::Surface_panel torus = ag_cli::grid_surface_mesh(7, 5, true, true, f);
  ASSERT_EQ(torus.triangles.size(), 2u * 7 * 5);
  // Closed: every edge is shared by exactly two triangles, in opposite directions.
  std::map<std::pair<int, int>, int> directed;
  for(const auto& t : torus.triangles)
    for(int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  for(const auto& e : directed) {
    EXPECT_EQ(e.second, 1);
    EXPECT_EQ(directed.count({e.first.second, e.first.first}), 1u);
  }
}

TEST(SurfacePicture, SphereSilhouetteIsolinesAndOcclusion)
{
  const ag_cli::Surface_panel sphere = unit_sphere();
  const int n = 200;
  const ag_cli::Rgb_image img = ag_cli::render_surface(sphere, side_view(), n, n, 2.0, 0.5);
  ASSERT_EQ(img.rgb.size(), 3u * n * n);
  // The fit maps the diameter 2 to 92% of the picture: a disc of radius 92 px. The count of
  // surface pixels is pi 92^2 within 2% (pixel staircase on the rim ~1%, the 120-gon ~0.1%).
  std::size_t covered = 0;
  for(int y = 0; y < n; ++y)
    for(int x = 0; x < n; ++x) covered += brightness(img, x, y) < 765 ? 1 : 0;
  EXPECT_NEAR(double(covered), pi * 92 * 92, 0.02 * pi * 92 * 92);
  // Isolines of z + 1 every 0.5: z = 0.5, 0, -0.5 cross the centre column at rows
  // 100 - 92 z = 54, 100, 146 (z up). A pixel is on a line where it is much darker than the
  // pixels 4 rows away; lines are thin (1 to 3 px) and nowhere else on the column's interior.
  std::vector<int> dark;
  for(int y = 12; y < n - 12; ++y) {
    const double here = brightness(img, 100, y), around = 0.5 * (brightness(img, 100, y - 4) + brightness(img, 100, y + 4));
    if(here < 0.6 * around) dark.push_back(y);
  }
  std::vector<std::vector<int>> runs;
  for(int y : dark) {
    if(runs.empty() || y != runs.back().back() + 1) runs.emplace_back();
    runs.back().push_back(y);
  }
  ASSERT_EQ(runs.size(), 3u);
  const double expected[3] = {54, 100, 146};
  for(int k = 0; k < 3; ++k) {
    EXPECT_LE(runs[k].size(), 3u) << k;
    EXPECT_NEAR(0.5 * (runs[k].front() + runs[k].back()), expected[k], 2.0) << k; // a pixel and rounding
  }
  // A mark on the visible side is a white dot at its projection (the picture centre for
  // (1, 0, 0)); the same mark on the hidden side ((-1, 0, 0), same projection) is not drawn;
  // a path on the hidden hemisphere changes nothing, on the visible one it does.
  ag_cli::Surface_panel front = sphere, back = sphere, hidden_path = sphere, visible_path = sphere;
  front.marks = {{1, 0, 0}};
  back.marks = {{-1, 0, 0}};
  hidden_path.paths = {std::vector<ag_cli::Vec3>()};
  visible_path.paths = {std::vector<ag_cli::Vec3>()};
  for(int k = 0; k <= 20; ++k) {
    const double a = -0.5 + 0.05 * k;
    hidden_path.paths[0].push_back({-std::cos(a), 0, std::sin(a)});
    visible_path.paths[0].push_back({std::cos(a), 0, std::sin(a)});
  }
  const auto render = [&](const ag_cli::Surface_panel& p) { return ag_cli::render_surface(p, side_view(), n, n, 2.0, 0.5); };
  EXPECT_EQ(brightness(render(front), 100, 100), 765);
  EXPECT_LT(brightness(render(back), 100, 100), 765);
  EXPECT_EQ(render(back).rgb, img.rgb);
  EXPECT_EQ(render(hidden_path).rgb, img.rgb);
  EXPECT_NE(render(visible_path).rgb, img.rgb);
}

TEST(SurfacePicture, RejectsBadPanels)
{
  ag_cli::Surface_panel p = unit_sphere();
  p.triangles.push_back({0, 1, int(p.vertices.size())});
  EXPECT_THROW(ag_cli::render_surface(p, side_view(), 50, 50, 2, 0.5), std::invalid_argument);
  p = unit_sphere();
  p.value.pop_back();
  EXPECT_THROW(ag_cli::render_surface(p, side_view(), 50, 50, 2, 0.5), std::invalid_argument);
}
#endif // AG_HAVE_NLOHMANN_JSON
