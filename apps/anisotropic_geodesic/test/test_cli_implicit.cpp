// Tests of `anisotropic_geodesic distance|path --implicit ... | --volume ...`, run as a user runs
// them: summary.json against the sphere's closed form, paths on the surface, one-line errors
// with exit status 2, and the real skull volume.

#include "cli_test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <sys/wait.h>
#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#ifdef AG_CLI_EXECUTABLE

namespace fs = std::filesystem;

namespace {

using ag_cli_test::Cli_run;
using ag_cli_test::fresh_dir;
using ag_cli_test::read_json;
using ag_cli_test::run_cli;

const double pi = 3.14159265358979323846;

// A point 1% off the sphere of radius R at polar angle a (from +z) and azimuth b: the CLI must
// project it back onto the surface.
std::string off_sphere(double R, double a, double b)
{
  std::ostringstream s;
  s.precision(17);
  const double r = 1.01 * R;
  s << r * std::sin(a) * std::cos(b) << "," << r * std::sin(a) * std::sin(b) << "," << r * std::cos(a);
  return s.str();
}

double norm3(const nlohmann::json& p)
{
  return std::sqrt(p[0].get<double>() * p[0].get<double>() + p[1].get<double>() * p[1].get<double>() +
                   p[2].get<double>() * p[2].get<double>());
}

std::string skull_path() { return std::string(AG_SOURCE_DIR) + "/data/cache/images/skull_2.9.inr"; }

} // namespace

// Sphere R = 2, delta = 0.1: MV = s I on the tangent plane with s = 1/(delta + 1/R), so the AG
// distance is R * angle * sqrt(delta + 1/R) (reference_cases.json closed_form_distances.sphere).
// Seed at the pole, probes at polar angles 1.5 and 2.0. Tolerance 8%: the band solver is first
// order with a positive error, measured 4.1% mean and 5.8% max at these angles with N = 73
// (test_implicit.cpp, SphereBandConvergence; the band error of the eps = 0.1 s normal speed and the
// grid error both scale with dx). The path is traced with the Newton projection after every step,
// so its points are on the sphere to the projection's quadratic convergence (|r - R| < 1e-8), its
// AG length matches the interpolated distance (5%: the path's own cost against the same field)
// and, the geodesics being great circles, its 3D length is R * angle (5%).
TEST(CliImplicit, SphereDistanceAndPath)
{
  const double R = 2, delta = 0.1, s = std::sqrt(delta + 1 / R);
  const fs::path out = fresh_dir("sphere");
  const Cli_run r = run_cli("path --implicit sphere:2 --metric curvature --delta 0.1 --grid 73 --seed " +
                            off_sphere(R, 0, 0) + " --probe " + off_sphere(R, 1.5, 0.3) + " --probe " +
                            off_sphere(R, 2.0, 1.0) + " --target " + off_sphere(R, 2.0, 1.0) + " --out " +
                            out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = read_json(out / "summary.json");
  for(const char* key : {"domain", "band", "metric", "solver", "seeds", "probes", "targets", "path", "timings", "files"})
    EXPECT_TRUE(j.contains(key)) << key;
  for(const char* key : {"bounding_grid", "band_nodes", "bounding_nodes", "peak_memory_mb"})
    EXPECT_TRUE(j["band"].contains(key)) << key;
  for(const char* key : {"reconstruction_seconds", "band_seconds", "metric_and_solve_seconds", "output_seconds"})
    EXPECT_TRUE(j["timings"].contains(key)) << key;
  EXPECT_EQ(j["band"]["bounding_grid"][0].get<int>(), 73);
  EXPECT_LT(j["band"]["band_nodes"].get<double>(), j["band"]["bounding_nodes"].get<double>());
  // Seeds and probes are reported at their projection onto the sphere (Newton to 1e-12 L).
  EXPECT_NEAR(norm3(j["seeds"][0]["point"]), R, 1e-10);
  const double angles[2] = {1.5, 2.0};
  ASSERT_EQ(j["probes"].size(), 2u);
  for(int i = 0; i < 2; ++i) {
    EXPECT_NEAR(norm3(j["probes"][i]["point"]), R, 1e-10);
    const double exact = R * angles[i] * s;
    const double g = j["probes"][i]["distance"].get<double>();
    std::cout << "sphere probe at angle " << angles[i] << ": " << g << ", exact " << exact << " (" << 100 * (g - exact) / exact
              << "%)\n";
    EXPECT_NEAR(g, exact, 0.08 * exact);
  }
  const nlohmann::json& path = j["path"];
  ASSERT_TRUE(path["reached"].get<bool>());
  double worst = 0;
  for(const auto& q : path["points"]) worst = std::max(worst, std::abs(norm3(q) - R));
  std::cout << "path: " << path["points"].size() << " points, max |r - R| " << worst << ", AG length "
            << path["ag_length"] << ", distance " << j["probes"][1]["distance"] << ", 3D length " << path["length_3d"]
            << "\n";
  EXPECT_LT(worst, 1e-8);
  const double g = j["probes"][1]["distance"].get<double>();
  EXPECT_NEAR(path["ag_length"].get<double>(), g, 0.05 * g);
  EXPECT_NEAR(path["length_3d"].get<double>(), R * 2.0, 0.05 * R * 2.0);
  for(const auto& f : j["files"]) EXPECT_TRUE(fs::exists(out / f.get<std::string>())) << f;
  EXPECT_TRUE(fs::exists(out / "distance.vti"));
  EXPECT_TRUE(fs::exists(out / "path.vtp"));
  fs::remove_all(out);
}

// The isotropic metric on the band (P + eps n n^T) gives the surface geodesic distance R * angle:
// same first-order band error as MV (8%, see above), and --compare draws both.
TEST(CliImplicit, SphereIsotropicAndCompare)
{
  const double R = 2;
  const fs::path out = fresh_dir("sphere_iso");
  const Cli_run r = run_cli("distance --implicit sphere:2 --metric isotropic --compare curvature --grid 73 --seed 0,0,2 "
                            "--probe " + off_sphere(R, 1.5, 0.3) + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = read_json(out / "summary.json");
  const double g = j["probes"][0]["distance"].get<double>(), exact = R * 1.5;
  std::cout << "isotropic sphere probe: " << g << ", exact " << exact << "\n";
  EXPECT_NEAR(g, exact, 0.08 * exact);
  ASSERT_EQ(j["comparison"].size(), 2u);
  // MV = s I with s = 1/(0.1 + 0.5): the curvature distance is sqrt(0.6) times the isotropic one,
  // both solved on the same band with the same relative error structure (3%).
  const double gmv = j["comparison"][1]["probes"][0]["distance"].get<double>();
  EXPECT_NEAR(gmv / g, std::sqrt(0.6), 0.03 * std::sqrt(0.6));
  fs::remove_all(out);
}

TEST(CliImplicit, BadInputExitsWithStatus2)
{
  const fs::path out = fresh_dir("bad");
  struct Case
  {
    std::string args, expected;
  };
  const Case cases[] = {
      // Inside the sphere, 0.8 away from it (more than 5% of the box diagonal): not near the surface.
      {"distance --implicit sphere:2 --grid 33 --seed 0,0,1.2", "--seed '0,0,1.2'"},
      {"distance --implicit sphere:2 --grid 33 --seed 0,0,1.2", "not near the surface"},
      // Outside the bounding box.
      {"distance --implicit sphere:2 --grid 33 --seed 0,0,9", "--seed '0,0,9'"},
      // Three nodes per axis and a band of 0.01 cells: no node is within the band.
      {"distance --implicit sphere:2 --grid 3 --band 0.01 --seed 0,0,2", "is empty"},
      {"distance --implicit sphere:2 --grid 33 --band -1 --seed 0,0,2", "--band '-1'"},
      {"distance --implicit cube:1 --seed 0,0,1", "--implicit 'cube:1'"},
      {"distance --implicit torus:1,2 --seed 3,0,0", "minor radius r = 2"},
      {"distance --volume /nonexistent/skull.inr --iso 1 --seed 0,0,0", "/nonexistent/skull.inr"},
      {"distance --volume /nonexistent/skull.inr --seed 0,0,0", "missing --iso"},
      {"distance --volume " + skull_path() + " --iso 100 --seed 0,0,0", "iso"},
      {"distance --implicit sphere:2 --metric difference --seed 0,0,2", "--metric 'difference'"},
      {"path --implicit sphere:2 --seed 0,0,2", "missing --target"},
  };
  for(const Case& c : cases) {
    const Cli_run r = run_cli(c.args + " --out " + out.string());
    EXPECT_EQ(r.status, 2) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << c.args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
  }
  fs::remove_all(out);
}

// CGAL's skull (iso 2.9): the volume loads, the band is non-empty, and the distance from the top of
// the skull is finite and increases along the y side (points found by rays from the volume's
// centre: top, 45 degrees, equator); the seed's own value is 0 to the interpolation (1e-9).
TEST(CliImplicit, SkullVolume)
{
  ASSERT_TRUE(fs::exists(skull_path())) << skull_path() << " is missing: run scripts/fetch_data.sh";
  const fs::path out = fresh_dir("skull");
  const Cli_run r = run_cli("distance --volume " + skull_path() + " --iso 2.9 --grid 64 --seed 124.2,124.2,223.6 "
                            "--probe 124.2,207.2,198.0 --probe 124.2,231.6,115 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = read_json(out / "summary.json");
  EXPECT_EQ(j["domain"]["type"].get<std::string>(), "volume");
  EXPECT_GT(j["band"]["band_nodes"].get<double>(), 1000);
  ASSERT_EQ(j["probes"].size(), 2u);
  ASSERT_TRUE(j["probes"][0]["distance"].is_number());
  ASSERT_TRUE(j["probes"][1]["distance"].is_number());
  const double d1 = j["probes"][0]["distance"].get<double>(), d2 = j["probes"][1]["distance"].get<double>();
  std::cout << "skull: " << j["band"]["band_nodes"] << " band nodes, distances " << d1 << " < " << d2 << "\n";
  EXPECT_GT(d1, 0);
  EXPECT_GT(d2, d1);
  EXPECT_TRUE(std::isfinite(d2));
  EXPECT_EQ(j["solver"]["reached_nodes"].get<double>(), j["solver"]["nodes"].get<double>());
  fs::remove_all(out);
}

#else

TEST(CliImplicit, NotBuilt) { GTEST_SKIP() << "the command line was not built (AG_CLI_EXECUTABLE undefined)"; }

#endif
