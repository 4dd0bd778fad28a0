// Benchmarks of solves on parametric surfaces with the curvature metric (MC), the paper's
// setting (section 5: 100 x 100 grids, 0.4 s to a few seconds per solve in 2009): the time of
// one solve *including* the evaluation of the metric at every node (exact curvature from the
// surface's jet), on the torus and on the face-like surface, at 100^2 and 1000^2 nodes.
//
//   build/bin/bench_parametric
//
// Counters: nodes/s (throughput of metric + solve), metric_ms (the metric alone), updates/node.
// Some cases also run with the plain method (`Fim_options::front_width` infinite).

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Anisotropic_geodesic/Anisotropic_geodesic_traits.h>
#include <CGAL/Anisotropic_geodesic/Discretization/Parameter_grid.h>
#include <CGAL/Anisotropic_geodesic/Domain/Height_field_surface.h>
#include <CGAL/Anisotropic_geodesic/Domain/Parametric_surfaces.h>
#include <CGAL/Anisotropic_geodesic/Local_update/Regular_grid_hopf_lax_update.h>
#include <CGAL/Anisotropic_geodesic/Metric/Curvature_tensor.h>
#include <CGAL/Anisotropic_geodesic/Solver/Fast_iterative_method.h>

#include <benchmark/benchmark.h>

#include <chrono>
#include <limits>

namespace AG = CGAL::Anisotropic_geodesic;
typedef AG::Anisotropic_geodesic_traits<CGAL::Simple_cartesian<double>> Traits;
typedef AG::Regular_grid_2<Traits> Grid;

namespace {

template <class Surface, class ConcurrencyTag>
void solve_mc(benchmark::State& state, const Surface& surface, Grid::Coordinates seed)
{
  const int n = int(state.range(0));
  const Grid grid = AG::make_parameter_grid(surface, n, n);
  const AG::Curvature_tensor_metric<Surface> mc(surface, 0.1);
  typedef AG::Fast_iterative_method<Grid, AG::Curvature_tensor_metric<Surface>, ConcurrencyTag> Fim;
  AG::Fim_options<double> o;
  o.number_of_threads = int(state.range(1));
  if(state.range(2) > 0) o.front_width = std::numeric_limits<double>::infinity();
  double metric_seconds = 0, updates = 0;
  for(auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    Fim fim(grid, mc);  // evaluates and checks the tensor at every node
    metric_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    fim.add_source(seed);
    const auto field = fim.solve(o);
    updates = double(field.statistics().node_updates);
    benchmark::DoNotOptimize(field.values().data());
  }
  const double nodes = double(grid.number_of_nodes());
  state.counters["nodes/s"] = benchmark::Counter(nodes * double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["metric_ms"] = 1e3 * metric_seconds / double(state.iterations());
  state.counters["updates/node"] = updates / nodes;
}

void Torus_MC(benchmark::State& state)
{
  if(state.range(1) == 1) solve_mc<AG::Torus<Traits>, CGAL::Sequential_tag>(state, AG::Torus<Traits>(2, 1), Grid::Coordinates(0.1, 0.2));
  else solve_mc<AG::Torus<Traits>, CGAL::Parallel_if_available_tag>(state, AG::Torus<Traits>(2, 1), Grid::Coordinates(0.1, 0.2));
}

void Face_MC(benchmark::State& state)
{
  const AG::Face_like_surface<Traits> face;
  if(state.range(1) == 1) solve_mc<AG::Face_like_surface<Traits>, CGAL::Sequential_tag>(state, face, Grid::Coordinates(0.0, 0.7));
  else solve_mc<AG::Face_like_surface<Traits>, CGAL::Parallel_if_available_tag>(state, face, Grid::Coordinates(0.0, 0.7));
}

} // namespace

// Arguments: nodes per axis, threads (1: sequential), 0 for the default `Fim_options::front_width`
// (the metric's, 1) or 1 for the plain method (infinite width), for comparison.
// The targets (issue 3) are for 2 cores: {100, 2, *} and {1000, 2, *}.
#define AG_PARAMETRIC_ARGS                                                                          \
  Args({100, 1, 0})->Args({100, 2, 0})->Args({100, 2, 1})->Args({1000, 1, 0})->Args({1000, 2, 0})-> \
  Args({1000, 1, 1})->Args({1000, 2, 1})->Unit(benchmark::kMillisecond)->UseRealTime()
BENCHMARK(Torus_MC)->AG_PARAMETRIC_ARGS;
BENCHMARK(Face_MC)->AG_PARAMETRIC_ARGS;

BENCHMARK_MAIN();
