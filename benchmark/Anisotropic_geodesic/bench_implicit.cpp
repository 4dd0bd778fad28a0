// Benchmarks of the narrow-band solve on implicit surfaces (issue 4): the MNI brain
// (data/cache/templates/ch2bet.nii.gz, iso 50, 2 mm Gaussian pre-smoothing as in the demo) at a
// 200^3 bounding grid, and the analytic sphere at 400^3, both with the curvature metric MV
// (delta = 0.1, p = 1), one seed.
//
//   build/bin/bench_implicit [--benchmark_filter=Brain]
//
// Counters, split as the issue asks: reconstruction (read + spline prefilter + smoothing), band
// (make_implicit_band), metric (one MV evaluation at every band node, the cost the solver pays per
// node update), solve (the FIM, MV evaluated on the fly); band nodes, nodes/s of the solve, peak
// memory (process VmHWM, reset before each run) and the band's bricks. The solver setup includes
// the evaluation of MV at every band node (in parallel), the solve the iterations only.

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Anisotropic_geodesic/Anisotropic_geodesic_traits.h>
#include <CGAL/Anisotropic_geodesic/Discretization/Implicit_band.h>
#include <CGAL/Anisotropic_geodesic/Domain/Bspline_volume_oracle.h>
#include <CGAL/Anisotropic_geodesic/Domain/Implicit_surfaces.h>
#include <CGAL/Anisotropic_geodesic/IO/read_volume_image.h>
#include <CGAL/Anisotropic_geodesic/Local_update/Regular_grid_hopf_lax_update.h>
#include <CGAL/Anisotropic_geodesic/Metric/Implicit_curvature_tensor.h>
#include <CGAL/Anisotropic_geodesic/Solver/Fast_iterative_method.h>

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <string>

namespace AG = CGAL::Anisotropic_geodesic;
typedef AG::Anisotropic_geodesic_traits<CGAL::Simple_cartesian<double>> Traits;
typedef AG::Regular_grid_3<Traits> Grid;
typedef Grid::Coordinates P3;

namespace {

void reset_peak_memory()
{
  std::ofstream f("/proc/self/clear_refs");
  if(f) f << "5";
}

double peak_memory_mb()
{
  std::ifstream f("/proc/self/status");
  std::string key;
  while(f >> key) {
    if(key == "VmHWM:") {
      double kb;
      f >> kb;
      return kb / 1024.0;
    }
    std::getline(f, key);
  }
  return 0;
}

double seconds_since(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Band, metric pass and solve for `oracle` at N nodes along the longest axis, seed `seed`.
template <class Oracle>
void band_metric_solve(benchmark::State& state, const Oracle& oracle, int N, const P3& seed, double reconstruction)
{
  typedef AG::Implicit_curvature_tensor_metric<Oracle> Metric;
  for(auto _ : state) {
    auto t = std::chrono::steady_clock::now();
    AG::Implicit_band_statistics bs;
    const Grid band = AG::make_implicit_band(oracle, N, AG::Implicit_band_options<double>(), &bs);
    const double band_seconds = seconds_since(t);
    const Metric mv(oracle, 0.1);
    t = std::chrono::steady_clock::now();
    double trace = 0;
    for(std::size_t n = 0; n < band.number_of_slots(); ++n)
      if(band.is_node(Grid::Node_index(n))) trace += mv(Grid::Node_index(n), band.coordinates(Grid::Node_index(n))).trace();
    benchmark::DoNotOptimize(trace);
    const double metric_seconds = seconds_since(t);
    t = std::chrono::steady_clock::now();
    AG::Fast_iterative_method<Grid, Metric, CGAL::Parallel_if_available_tag> fim(band, mv);
    fim.add_source(AG::project_onto_iso_surface(oracle, seed));
    const double setup_seconds = seconds_since(t);
    AG::Fim_options<double> o;
    o.number_of_threads = 0;
    t = std::chrono::steady_clock::now();
    const auto field = fim.solve(o);
    const double solve_seconds = seconds_since(t);
    const auto& st = field.statistics();
    state.counters["t_solve_reported_s"] = st.seconds;
    state.counters["bounding_nodes"] = double(bs.bounding_nodes);
    state.counters["band_nodes"] = double(bs.band_nodes);
    state.counters["bricks"] = double(band.number_of_blocks());
    state.counters["reached"] = double(st.reached_nodes);
    state.counters["updates_per_node"] = double(st.node_updates) / double(st.nodes);
    state.counters["threads"] = double(st.threads);
    state.counters["t_reconstruction_s"] = reconstruction;
    state.counters["t_band_s"] = band_seconds;
    state.counters["t_metric_pass_s"] = metric_seconds;
    state.counters["t_solver_setup_s"] = setup_seconds;
    state.counters["t_solve_s"] = solve_seconds;
    state.counters["t_total_s"] = reconstruction + band_seconds + setup_seconds + solve_seconds;
    state.counters["solve_nodes_per_s"] = double(bs.band_nodes) / solve_seconds;
    state.counters["peak_memory_MB"] = peak_memory_mb();
  }
}

void Brain200(benchmark::State& state)
{
  const std::string path = std::string(AG_SOURCE_DIR) + "/data/cache/templates/ch2bet.nii.gz";
  if(!std::ifstream(path).good()) {
    state.SkipWithError((path + " is missing: run scripts/fetch_data.sh").c_str());
    for(auto _ : state) {}
    return;
  }
  reset_peak_memory();
  const auto t = std::chrono::steady_clock::now();
  // The image is dropped once the spline is built: the oracle keeps only its coefficients.
  const AG::Bspline_volume_oracle<Traits> oracle = [&] {
    const auto image = AG::IO::read_volume_image<double>(path);
    AG::Bspline_volume_options bo;
    bo.smoothing_sigma = 2;
    return AG::Bspline_volume_oracle<Traits>(image, 50, bo);
  }();
  const double reconstruction = seconds_since(t);
  band_metric_solve(state, oracle, 200, P3(0, -17, 80.3), reconstruction);
}

void Sphere400(benchmark::State& state)
{
  reset_peak_memory();
  const AG::Implicit_sphere<Traits> sphere(P3(0, 0, 0), 1.0);
  band_metric_solve(state, sphere, int(state.range(0)), P3(0, 0, 1), 0);
}

} // namespace

BENCHMARK(Brain200)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(Sphere400)->Arg(200)->Arg(400)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

BENCHMARK_MAIN();
