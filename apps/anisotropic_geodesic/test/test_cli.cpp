// Tests of the command line `anisotropic_geodesic`, run as a user runs it: exit status, the
// one-line errors, and summary.json checked against the closed form of a constant tensor.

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

} // namespace

// R(30 deg) diag(1, 0.1) R^T of reference_cases.json (closed_form_distances.plane_constant_2d):
// g(0.7, -0.4) = 2.239393672 from a seed at the origin.
TEST(Cli, Distance2dMatchesClosedForm)
{
  const fs::path out = fresh_dir("d2");
  const Cli_run r = run_cli("distance --plane --metric constant:m11=0.775,m12=0.3897114317,m22=0.325 --grid 201x201 "
                        "--seed 0,0 --probe 0.7,-0.4 --probe 0,1 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = read_json(out / "summary.json");
  for(const char* key : {"domain", "grid", "metric", "solver", "probes", "files", "seeds"})
    EXPECT_TRUE(j.contains(key)) << key;
  for(const char* key : {"stencil", "threads", "iterations", "node_updates", "seconds"})
    EXPECT_TRUE(j["solver"].contains(key)) << key;
  EXPECT_EQ(j["solver"]["stencil"].get<std::string>(), "16");
  ASSERT_EQ(j["probes"].size(), 2u);
  // First-order scheme at h = 0.01 with a point source: 1% relative (the default stencil's
  // error at this resolution is about 0.3%).
  EXPECT_NEAR(j["probes"][0]["distance"].get<double>(), 2.239393672, 0.01 * 2.239393672);
  EXPECT_NEAR(j["probes"][1]["distance"].get<double>(), 2.783882181, 0.01 * 2.783882181);
  for(const auto& f : j["files"])
    EXPECT_TRUE(fs::exists(out / f.get<std::string>())) << f;
  EXPECT_TRUE(fs::exists(out / "distance.vti"));
  fs::remove_all(out);
}

// The same case with the Selling stencil: --order 2 picks it, the summary records it, and the
// second-order solution with source factoring is within 0.1% (measured 0.01%). First-order Selling
// is allowed 2%: measured 1.03% at h = 0.01 with this point source (the 16-stencil's 3 more
// directions give it 0.3%).
TEST(Cli, SellingOrderTwoMatchesClosedForm)
{
  const fs::path out = fresh_dir("d2s");
  for(const std::string order : {"1", "2"}) {
    const Cli_run r = run_cli("distance --plane --metric constant:m11=0.775,m12=0.3897114317,m22=0.325 --grid 201x201 "
                              "--seed 0,0 --probe 0.7,-0.4 --probe 0,1 --order " + order +
                              (order == "1" ? " --stencil selling" : "") + " --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json j = read_json(out / "summary.json");
    EXPECT_EQ(j["solver"]["stencil"].get<std::string>(), "selling");
    EXPECT_EQ(j["solver"]["order"].get<int>(), order == "1" ? 1 : 2);
    const double tol = order == "1" ? 0.02 : 0.001;
    EXPECT_NEAR(j["probes"][0]["distance"].get<double>(), 2.239393672, tol * 2.239393672) << order;
    EXPECT_NEAR(j["probes"][1]["distance"].get<double>(), 2.783882181, tol * 2.783882181) << order;
  }
  // Bad combinations: one line naming the argument.
  for(const std::string args : {"--order 3", "--order 2 --stencil 16", "--factoring maybe"}) {
    const Cli_run r = run_cli("distance --plane --grid 11x11 --seed 0,0 " + args + " --out " + out.string());
    EXPECT_NE(r.status, 0) << args;
    EXPECT_NE(r.err.find(args.substr(2, args.find(' ') - 2)), std::string::npos) << args << "\n" << r.err;
  }
  fs::remove_all(out);
}

// Rx(20) Rz(30) diag(1, 0.3, 0.1) of reference_cases.json (space_constant_3d):
// g(0.5, 0.5, 0.5) = 1.330707794.
TEST(Cli, Distance3dMatchesClosedForm)
{
  const fs::path out = fresh_dir("d3");
  const Cli_run r = run_cli("distance --plane --grid 41x41x41 --metric constant:m11=0.825,m12=0.2848291885,"
                        "m13=0.1036693465,m22=0.4311333331,m23=0.1205226768,m33=0.1438666669 "
                        "--seed 0,0,0 --probe 0.5,0.5,0.5 --threads 2 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = read_json(out / "summary.json");
  // h = 0.05, 26 neighbours, point source: 3% relative.
  EXPECT_NEAR(j["probes"][0]["distance"].get<double>(), 1.330707794, 0.03 * 1.330707794);
  EXPECT_EQ(j["solver"]["threads"].get<int>(), 2);
  fs::remove_all(out);
}

// Bad arguments: exit status non-zero and one line naming the argument and the bad value.
TEST(Cli, BadArgumentsGiveOneLineErrors)
{
  const fs::path out = fresh_dir("bad");
  const std::string o = " --out " + out.string();
  struct Case
  {
    std::string args, expected;
  };
  const Case cases[] = {
      {"distance --plane --grid 1x10 --seed 0,0" + o, "--grid"},
      {"distance --plane --grid 11xq --seed 0,0" + o, "11xq"},
      {"distance --plane --grid 11x11 --seed 0,nan" + o, "nan"},
      {"distance --plane --grid 11x11 --seed 2,0" + o, "outside"},
      {"distance --plane --grid 11x11 --seed 0,0,0" + o, "--seed"},
      {"distance --plane --grid 11x11 --seed 0,0 --metric constant:m11=1,m12=2,m22=1" + o, "positive definite"},
      {"distance --plane --grid 11x11 --seed 0,0 --stencil 7" + o, "7"},
      {"distance --plane --seed 0,0" + o, "--grid"},
      {"frobnicate", "frobnicate"},
  };
  for(const Case& c : cases) {
    const Cli_run r = run_cli(c.args);
    EXPECT_NE(r.status, 0) << c.args;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find("error"), std::string::npos) << r.err;
    // One line: a single newline, at the end.
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  // The metric and seeds are checked before the output folder is made.
  EXPECT_FALSE(fs::exists(out));
}

// ---------------------------------------------------------------- parametric surfaces

// `curvature` prints exact geometry: the sphere of radius 2 is umbilic with k = 1/2 (outward
// normal) and MC = G^-1 / (delta + 1/R) in parameter coordinates (reference values, rel 1e-8).
TEST(Cli, CurvatureOfTheSphereIsExact)
{
  const fs::path out = fresh_dir("curv");
  const Cli_run r = run_cli("curvature --surface sphere:2 --at 1.047197551,0.6283185307 --delta 0.1 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json c = read_json(out / "summary.json")["curvature"];
  EXPECT_NEAR(c["k1"].get<double>(), 0.5, 1e-12);
  EXPECT_NEAR(c["k2"].get<double>(), 0.5, 1e-12);
  EXPECT_NEAR(c["gaussian_curvature"].get<double>(), 0.25, 1e-12);
  EXPECT_NEAR(c["point"][0].get<double>(), 1.401258538, 1e-8);
  // G = diag(4, 3) here, so MC_uv = diag(1/4, 1/3) / 0.6.
  EXPECT_NEAR(c["MC"]["uv"][0][0].get<double>(), 0.25 / 0.6, 1e-8);
  EXPECT_NEAR(c["MC"]["uv"][1][1].get<double>(), 1.0 / 3 / 0.6, 1e-8);
  EXPECT_NEAR(c["MC"]["uv"][0][1].get<double>(), 0.0, 1e-12);
  // A sphere has no curvature differences: MDC = I / delta_DC on the tangent plane.
  EXPECT_NEAR(c["MDC"]["tangent"][0][0].get<double>() + c["MDC"]["tangent"][1][1].get<double>() +
                  c["MDC"]["tangent"][2][2].get<double>(), 2 / 0.1, 1e-6);
  fs::remove_all(out);
}

// `path` on the cylinder r = 1.5: the distance at the target and the path's own AG length match
// the closed form sqrt(s^2 (delta + 1/r) + z^2 delta) = 2.087167195 (first order, 192 cells per
// turn: 1%), the 3D length is that of the helix (2.5596, 1%), and summary.json gives 3D points.
TEST(Cli, PathOnTheCylinderIsTheHelix)
{
  const fs::path out = fresh_dir("helix");
  const Cli_run r = run_cli("path --surface cylinder:1.5,3 --grid 192x121 --metric curvature --delta 0.1 "
                            "--seed 0,1 --target 1.570796327,2 --probe 1.570796327,2 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = read_json(out / "summary.json");
  const double exact = 2.087167195;
  EXPECT_NEAR(j["probes"][0]["distance"].get<double>(), exact, 0.01 * exact);
  ASSERT_TRUE(j["path"]["reached"].get<bool>());
  EXPECT_NEAR(j["path"]["ag_length"].get<double>(), exact, 0.01 * exact);
  EXPECT_NEAR(j["path"]["length_3d"].get<double>(), 2.559619596, 0.01 * 2.559619596);
  // Seeds, targets and probes report the 3D point: (r cos u, r sin u, z).
  EXPECT_NEAR(j["seeds"][0]["point"][0].get<double>(), 1.5, 1e-12);
  EXPECT_NEAR(j["targets"][0]["point"][1].get<double>(), 1.5, 1e-9);
  EXPECT_NEAR(j["targets"][0]["point"][2].get<double>(), 2.0, 1e-12);
  const auto& last = j["path"]["points"].back();
  EXPECT_NEAR(last[0].get<double>(), 1.5, 1e-9);   // ends at the seed
  EXPECT_NEAR(last[2].get<double>(), 1.0, 1e-9);
  for(const char* f : {"path.vtp", "surface.ply", "distance.vti"}) EXPECT_TRUE(fs::exists(out / f)) << f;
  fs::remove_all(out);
}

// Bad surface input: one line naming the value, exit status 2.
TEST(Cli, BadSurfaceInputIsReported)
{
  const fs::path out = fresh_dir("badsurf");
  Cli_run r = run_cli("distance --surface cylinder:1,2 --seed 0,2.5 --out " + out.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("2.5"), std::string::npos) << r.err;
  r = run_cli("distance --surface torus:2,0 --seed 0,0 --out " + out.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("r"), std::string::npos) << r.err;
  r = run_cli("distance --surface torus --delta nan --seed 0,0 --out " + out.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("nan"), std::string::npos) << r.err;
  r = run_cli("distance --surface klein-bottle --seed 0,0 --out " + out.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("klein-bottle"), std::string::npos) << r.err;
  r = run_cli("distance --surface sphere --grid 16x31 --seed 1,1 --out " + out.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("even"), std::string::npos) << r.err;
  fs::remove_all(out);
}

#else
TEST(Cli, NotBuilt) { GTEST_SKIP() << "the command line is not part of this build"; }
#endif
