// Tests of `anisotropic_geodesic segment` and `match`, run as a user runs them: summary.json
// checked against closed forms (surface areas) and against the invariances of the signatures,
// thread-count independence, and the one-line errors.

#include "cli_test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#ifdef AG_CLI_EXECUTABLE

namespace fs = std::filesystem;

namespace {

const double pi = 3.14159265358979323846;

using ag_cli_test::Cli_run;
using ag_cli_test::fresh_dir;
using ag_cli_test::read_json;
using ag_cli_test::run_cli;

// The segments of `level`.
std::vector<nlohmann::json> level_segments(const nlohmann::json& j, int level)
{
  std::vector<nlohmann::json> s;
  for(const auto& x : j["segments"])
    if(x["level"].get<int>() == level) s.push_back(x);
  return s;
}

} // namespace

// The clusters partition the grid: node counts add up to the grid's nodes and areas to the
// torus area 4 pi^2 R r. The node areas are the trapezoidal rule on a periodic grid, which is
// spectrally accurate for the smooth torus: 1e-9 relative is rounding with margin.
TEST(CliSegment, TorusClustersPartitionTheSurface)
{
  const fs::path out = fresh_dir("torus");
  const Cli_run r = run_cli("segment --surface torus:2,1 --grid 64x32 --levels 2 --threads 1 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = read_json(out / "summary.json");
  for(const char* key : {"domain", "grid", "metric", "segmentation", "segments", "files"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["segmentation"]["levels"].get<int>(), 2);
  const double nodes = j["grid"]["nodes"].get<double>();
  for(int level = 0; level < 2; ++level) {
    const auto segs = level_segments(j, level);
    ASSERT_FALSE(segs.empty());
    double n = 0, area = 0;
    for(const auto& s : segs) {
      n += s["nodes"].get<double>();
      area += s["area"].get<double>();
      for(const char* key : {"label", "parent", "seed", "epsilon", "nodes", "area", "signature"})
        EXPECT_TRUE(s.contains(key)) << key;
      EXPECT_EQ(s["seed"]["point"].size(), 3u);
      const auto& ev = s["signature"]["eigenvalues"];
      ASSERT_EQ(ev.size(), 4u);
      for(int k = 0; k < 3; ++k) EXPECT_GE(ev[k].get<double>(), ev[k + 1].get<double>());  // sorted, largest first
      EXPECT_GE(ev[3].get<double>(), 0.0);
    }
    EXPECT_EQ(n, nodes) << "level " << level;
    EXPECT_NEAR(area, 4 * pi * pi * 2 * 1, 1e-9 * 4 * pi * pi * 2) << "level " << level;
  }
  // Level 1 refines level 0: at least as many clusters, each with a parent of level 0.
  EXPECT_GE(level_segments(j, 1).size(), level_segments(j, 0).size());
  for(const auto& s : level_segments(j, 1)) {
    EXPECT_GE(s["parent"].get<int>(), 0);
    EXPECT_LT(s["parent"].get<std::size_t>(), level_segments(j, 0).size());
  }
  for(const auto& f : j["files"]) EXPECT_TRUE(fs::exists(out / f.get<std::string>())) << f;
  fs::remove_all(out);
}

// The result is a pure function of the input: the same segments for 1 and 2 threads.
TEST(CliSegment, SameSegmentsForAnyThreadCount)
{
  const fs::path a = fresh_dir("t1"), b = fresh_dir("t2");
  const std::string common = "segment --surface compound-cylinder --grid 40x60 --levels 2 --out ";
  ASSERT_EQ(run_cli(common + a.string() + " --threads 1").status, 0);
  ASSERT_EQ(run_cli(common + b.string() + " --threads 2").status, 0);
  EXPECT_EQ(read_json(a / "summary.json")["segments"], read_json(b / "summary.json")["segments"]);
  fs::remove_all(a);
  fs::remove_all(b);
}

// Uniform scaling: with normalised differences and delta relative to the size, the torus (2, 1)
// and the torus (4, 2) on the same grid have the same differences at every node, so the same
// clusters and signatures (similarity 1 up to rounding, 1e-6 is generous); the face-like surface
// is a different shape and must score lower.
TEST(CliSegment, MatchFindsTheScaledCopy)
{
  const fs::path a = fresh_dir("ma"), b = fresh_dir("mb"), c = fresh_dir("mc"), m = fresh_dir("mm");
  const std::string opts = " --grid 64x32 --delta-relative 0.5 --threads 1 --out ";
  ASSERT_EQ(run_cli("segment --surface torus:2,1" + opts + a.string()).status, 0);
  ASSERT_EQ(run_cli("segment --surface torus:4,2" + opts + b.string()).status, 0);
  ASSERT_EQ(run_cli("segment --surface face --grid 50x50 --delta-relative 0.5 --threads 1 --out " + c.string()).status, 0);
  const Cli_run r = run_cli("match --a " + a.string() + " --b " + b.string() + " --b " + c.string() + " --out " + m.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = read_json(m / "summary.json");
  ASSERT_EQ(j["matches"].size(), 2u);
  const auto& scaled = j["matches"][0];
  EXPECT_EQ(scaled["pairs"].size(), j["a"]["clusters"].get<std::size_t>());
  EXPECT_NEAR(scaled["similarity"].get<double>(), 1.0, 1e-6);
  for(const auto& p : scaled["pairs"]) EXPECT_EQ(p["a"], p["b"]);  // cluster to cluster
  EXPECT_LT(j["matches"][1]["similarity"].get<double>(), scaled["similarity"].get<double>() - 0.01);
  for(const auto& f : j["files"]) EXPECT_TRUE(fs::exists(m / f.get<std::string>())) << f;
  for(const auto& d : {a, b, c, m}) fs::remove_all(d);
}

// --metric isotropic|curvature drive the waves (paper Fig. 6 a, b), both with seeds in
// increasing |K|. On the cylinder r = 1, h = 2 |K| = 0 everywhere, so the first seed is node 0,
// (theta, z) = (0, 0), and its radius is half its largest distance (per-seed default), to the
// opposite end point (pi, 2): isotropic sqrt(pi^2 + 2^2) / 2 = 1.862, MC (delta = 0.1)
// sqrt((delta + 1) pi^2 + delta 2^2) / 2 = 1.678 (closed forms on the developed cylinder; first
// order on 128 x 41 nodes: 2%).
TEST(CliSegment, IsotropicAndCurvatureMetricsOnTheCylinder)
{
  const double pi = 3.14159265358979323846;
  const double expected[2] = {std::sqrt(pi * pi + 4) / 2, std::sqrt(1.1 * pi * pi + 0.4) / 2};
  const char* metrics[2] = {"isotropic", "curvature"};
  for(int k = 0; k < 2; ++k) {
    const fs::path out = fresh_dir(std::string("cyl_") + metrics[k]);
    const Cli_run r = run_cli(std::string("segment --surface cylinder:1,2 --grid 128x41 --delta 0.1 --metric ") +
                              metrics[k] + " --threads 1 --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json j = read_json(out / "summary.json");
    EXPECT_EQ(j["metric"]["type"].get<std::string>(), metrics[k]);
    EXPECT_NE(j["segmentation"]["seed_order"].get<std::string>().find("|K|"), std::string::npos);
    const auto segs = level_segments(j, 0);
    ASSERT_GE(segs.size(), 2u);
    EXPECT_NEAR(segs[0]["seed"]["point"][0].get<double>(), 1.0, 1e-12);
    EXPECT_NEAR(segs[0]["seed"]["point"][2].get<double>(), 0.0, 1e-12);
    EXPECT_NEAR(segs[0]["epsilon"].get<double>(), expected[k], 0.02 * expected[k]) << metrics[k];
    fs::remove_all(out);
  }
}

// The same on a triangle mesh: a cylinder tube r = 1, h = 4 (64 x 33 vertices), isotropic. Every
// seed's radius is half its eccentricity, which lies between sqrt(pi^2 + 2^2) (from the middle
// height) and sqrt(pi^2 + 4^2) (from an end) on the developed cylinder: radii in
// [1.862, 2.543], with 5% for the first-order mesh scheme.
TEST(CliSegment, IsotropicMetricOnACylinderMesh)
{
  const double pi = 3.14159265358979323846;
  const fs::path dir = fresh_dir("cylmesh");
  fs::create_directories(dir);
  {
    std::ofstream f(dir / "tube.off");
    const int n = 64, m = 33;
    f << "OFF\n" << n * m << " " << 2 * n * (m - 1) << " 0\n";
    f.precision(17);
    for(int j = 0; j < m; ++j)
      for(int i = 0; i < n; ++i)
        f << std::cos(2 * pi * i / n) << " " << std::sin(2 * pi * i / n) << " " << 4.0 * j / (m - 1) << "\n";
    for(int j = 0; j + 1 < m; ++j)
      for(int i = 0; i < n; ++i) {
        const int a = j * n + i, b = j * n + (i + 1) % n, c = a + n, d = b + n;
        f << "3 " << a << " " << b << " " << d << "\n3 " << a << " " << d << " " << c << "\n";
      }
  }
  const fs::path out = dir / "out";
  const Cli_run r = run_cli("segment --mesh " + (dir / "tube.off").string() + " --metric isotropic --threads 1 --out " +
                            out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = read_json(out / "summary.json");
  EXPECT_EQ(j["metric"]["type"].get<std::string>(), "isotropic");
  const auto segs = level_segments(j, 0);
  ASSERT_GE(segs.size(), 2u);
  double nodes = 0;
  for(const auto& s : segs) {
    nodes += s["nodes"].get<double>();
    EXPECT_GE(s["epsilon"].get<double>(), 0.95 * std::sqrt(pi * pi + 4) / 2);
    EXPECT_LE(s["epsilon"].get<double>(), 1.05 * std::sqrt(pi * pi + 16) / 2);
  }
  EXPECT_EQ(nodes, 64 * 33);
  fs::remove_all(dir);
}

// Partial matching: the torus (2, 1) against the torus (4, 2) and the face. The scaled copy has the
// same clusters (distances ~1e-6), all kept below the default --max-distance 0.15; the face's
// clusters differ from the torus's, so a small D keeps fewer of its pairs and reports the rest
// unmatched on both sides (pairs + unmatched = clusters), and D = 1 pairs min(n, m) of them as the
// plain assignment does. matches.txt says the same in words.
TEST(CliSegment, MatchMaxDistanceKeepsOnlyClosePairs)
{
  const fs::path a = fresh_dir("pa"), b = fresh_dir("pb"), c = fresh_dir("pc"), m = fresh_dir("pm"), m1 = fresh_dir("pm1");
  const std::string opts = " --grid 64x32 --delta-relative 0.5 --threads 1 --out ";
  ASSERT_EQ(run_cli("segment --surface torus:2,1" + opts + a.string()).status, 0);
  ASSERT_EQ(run_cli("segment --surface torus:4,2" + opts + b.string()).status, 0);
  ASSERT_EQ(run_cli("segment --surface face --grid 50x50 --delta-relative 0.5 --threads 1 --out " + c.string()).status, 0);
  Cli_run r = run_cli("match --a " + a.string() + " --b " + b.string() + " --b " + c.string() + " --out " + m.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = read_json(m / "summary.json");
  EXPECT_EQ(j["max_distance"].get<double>(), 0.15);
  const std::size_t na = j["a"]["clusters"].get<std::size_t>();
  const auto& scaled = j["matches"][0];
  EXPECT_EQ(scaled["pairs"].size(), na);
  EXPECT_TRUE(scaled["unmatched_a"].empty());
  const auto& face = j["matches"][1];
  for(const auto& p : face["pairs"]) EXPECT_LT(p["distance"].get<double>(), 0.15);
  EXPECT_EQ(face["pairs"].size() + face["unmatched_a"].size(), na);
  r = run_cli("match --a " + a.string() + " --b " + c.string() + " --max-distance 1 --out " + m1.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json all = read_json(m1 / "summary.json");
  const std::size_t nc = all["matches"][0]["pairs"].size() + all["matches"][0]["unmatched_b"].size();
  EXPECT_EQ(all["matches"][0]["pairs"].size(), std::min(na, nc));
  EXPECT_GT(all["matches"][0]["pairs"].size(), face["pairs"].size()) << "the face shares no part with the torus";
  std::ifstream text(m / "matches.txt");
  std::stringstream t;
  t << text.rdbuf();
  EXPECT_NE(t.str().find("unmatched in A:"), std::string::npos);
  EXPECT_NE(t.str().find("unmatched in B:"), std::string::npos);
  // The picture of each B: matched pairs in one colour on both shapes.
  if(!j["matches"][0]["picture"].is_null()) EXPECT_TRUE(fs::exists(m / j["matches"][0]["picture"].get<std::string>()));
  EXPECT_EQ(run_cli("match --a " + a.string() + " --b " + b.string() + " --max-distance 0 --out " + m.string()).status, 2);
  EXPECT_EQ(run_cli("match --a " + a.string() + " --b " + b.string() + " --max-distance 1.5 --out " + m.string()).status, 2);
  for(const auto& d : {a, b, c, m, m1}) fs::remove_all(d);
}

TEST(CliSegment, BadArgumentsGiveOneLineErrors)
{
  const fs::path out = fresh_dir("bad");
  auto expect_error = [&](const std::string& args, const std::string& what) {
    const Cli_run r = run_cli(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_NE(r.err.find(what), std::string::npos) << args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  };
  expect_error("segment --surface torus --metric geodesic --out " + out.string(), "--metric");
  expect_error("segment --surface torus --epsilon 1 --epsilon 2 --out " + out.string(), "must decrease");
  expect_error("segment --surface torus --epsilon -1 --out " + out.string(), "--epsilon");
  expect_error("segment --surface torus --fraction 1.5 --out " + out.string(), "--fraction");
  expect_error("segment --surface torus --levels 0 --out " + out.string(), "number of levels 0");
  expect_error("segment --out " + out.string(), "--surface");
  expect_error("segment --mesh /nonexistent/mesh.off --out " + out.string(), "--mesh");
  expect_error("segment --mesh /nonexistent/mesh.off --surface torus --out " + out.string(), "exclude each other");
  expect_error("segment --surface torus --subdivide 1 --out " + out.string(), "--subdivide");
  expect_error("match --a /nonexistent/folder --b /nonexistent/other --out " + out.string(), "--a");
  // A distance run has no segments.
  const fs::path d = fresh_dir("dist");
  ASSERT_EQ(run_cli("distance --surface torus --grid 20x10 --seed 0,0 --out " + d.string()).status, 0);
  expect_error("match --a " + d.string() + " --b " + d.string() + " --out " + out.string(), "has no segments");
  fs::remove_all(d);
  fs::remove_all(out);
}

#else

TEST(CliSegment, NotBuilt) { GTEST_SKIP() << "the command line is not built in this configuration"; }

#endif
