// Benchmark of the shape-cluster segmentation (paper section 5.1, issue 5): a 200 x 200 grid of a
// parametric surface, two levels, default radius (per seed, half the largest distance), the
// difference-curvature metric MDC on the compound cylinder (paper Fig. 8) and the curvature
// metric MC on the torus. The metric is built once outside the timing; the time covers the
// seeding waves, the Voronoi solves and the adjacency of both levels.
//
//   build/bin/bench_segmentation
//
// Counters: solves, clusters (level 0 + level 1), updates/node (solver updates per grid node).

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Anisotropic_geodesic/Anisotropic_geodesic_traits.h>
#include <CGAL/Anisotropic_geodesic/Discretization/Parameter_grid.h>
#include <CGAL/Anisotropic_geodesic/Domain/Compound_cylinder.h>
#include <CGAL/Anisotropic_geodesic/Domain/Parametric_surfaces.h>
#include <CGAL/Anisotropic_geodesic/Local_update/Regular_grid_hopf_lax_update.h>
#include <CGAL/Anisotropic_geodesic/Metric/Curvature_tensor.h>
#include <CGAL/Anisotropic_geodesic/Metric/Difference_curvature_tensor.h>
#include <CGAL/Anisotropic_geodesic/Segmentation/parametric_grid_maps.h>
#include <CGAL/Anisotropic_geodesic/Segmentation/segment_into_shape_clusters.h>

#include <benchmark/benchmark.h>

namespace AG = CGAL::Anisotropic_geodesic;
typedef AG::Anisotropic_geodesic_traits<CGAL::Simple_cartesian<double>> Traits;
typedef AG::Regular_grid_2<Traits> Grid;

namespace {

template <class ConcurrencyTag, class Metric, class Key>
void run(benchmark::State& state, const Grid& grid, const Metric& m, const Key& key)
{
  AG::Shape_cluster_options<double> o;
  o.number_of_levels = 2;
  o.solver.number_of_threads = int(state.range(1));
  AG::Shape_cluster_segmentation<Grid, Metric, ConcurrencyTag> seg(grid, m);
  std::size_t solves = 0, clusters = 0, updates = 0;
  for(auto _ : state) {
    const auto r = seg.segment(key, o);
    solves = r.statistics().solves;
    clusters = r.number_of_clusters(0) + r.number_of_clusters(1);
    updates = r.statistics().node_updates;
    benchmark::DoNotOptimize(r.labels(1).data());
  }
  state.counters["solves"] = double(solves);
  state.counters["clusters"] = double(clusters);
  state.counters["updates/node"] = double(updates) / double(grid.number_of_nodes());
}

void Compound_cylinder_MDC(benchmark::State& state)
{
  typedef AG::Compound_cylinder<Traits> Surface;
  const Surface s(1, 2, 4);
  const int n = int(state.range(0));
  const Grid grid = AG::make_parameter_grid(s, n, n);
  const AG::Difference_curvature_tensor_metric<Surface, Grid> mdc(s, grid, 0.1, 0.1);
  const std::vector<double> keys = [&] {
    std::vector<double> k(grid.number_of_slots(), 0.0);
    for(std::size_t i = 0; i < k.size(); ++i)
      if(grid.is_node(Grid::Node_index(i))) k[i] = mdc.eigenvalues(Grid::Node_index(i))[0] * mdc.eigenvalues(Grid::Node_index(i))[1];
    return k;
  }();
  if(state.range(1) == 1) run<CGAL::Sequential_tag>(state, grid, mdc, CGAL::make_property_map(keys));
  else run<CGAL::Parallel_if_available_tag>(state, grid, mdc, CGAL::make_property_map(keys));
}

void Torus_MC(benchmark::State& state)
{
  typedef AG::Torus<Traits> Surface;
  const Surface s(2, 1);
  const int n = int(state.range(0));
  const Grid grid = AG::make_parameter_grid(s, n, n);
  const AG::Curvature_tensor_metric<Surface> mc(s, 0.1);
  const std::vector<double> keys = AG::parametric_gaussian_curvature_keys(s, grid);
  if(state.range(1) == 1) run<CGAL::Sequential_tag>(state, grid, mc, CGAL::make_property_map(keys));
  else run<CGAL::Parallel_if_available_tag>(state, grid, mc, CGAL::make_property_map(keys));
}

} // namespace

// Arguments: nodes per axis, threads (1: sequential).
BENCHMARK(Compound_cylinder_MDC)->Args({200, 1})->Args({200, 2})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(Torus_MC)->Args({200, 1})->Args({200, 2})->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
