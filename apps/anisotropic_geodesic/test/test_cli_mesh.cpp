// Tests of the command line on triangle meshes (`--mesh FILE`), run as a user runs it: a sphere
// mesh written by the test against the closed forms of the sphere (isotropic R * angle; MC
// R * angle * sqrt(delta + 1/R)), the path, the PLY output read back, the one-line errors, and
// CGAL's cactus when the data cache holds it.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/subdivision_method_3.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>

#include <CGAL/Anisotropic_geodesic/Anisotropic_geodesic_traits.h>
#include <CGAL/Anisotropic_geodesic/Domain/Compound_cylinder.h>

#include "cli_test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#ifdef AG_CLI_EXECUTABLE

namespace fs = std::filesystem;

namespace {

namespace AG = CGAL::Anisotropic_geodesic;
using ag_cli_test::Cli_run;
using ag_cli_test::fresh_dir;
using ag_cli_test::read_json;
using ag_cli_test::run_cli;

const double pi = 3.14159265358979323846;

struct Sphere_mesh
{
  /// The position of vertex 0 (the file's first vertex).
  std::array<double, 3> first;
  /// The longest edge.
  double longest_edge = 0;
};

// An icosahedron Loop-subdivided `levels` times, its vertices projected to the sphere of radius
// R, written as OFF. Templated on the kernel: the file must not depend on it beyond rounding.
template <class K>
Sphere_mesh write_sphere_off(const fs::path& file, int levels, double R)
{
  CGAL::Surface_mesh<typename K::Point_3> m;
  CGAL::make_icosahedron(m, typename K::Point_3(0, 0, 0), 1.0);
  CGAL::Subdivision_method_3::Loop_subdivision(m, CGAL::parameters::number_of_iterations(levels));
  for(auto v : m.vertices()) {
    const auto& p = m.point(v);
    const double r = std::sqrt(CGAL::to_double(p.x() * p.x() + p.y() * p.y() + p.z() * p.z()));
    m.point(v) = typename K::Point_3(R * CGAL::to_double(p.x()) / r, R * CGAL::to_double(p.y()) / r,
                                     R * CGAL::to_double(p.z()) / r);
  }
  EXPECT_TRUE(CGAL::IO::write_OFF(file.string(), m, CGAL::parameters::stream_precision(17)));
  Sphere_mesh out;
  const auto& p = m.point(*m.vertices().begin());
  out.first = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
  for(auto e : m.edges())
    out.longest_edge = std::max(out.longest_edge, std::sqrt(CGAL::to_double(CGAL::squared_distance(
                                                      m.point(m.vertex(e, 0)), m.point(m.vertex(e, 1))))));
  return out;
}

// How far inside the sphere a point of a face can lie: the depth of the centre of a face of
// edge h, h^2 / (6 R) (its circumradius is h / sqrt(3)), for the longest edge, plus 10%.
double sagitta(const Sphere_mesh& m, double R) { return 1.1 * m.longest_edge * m.longest_edge / (6 * R); }

// The point at `angle` from the unit direction `a` on the great circle towards the direction
// orthogonal to `a` in the plane of `a` and `b`, at radius R.
std::array<double, 3> on_great_circle(const std::array<double, 3>& a, const std::array<double, 3>& b, double angle,
                                      double R)
{
  const double ab = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  std::array<double, 3> t{{b[0] - ab * a[0], b[1] - ab * a[1], b[2] - ab * a[2]}};
  const double nt = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
  for(double& x : t) x /= nt;
  return {R * (std::cos(angle) * a[0] + std::sin(angle) * t[0]), R * (std::cos(angle) * a[1] + std::sin(angle) * t[1]),
          R * (std::cos(angle) * a[2] + std::sin(angle) * t[2])};
}

std::string text(const std::array<double, 3>& p)
{
  std::ostringstream s;
  s.precision(17);
  s << p[0] << "," << p[1] << "," << p[2];
  return s.str();
}

double norm(const nlohmann::json& p)
{
  return std::sqrt(p[0].get<double>() * p[0].get<double>() + p[1].get<double>() * p[1].get<double>() +
                   p[2].get<double>() * p[2].get<double>());
}

double angle_between(const nlohmann::json& p, const std::array<double, 3>& q)
{
  const double c = (p[0].get<double>() * q[0] + p[1].get<double>() * q[1] + p[2].get<double>() * q[2]) /
                   (norm(p) * std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]));
  return std::acos(std::max(-1.0, std::min(1.0, c)));
}

template <class K>
class Cli_mesh_test : public ::testing::Test
{};
typedef ::testing::Types<CGAL::Simple_cartesian<double>, CGAL::Exact_predicates_inexact_constructions_kernel> Kernels;
TYPED_TEST_SUITE(Cli_mesh_test, Kernels);

} // namespace

// Isotropic distance on a 2562-vertex icosphere of radius 2 (h/R = 0.075) from vertex 0 to
// points at 45, 90 and 150 degrees, given as 3D points and located on the mesh: R * angle (the
// angle of the located point). The seed initialises a ball of radius 0.5 (--init-radius, about
// 3h, under 1/k = R: the straight-line distances there are exact to (r/R)^2 / 24 = 0.3%). Two
// errors add up: the polyhedral geodesic differs from the sphere's by a relative O(h^2) (under
// 0.5% here), and the first-order FIM from such a ball errs by a mean 0.5% and a max 1.3% at
// this resolution (test_mesh, against the exact polyhedral geodesics): 3% leaves room for the
// worst direction of the mesh without hiding an error of the order of 10%.
TYPED_TEST(Cli_mesh_test, IsotropicSphereMatchesGreatCircleDistance)
{
  const fs::path dir = fresh_dir("iso");
  fs::create_directories(dir);
  const double R = 2;
  const Sphere_mesh sm = write_sphere_off<TypeParam>(dir / "sphere.off", 4, R);
  const std::array<double, 3> s = sm.first;
  const std::array<double, 3> a{{s[0] / R, s[1] / R, s[2] / R}};
  const std::array<double, 3> b{{0.3, -0.5, 0.8}};
  const double angles[] = {pi / 4, pi / 2, 5 * pi / 6};
  std::string probes;
  for(double t : angles) probes += " --probe " + text(on_great_circle(a, b, t, R));
  const Cli_run r = run_cli("distance --mesh " + (dir / "sphere.off").string() + " --metric isotropic --seed v:0" +
                            " --init-radius 0.5" + probes + " --probe v:0 --out " + (dir / "out").string());
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = read_json(dir / "out" / "summary.json");
  EXPECT_EQ(j["domain"]["type"].get<std::string>(), "mesh");
  EXPECT_EQ(j["domain"]["vertices"].get<int>(), 2562);
  EXPECT_EQ(j["domain"]["connected_components"].get<int>(), 1);
  EXPECT_EQ(j["unreached_vertices"].get<int>(), 0);
  EXPECT_TRUE(j["solver"]["converged"].get<bool>());
  ASSERT_EQ(j["probes"].size(), 4u);
  for(int i = 0; i < 3; ++i) {
    const auto& q = j["probes"][i];
    // The located point lies on a face: on or inside the sphere, by at most the sagitta.
    EXPECT_LE(norm(q["point"]), R + 1e-9);
    EXPECT_GT(norm(q["point"]), R - sagitta(sm, R));
    const double exact = R * angle_between(q["point"], s);
    EXPECT_NEAR(q["distance"].get<double>(), exact, 0.03 * exact) << "probe " << i;
    std::printf("[cli mesh] isotropic sphere (h/R = %.3f): probe at %.0f degrees, relative error %.2e\n",
                j["domain"]["mean_edge_length"].get<double>() / R, angles[i] * 180 / pi,
                std::abs(q["distance"].get<double>() - exact) / exact);
  }
  // The seed's own vertex: distance 0, and the vertex's exact position reported.
  EXPECT_EQ(j["probes"][3]["distance"].get<double>(), 0.0);
  EXPECT_NEAR(j["seeds"][0]["point"][0].get<double>(), s[0], 1e-12);
  EXPECT_EQ(j["seeds"][0]["vertex"].get<int>(), 0);
  for(const auto& f : j["files"]) EXPECT_TRUE(fs::exists(dir / "out" / f.get<std::string>())) << f;

  // The PLY holds the mesh with one distance per vertex: read back, vertex 0 has distance 0 and
  // every vertex a finite distance below the half circumference (plus the scheme's 3%).
  CGAL::Surface_mesh<typename TypeParam::Point_3> ply;
  std::ifstream ply_in(dir / "out" / "surface.ply", std::ios::binary);
  ASSERT_TRUE(CGAL::IO::read_PLY(ply_in, ply));
  EXPECT_EQ(ply.number_of_vertices(), 2562u);
  const auto found = ply.template property_map<typename CGAL::Surface_mesh<typename TypeParam::Point_3>::Vertex_index,
                                               float>("v:distance");
  if(found.second) {
    const auto& dist = found.first;
    EXPECT_EQ(dist[*ply.vertices().begin()], 0.f);
    float worst = 0;
    for(auto v : ply.vertices()) worst = std::max(worst, dist[v]);
    EXPECT_LT(worst, 1.03 * pi * R);
    EXPECT_GT(worst, 0.97 * pi * R);  // the antipode of vertex 0 is a vertex of the icosphere
  } else {
    ADD_FAILURE() << "surface.ply has no vertex property 'distance'";
  }
  fs::remove_all(dir);
}

// The curvature metric on the sphere (delta = 0.1 absolute): the cost per unit length is
// sqrt(delta + 1/R) in every direction, so g = R * angle * sqrt(delta + 1/R) (method notes,
// closed_form_distances.sphere of reference_cases.json). The jet-fitted curvature errs by a few
// percent at h/R = 0.075 (under 5%, test_mesh), i.e. half of it in the cost, on top of the
// scheme's error above: 4%. The seed ball as above (the metric is a multiple of the identity).
TYPED_TEST(Cli_mesh_test, CurvatureMetricOnTheSphereMatchesClosedForm)
{
  const fs::path dir = fresh_dir("mc");
  fs::create_directories(dir);
  const double R = 2, delta = 0.1;
  const Sphere_mesh sm = write_sphere_off<TypeParam>(dir / "sphere.off", 4, R);
  const std::array<double, 3> s = sm.first;
  const std::array<double, 3> a{{s[0] / R, s[1] / R, s[2] / R}};
  const std::array<double, 3> target = on_great_circle(a, {{-0.6, 0.2, 0.7}}, 2.0, R);
  const Cli_run r = run_cli("path --mesh " + (dir / "sphere.off").string() + " --metric curvature --delta 0.1" +
                            " --seed v:0 --init-radius 0.5 --target " + text(target) + " --probe " + text(target) +
                            " --compare isotropic --out " + (dir / "out").string());
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = read_json(dir / "out" / "summary.json");
  const double angle = angle_between(j["probes"][0]["point"], s);
  const double exact = R * angle * std::sqrt(delta + 1 / R);
  EXPECT_NEAR(j["metric"]["delta"].get<double>(), 0.1, 1e-15);
  EXPECT_NEAR(j["probes"][0]["distance"].get<double>(), exact, 0.04 * exact);
  // The path: reached, its own AG cost equal to the distance at the target up to the
  // discretization (the same 4%), its 3D length that of the great-circle arc R * angle (the
  // metric is isotropic on the sphere, so the path is the geodesic: 3%, as the isotropic
  // distance above), and every point on the mesh (within the sagitta of the faces).
  ASSERT_TRUE(j.contains("path"));
  const auto& p = j["path"];
  ASSERT_TRUE(p["reached"].get<bool>()) << p.dump();
  EXPECT_EQ(p["source"].get<int>(), 0);
  EXPECT_NEAR(p["ag_length"].get<double>(), exact, 0.04 * exact);
  EXPECT_NEAR(p["length_3d"].get<double>(), R * angle, 0.03 * R * angle);
  std::printf("[cli mesh] MC sphere: relative errors: distance %.2e, path AG length %.2e, path 3D length %.2e "
              "(isotropic comparison: %.2e)\n",
              std::abs(j["probes"][0]["distance"].get<double>() - exact) / exact,
              std::abs(p["ag_length"].get<double>() - exact) / exact,
              std::abs(p["length_3d"].get<double>() - R * angle) / (R * angle),
              std::abs(j["comparison"][1]["probes"][0]["distance"].get<double>() - R * angle) / (R * angle));
  for(const auto& q : p["points"]) {
    EXPECT_LE(norm(q), R + 1e-9);
    EXPECT_GT(norm(q), R - sagitta(sm, R));
  }
  EXPECT_NEAR(angle_between(p["points"].back(), s), 0.0, 1e-9);  // ends at the seed vertex
  EXPECT_TRUE(fs::exists(dir / "out" / "path.vtp"));
  // The comparison: the isotropic distance R * angle (3%, as above), and the MC run repeated.
  ASSERT_EQ(j["comparison"].size(), 2u);
  EXPECT_EQ(j["comparison"][0]["metric"]["type"].get<std::string>(), "curvature");
  EXPECT_EQ(j["comparison"][0]["probes"][0]["distance"].get<double>(), j["probes"][0]["distance"].get<double>());
  EXPECT_NEAR(j["comparison"][1]["probes"][0]["distance"].get<double>(), R * angle, 0.03 * R * angle);
  fs::remove_all(dir);
}

// The formats: the same sphere as OFF, as OBJ and as the PLY the program writes (binary, with
// its extra vertex properties) gives the same distances: the readers keep the vertex order and
// the coordinates (written with 17 digits), so the solves are the same to rounding (1e-12).
TEST(CliMesh, OffObjAndPlyGiveTheSameDistances)
{
  const fs::path dir = fresh_dir("formats");
  fs::create_directories(dir);
  write_sphere_off<CGAL::Simple_cartesian<double>>(dir / "sphere.off", 2, 1.0);  // 162 vertices
  {
    CGAL::Surface_mesh<CGAL::Simple_cartesian<double>::Point_3> m;
    ASSERT_TRUE(CGAL::IO::read_polygon_mesh((dir / "sphere.off").string(), m));
    ASSERT_TRUE(CGAL::IO::write_OBJ((dir / "sphere.obj").string(), m, CGAL::parameters::stream_precision(17)));
  }
  const std::string args = " --metric isotropic --seed v:0 --probe v:100 --probe 0,0,-1 --out ";
  Cli_run r = run_cli("distance --mesh " + (dir / "sphere.off").string() + args + (dir / "off").string());
  ASSERT_EQ(r.status, 0) << r.err;
  r = run_cli("distance --mesh " + (dir / "sphere.obj").string() + args + (dir / "obj").string());
  ASSERT_EQ(r.status, 0) << r.err;
  r = run_cli("distance --mesh " + (dir / "off" / "surface.ply").string() + args + (dir / "ply").string());
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json off = read_json(dir / "off" / "summary.json");
  for(const char* other : {"obj", "ply"}) {
    const nlohmann::json j = read_json(dir / other / "summary.json");
    EXPECT_EQ(j["domain"]["vertices"].get<int>(), 162) << other;
    for(int i = 0; i < 2; ++i) {
      const double a = off["probes"][i]["distance"].get<double>(), b = j["probes"][i]["distance"].get<double>();
      EXPECT_NEAR(b, a, 1e-12 * a) << other << " probe " << i;
    }
  }
  fs::remove_all(dir);
}

// Bad input: one line naming the file or the value, exit status 2, and no output folder.
TEST(CliMesh, BadInputGivesOneLineErrors)
{
  const fs::path dir = fresh_dir("bad");
  fs::create_directories(dir);
  const std::string sphere = (dir / "sphere.off").string();
  write_sphere_off<CGAL::Simple_cartesian<double>>(sphere, 1, 1.0);  // 42 vertices
  {
    std::ofstream quad(dir / "quad.off");
    quad << "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n";
    std::ofstream junk(dir / "junk.off");
    junk << "this is not a mesh\n";
  }
  const std::string out = " --out " + (dir / "out").string();
  struct Case
  {
    std::string args, expected;
  };
  const Case cases[] = {
      {"distance --mesh " + (dir / "missing.off").string() + " --seed v:0" + out, "missing.off"},
      {"distance --mesh " + (dir / "junk.off").string() + " --seed v:0" + out, "junk.off"},
      {"distance --mesh " + (dir / "quad.off").string() + " --seed v:0" + out, "4 vertices"},
      {"distance --mesh " + sphere + " --seed v:42" + out, "v:42"},
      {"distance --mesh " + sphere + " --seed v:42" + out, "42 vertices"},
      {"distance --mesh " + sphere + " --seed v:x" + out, "v:x"},
      {"distance --mesh " + sphere + " --seed 0,0" + out, "--seed"},
      {"distance --mesh " + sphere + " --seed 50,0,0" + out, "from the mesh"},
      {"distance --mesh " + sphere + " --seed v:0 --probe v:100" + out, "--probe"},
      {"distance --mesh " + sphere + " --seed v:0 --metric difference:mode=weird" + out, "mode is normalised or paper"},
      {"distance --mesh " + sphere + " --seed v:0 --metric curvature --delta -1" + out, "-1"},
      {"distance --mesh " + sphere + " --seed v:0 --stencil 8" + out, "stencil"},
      {"distance --mesh " + sphere + " --seed v:0 --grid 10x10" + out, "--grid"},
      {"distance --mesh " + sphere + " --plane --seed v:0" + out, "one domain"},
      {"distance --mesh " + sphere + out, "--seed"},
      {"path --mesh " + sphere + " --seed v:0" + out, "--target"},
  };
  for(const Case& c : cases) {
    const Cli_run r = run_cli(c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
  }
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

// CGAL's cactus (data/meshes/cactus.off of CGAL, paper Fig. 6c) loads and solves; its
// isotropic geodesic distances are at least the straight-line distances (a lower bound that
// holds for any path on the surface) and all vertices are reached (one component).
TEST(CliMesh, CactusLoadsAndSolves)
{
  const fs::path cactus = fs::path(AG_SOURCE_DIR) / "data" / "cache" / "meshes" / "cactus.off";
  if(!fs::exists(cactus)) GTEST_SKIP() << cactus << " is missing: run scripts/fetch_data.sh";
  const fs::path out = fresh_dir("cactus");
  Cli_run r = run_cli("distance --mesh " + cactus.string() + " --metric isotropic --seed v:0 --probe v:300 "
                      "--probe v:619 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  nlohmann::json j = read_json(out / "summary.json");
  EXPECT_EQ(j["domain"]["vertices"].get<int>(), 620);
  EXPECT_EQ(j["unreached_vertices"].get<int>(), 0);
  const auto& s = j["seeds"][0]["point"];
  for(const auto& q : j["probes"]) {
    const auto& x = q["point"];
    const double straight = std::sqrt(std::pow(x[0].get<double>() - s[0].get<double>(), 2) +
                                      std::pow(x[1].get<double>() - s[1].get<double>(), 2) +
                                      std::pow(x[2].get<double>() - s[2].get<double>(), 2));
    EXPECT_GE(q["distance"].get<double>(), straight * (1 - 1e-12));
  }
  // The curvature metric on the once-subdivided cactus: every vertex reached, and the path from
  // the last vertex reaches the seed.
  r = run_cli("path --mesh " + cactus.string() + " --subdivide 1 --metric curvature --seed v:0 --target v:619 --out " +
              out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  j = read_json(out / "summary.json");
  EXPECT_EQ(j["domain"]["subdivisions"].get<int>(), 1);
  EXPECT_GT(j["domain"]["vertices"].get<int>(), 2000);
  EXPECT_EQ(j["unreached_vertices"].get<int>(), 0);
  EXPECT_TRUE(j["path"]["reached"].get<bool>()) << j["path"].dump();
  fs::remove_all(out);
}


// `segment --mesh` on the compound cylinder (radii 1 and 2, height 4, junction 1.5 <= z <= 2.5)
// sampled as a mesh, and on its copy scaled by two. MDC splits it into the two cylinders at the
// junction: one label below it and another above it, two rings (2 h) away. The clusters partition
// the mesh: their nodes add up to the vertices and their areas to the mesh area summed here from
// the triangles (barycentric cells sum exactly: 1e-9 is rounding). `match` pairs the copies
// cluster to cluster with similarity 1: with delta relative to the size the normalised
// differences do not change under scaling, so they agree up to rounding (1e-6 is generous).
TEST(CliMesh, SegmentSplitsTheCompoundCylinderAndMatchesItsScaledCopy)
{
  typedef CGAL::Simple_cartesian<double> K;
  const fs::path dir = fresh_dir("segment");
  fs::create_directories(dir);
  const AG::Compound_cylinder<AG::Anisotropic_geodesic_traits<K>> s(1, 2, 4);
  const int nu = 48, nv = 41;
  const double h = 4.0 / (nv - 1);
  double area[2] = {0, 0};
  for(int copy = 0; copy < 2; ++copy) {
    const double scale = copy == 0 ? 1 : 2;
    CGAL::Surface_mesh<K::Point_3> m;
    std::vector<CGAL::Surface_mesh<K::Point_3>::Vertex_index> id;
    for(int i = 0; i < nu; ++i)
      for(int j = 0; j < nv; ++j) {
        const auto S = s.jet(2 * pi * i / nu, h * j).S;
        id.push_back(m.add_vertex(K::Point_3(scale * S[0], scale * S[1], scale * S[2])));
      }
    for(int i = 0; i < nu; ++i)
      for(int j = 0; j + 1 < nv; ++j) {
        const int i1 = (i + 1) % nu;
        m.add_face(id[i * nv + j], id[i1 * nv + j], id[i1 * nv + j + 1]);
        m.add_face(id[i * nv + j], id[i1 * nv + j + 1], id[i * nv + j + 1]);
      }
    for(auto f : m.faces()) {
      const auto hf = m.halfedge(f);
      area[copy] += std::sqrt(CGAL::squared_area(m.point(m.source(hf)), m.point(m.target(hf)),
                                                 m.point(m.target(m.next(hf)))));
    }
    ASSERT_TRUE(CGAL::IO::write_OFF((dir / ("c" + std::to_string(copy) + ".off")).string(), m,
                                    CGAL::parameters::stream_precision(17)));
    const fs::path out = dir / ("s" + std::to_string(copy));
    const Cli_run r = run_cli("segment --mesh " + (dir / ("c" + std::to_string(copy) + ".off")).string() +
                              " --threads 1 --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json j = read_json(out / "summary.json");
    ASSERT_EQ(j["segmentation"]["per_level"][0]["clusters"].get<int>(), 2) << j["segmentation"].dump();
    double nodes = 0, a = 0;
    for(const auto& sg : j["segments"]) {
      nodes += sg["nodes"].get<double>();
      a += sg["area"].get<double>();
      EXPECT_EQ(sg["seed"]["at"].get<std::string>(), "v:" + std::to_string(sg["seed"]["vertex"].get<int>()));
    }
    EXPECT_EQ(nodes, double(nu * nv));
    EXPECT_NEAR(a, area[copy], 1e-9 * area[copy]);
    for(const auto& f : j["files"]) EXPECT_TRUE(fs::exists(out / f.get<std::string>())) << f;

    CGAL::Surface_mesh<K::Point_3> ply;
    std::ifstream in(out / "segments.ply", std::ios::binary);
    ASSERT_TRUE(CGAL::IO::read_PLY(in, ply));
    const auto label = ply.property_map<CGAL::Surface_mesh<K::Point_3>::Vertex_index, int>("v:label");
    ASSERT_TRUE(label.second) << "segments.ply has no vertex property 'label'";
    int below = -1, above = -1;
    for(auto v : ply.vertices()) {
      const double z = ply.point(v).z() / scale;
      const int l = label.first[v];
      if(z < CGAL::to_double(s.junction_begin()) - 2 * h) {
        if(below < 0) below = l;
        EXPECT_EQ(l, below) << "z = " << z;
      } else if(z > CGAL::to_double(s.junction_end()) + 2 * h) {
        if(above < 0) above = l;
        EXPECT_EQ(l, above) << "z = " << z;
      }
    }
    EXPECT_GE(below, 0);
    EXPECT_GE(above, 0);
    EXPECT_NE(below, above);
  }
  const Cli_run r = run_cli("match --a " + (dir / "s0").string() + " --b " + (dir / "s1").string() + " --out " +
                            (dir / "m").string());
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = read_json(dir / "m" / "summary.json");
  ASSERT_EQ(j["matches"].size(), 1u);
  EXPECT_EQ(j["matches"][0]["pairs"].size(), 2u);
  for(const auto& p : j["matches"][0]["pairs"]) EXPECT_EQ(p["a"], p["b"]);
  EXPECT_NEAR(j["matches"][0]["similarity"].get<double>(), 1.0, 1e-6);
  fs::remove_all(dir);
}

#else

TEST(CliMesh, NotBuilt) { GTEST_SKIP() << "the command line was not built (AG_CLI_EXECUTABLE undefined)"; }

#endif
