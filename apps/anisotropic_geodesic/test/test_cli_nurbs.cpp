// Tests of NURBS input on the command line: `bspline:FILE` reads the rational torus of
// examples/Anisotropic_geodesic/data (header 'nurbs') for `curvature` (exact principal
// curvatures) and `distance` (MC distance against the closed form of reference_cases.json), still
// reads the uniform cubic format, and reports a bad NURBS file in one line.

#include "cli_test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#ifdef AG_CLI_EXECUTABLE

namespace fs = std::filesystem;

namespace {

using ag_cli_test::Cli_run;
using ag_cli_test::fresh_dir;
using ag_cli_test::read_json;
using ag_cli_test::run_cli;

const std::string data = std::string(AG_SOURCE_DIR) + "/examples/Anisotropic_geodesic/data/";

} // namespace

// The torus (R, r) = (2, 1): at the knot parameter (0.1, 0.125) the tube angle is pi/4 (the
// middle of a rational quarter arc), so k1 = 1/r = 1 and k2 = cos(pi/4) / (R + r cos(pi/4));
// exact derivatives, so rounding only (1e-12).
TEST(CliNurbs, CurvatureOfTheRationalTorusIsExact)
{
  const fs::path out = fresh_dir("nurbs_curv");
  const Cli_run r = run_cli("curvature --surface bspline:" + data + "nurbs_torus.txt --at 0.1,0.125 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json c = read_json(out / "summary.json")["curvature"];
  const double s = std::sqrt(0.5);
  EXPECT_NEAR(c["k1"].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(c["k2"].get<double>(), s / (2 + s), 1e-12);
  EXPECT_NEAR(c["point"][2].get<double>(), s, 1e-14);
  fs::remove_all(out);
}

// MC distance along the outer equator from angle 0 to pi/4 (knot parameters 0 and 1/8):
// reference_cases.json torus.outer_equator AG_MC = 1.551037096; first order on 256 x 128 cells
// (the library test measures 0.3% here): 1.5%.
TEST(CliNurbs, DistanceOnTheRationalTorusMatchesClosedForm)
{
  const fs::path out = fresh_dir("nurbs_dist");
  const Cli_run r = run_cli("distance --surface bspline:" + data +
                            "nurbs_torus.txt --grid 256x128 --metric curvature --delta 0.1 --seed 0,0 --probe 0.125,0 "
                            "--out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = read_json(out / "summary.json");
  const double exact = 1.551037096;
  EXPECT_NEAR(j["probes"][0]["distance"].get<double>(), exact, 0.015 * exact);
  fs::remove_all(out);
}

// The uniform cubic format is still read by the same option; a bad NURBS file is one line naming
// the file, the line and the value, exit status 2.
TEST(CliNurbs, UniformFormatStillReadAndBadFilesReported)
{
  const fs::path out = fresh_dir("nurbs_bad");
  Cli_run r = run_cli("curvature --surface bspline:" + data + "bspline_bumpy_6x6.txt --at 2.5,2.5");
  EXPECT_EQ(r.status, 0) << r.err;
  fs::create_directories(out);
  const fs::path bad = out / "bad.txt";
  std::ofstream(bad) << "nurbs 2 2 3 3\n0 0 0 1 1 1\n0 0 0 1 1 1\n0 0 0 1\n1 0 0 -2\n";
  r = run_cli("curvature --surface bspline:" + bad.string() + " --at 0.5,0.5");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("bad.txt:5: weight w = -2 must be positive"), std::string::npos) << r.err;
  fs::remove_all(out);
}

#else
TEST(CliNurbs, NotBuilt) { GTEST_SKIP() << "the command line is not part of this build"; }
#endif
