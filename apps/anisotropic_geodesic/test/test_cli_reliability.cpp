// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// The command line's convention on bad, huge and unusual input (issue 22), one test per class:
// exit status 2 for bad arguments and input, 3 for a resource limit, exactly one line on stderr
// naming the option, file or key; options that do not apply to the domain are errors; valid
// input that was refused (ellipsoid, rings) now runs. Every run is the program as a user runs it.

#include "cli_test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#ifdef AG_CLI_EXECUTABLE

namespace {

namespace fs = std::filesystem;
using ag_cli_test::Cli_run;
using ag_cli_test::fresh_dir;
using ag_cli_test::run_cli;

// One line on stderr, containing `what`, and the status `status`.
void expect_error(const Cli_run& r, int status, const std::string& what)
{
  EXPECT_EQ(r.status, status) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(what), std::string::npos) << "expected '" << what << "' in: " << r.err;
}

fs::path write_file(const fs::path& dir, const std::string& name, const std::string& bytes)
{
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
  return p;
}

// A summary as `segment` writes it, with one segment whose fields are `segment`.
std::string summary_with(const std::string& segment)
{
  return R"({"segmentation":{"levels":1},"segments":[)" + segment + "]}";
}

const std::string good_segment =
    R"({"level":0,"label":0,"nodes":10,"area":1.5,"signature":{"eigenvalues":[4,3,2,1],"mean":[0,0,0,0]}})";

} // namespace

// ---------------------------------------------------------------- crashes (stage 1)

TEST(Cli_reliability, match_reads_summaries_through_checked_access)
{
  const fs::path d = fresh_dir("rel_match");
  const fs::path good = write_file(d, "good.json", summary_with(good_segment));
  const fs::path out = d / "out";
  auto match = [&](const std::string& json) {
    return run_cli("match --a " + write_file(d, "a.json", json).string() + " --b " + good.string() + " --out " + out.string());
  };
  // These segfaulted (unchecked operator[] on a missing key) or matched at distance 0.
  expect_error(match(summary_with("{}")), 2, "key 'segments[0].level' is missing");
  std::string no_signature = good_segment;
  no_signature.erase(no_signature.find(",\"signature\""), std::string::npos);
  expect_error(match(summary_with(no_signature + "}")), 2, "key 'segments[0].signature' is missing");
  std::string negative = good_segment;
  negative.replace(negative.find("[4,3"), 4, "[-4,3");
  expect_error(match(summary_with(negative)), 2, "key 'segments[0].signature.eigenvalues[0]' = -4 is negative");
  std::string nodes = good_segment;
  nodes.replace(nodes.find("\"nodes\":10"), 10, "\"nodes\":-3");
  expect_error(match(summary_with(nodes)), 2, "key 'segments[0].nodes' = -3 is not between 0");
  expect_error(match(R"({"segmentation":{"levels":"one"},"segments":[]})"), 2, "key 'segmentation.levels' is not an integer");
  expect_error(match(R"({"segmentation":[],"segments":[]})"), 2, "key 'segmentation' is not an object");
  std::string text = good_segment;
  text.replace(text.find("\"area\":1.5"), 10, "\"area\":\"x\"");
  expect_error(match(summary_with(text)), 2, "key 'segments[0].area' is not a number");
  expect_error(match(summary_with(good_segment + "," + good_segment)), 2, "repeats a label");
  // The good summary against itself matches at distance 0 with similarity 1.
  const Cli_run ok = run_cli("match --a " + good.string() + " --b " + good.string() + " --out " + out.string());
  EXPECT_EQ(ok.status, 0) << ok.err;
  EXPECT_EQ(ok.err, "");
  fs::remove_all(d);
}

TEST(Cli_reliability, mesh_indices_out_of_range_are_errors_not_crashes)
{
  const fs::path d = fresh_dir("rel_mesh");
  const fs::path out = d / "out";
  const std::string tail = " --seed v:0 --out " + out.string();
  // Index 0 in OBJ and one past the end in OBJ / PLY segfaulted inside CGAL 5.5's reader.
  expect_error(run_cli("distance --mesh " + write_file(d, "zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n").string() + tail),
               2, "line 4: vertex index 0 is invalid (OBJ indices start at 1)");
  expect_error(run_cli("distance --mesh " + write_file(d, "past.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n").string() + tail),
               2, "vertex index 4 is out of range");
  expect_error(run_cli("distance --mesh " +
                       write_file(d, "past.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                                 "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                                                 "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n").string() + tail),
               2, "element face 0: vertex index 3 is out of range");
  expect_error(run_cli("distance --mesh " + write_file(d, "huge.off", "OFF\n1000000000 1 0\n0 0 0\n").string() + tail), 2,
               "truncated: the header announces 1000000000 vertices");
  fs::remove_all(d);
}

// ---------------------------------------------------------------- limits (stage 2)

TEST(Cli_reliability, sizes_beyond_the_memory_limit_exit_3_before_allocating)
{
  const fs::path d = fresh_dir("rel_limits");
  const std::string out = " --out " + (d / "out").string();
  expect_error(run_cli("distance --plane --grid 100000x100000 --seed 0,0" + out), 3,
               "Regular_grid of 100000 x 100000 nodes needs about");
  expect_error(run_cli("distance --plane --grid 2000x2000x2000 --seed 0,0,0" + out), 3, "more than the memory limit");
  expect_error(run_cli("distance --surface torus --grid 20000x20000 --seed 0,0" + out), 3, "Regular_grid of 20000 x 20000");
  expect_error(run_cli("curvature --surface torus --at 0,0 --grid 100000x100000"), 3, "Regular_grid of 100000 x 100000");
  // --max-memory lowers the limit: 300^2 nodes at 200 bytes are 17 MiB, more than 1M.
  expect_error(run_cli("distance --plane --grid 300x300 --seed 0,0 --max-memory 1M" + out), 3, "raise --max-memory");
  const Cli_run ok = run_cli("distance --plane --grid 30x30 --seed 0,0 --max-memory 1G" + out);
  EXPECT_EQ(ok.status, 0) << ok.err;
  expect_error(run_cli("distance --plane --grid 30x30 --seed 0,0 --max-memory -5" + out), 2, "--max-memory '-5'");
  expect_error(run_cli("distance --plane --grid 30x30 --seed 0,0 --max-memory 200%" + out), 2, "at most 100%");
  // A tetrahedron subdivided 6 times has 16384 faces: 6.3 MiB estimated, more than 1M.
  const fs::path tet = write_file(d, "tet.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  expect_error(run_cli("distance --mesh " + tet.string() + " --subdivide 6 --metric isotropic --seed v:0 --max-memory 1M" + out),
               3, "--subdivide 6 of 4 faces (16384 faces) needs about");
  fs::remove_all(d);
}

TEST(Cli_reliability, segmentation_levels_stop_when_they_saturate_and_say_so)
{
  const fs::path d = fresh_dir("rel_levels");
  const Cli_run r = run_cli("segment --surface torus:2,1 --grid 24x12 --levels 100 --out " + (d / "out").string());
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = ag_cli_test::read_json(d / "out" / "summary.json");
  const int levels = j["segmentation"]["levels"].get<int>();
  EXPECT_LT(levels, 100);
  EXPECT_EQ(j["segmentation"]["levels_requested"].get<int>(), 100);
  EXPECT_EQ(j["segmentation"]["saturated_levels"].get<int>(), 100 - levels);
  fs::remove_all(d);
}

// ---------------------------------------------------------------- valid input (stage 3)

TEST(Cli_reliability, ellipsoid_runs_on_a_grid_staggered_around_its_poles)
{
  const fs::path d = fresh_dir("rel_ellipsoid");
  // Every ellipsoid run failed: "first fundamental form G is singular" (the grid held the poles).
  const Cli_run r = run_cli("distance --surface ellipsoid:1,1,1 --metric isotropic --grid 64x64 --seed 0,0 "
                            "--probe 3.14159265358979,0 --out " + (d / "out").string());
  ASSERT_EQ(r.status, 0) << r.err;
  // The unit sphere: from (u, v) = (0, 0) to (pi, 0) along the equator is pi. The grid spacing
  // is 2 pi / 64 ~ 0.1; a first-order solve is within a few percent.
  const nlohmann::json j = ag_cli_test::read_json(d / "out" / "summary.json");
  EXPECT_NEAR(j["probes"][0]["distance"].get<double>(), 3.14159265358979, 0.1);
  fs::remove_all(d);
}

namespace {

// An octahedron with its vertices at +-scale on the axes.
std::string octahedron_off(double scale)
{
  std::ostringstream s;
  s.precision(17);
  s << "OFF\n6 8 0\n";
  for(int a = 0; a < 3; ++a)
    for(int sign : {1, -1}) {
      double p[3] = {0, 0, 0};
      p[a] = sign * scale;
      s << p[0] << " " << p[1] << " " << p[2] << "\n";
    }
  // Vertices 0/1: +-x, 2/3: +-y, 4/5: +-z; faces outward.
  s << "3 0 2 4\n3 2 1 4\n3 1 3 4\n3 3 0 4\n3 2 0 5\n3 1 2 5\n3 3 1 5\n3 0 3 5\n";
  return s.str();
}

double probe_distance(const fs::path& dir)
{
  return ag_cli_test::read_json(dir / "summary.json")["probes"][0]["distance"].get<double>();
}

} // namespace

TEST(Cli_reliability, mesh_units_do_not_matter_within_the_supported_range)
{
  const fs::path d = fresh_dir("rel_units");
  auto run = [&](double scale, const std::string& name) {
    const fs::path mesh = write_file(d, name + ".off", octahedron_off(scale));
    return run_cli("distance --mesh " + mesh.string() + " --metric isotropic --seed v:0 --probe v:1 --out " +
                   (d / name).string());
  };
  ASSERT_EQ(run(1, "unit").status, 0);
  // A mesh scaled by 1e50 (and 1e-50) was called "degenerate" before its tolerances were
  // relative: its distances are the unit mesh's times the scale (to rounding, 1e-12 relative).
  for(const double scale : {1e50, 1e-50}) {
    const Cli_run r = run(scale, scale > 1 ? "large" : "small");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NEAR(probe_distance(d / (scale > 1 ? "large" : "small")) / scale, probe_distance(d / "unit"),
                1e-12 * probe_distance(d / "unit"));
  }
  // Beyond the range where squared products stay finite: the right diagnosis, not "degenerate".
  expect_error(run(1e80, "huge"), 2, "the bounding-box diagonal 3.4641e+80 is outside the supported range");
  fs::remove_all(d);
}

// ---------------------------------------------------------------- convention (stage 4)

TEST(Cli_reliability, options_that_do_not_apply_to_the_domain_are_errors)
{
  const fs::path d = fresh_dir("rel_apply");
  const std::string out = " --out " + (d / "out").string();
  expect_error(run_cli("distance --plane --grid 20x20 --seed 0,0 --delta 0.5" + out), 2, "--delta does not apply to --plane");
  expect_error(run_cli("distance --plane --grid 20x20 --seed 0,0 --subdivide 1" + out), 2, "--subdivide does not apply to --plane");
  expect_error(run_cli("distance --plane --grid 20x20 --seed 0,0 --compare isotropic" + out), 2, "--compare does not apply");
  expect_error(run_cli("distance --surface torus --grid 20x20 --seed 0,0 --extent 0,1" + out), 2,
               "--extent does not apply to --surface");
  expect_error(run_cli("distance --implicit sphere --seed 0,0,1 --periodic x" + out), 2, "--periodic does not apply to --implicit");
  expect_error(run_cli("distance --implicit sphere --seed 0,0,1 --smoothing 1" + out), 2, "--smoothing goes with --volume");
  fs::remove_all(d);
}

TEST(Cli_reliability, exit_codes_follow_one_convention)
{
  // Usage: 2; the help: 0 with nothing on stderr.
  expect_error(run_cli(""), 2, "missing subcommand");
  expect_error(run_cli("frobnicate"), 2, "unknown subcommand");
  expect_error(run_cli("distance --plane --grid 20x20 --no-such-option"), 2, "no-such-option");
  const Cli_run help = run_cli("--help");
  EXPECT_EQ(help.status, 0);
  EXPECT_EQ(help.err, "");
}

#endif // AG_CLI_EXECUTABLE
