// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers
//
// The native mesh domain on a mesh of about 100k vertices (CGAL's cactus.off, Loop-subdivided
// to 158k vertices, or an icosphere of 164k vertices if data/cache/meshes/cactus.off is absent):
// FIM isotropic and curvature-metric solves from one source vertex, against CGAL's
// Heat_method_3 (precomputation, then one query) and Surface_mesh_shortest_path (one source's
// sequence tree), measured in the same run; and a path traced face to face on the solved field.
//
//   bench_mesh --benchmark_counters_tabular=true

#include <CGAL/Anisotropic_geodesic/Discretization/Triangle_mesh_domain.h>
#include <CGAL/Anisotropic_geodesic/Local_update/Triangle_mesh_hopf_lax_update.h>
#include <CGAL/Anisotropic_geodesic/Metric/Mesh_curvature_tensor.h>
#include <CGAL/Anisotropic_geodesic/Path/trace_anisotropic_geodesic_path_on_mesh.h>
#include <CGAL/Anisotropic_geodesic/Solver/Fast_iterative_method.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Heat_method_3/Surface_mesh_geodesic_distances_3.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_shortest_path.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/subdivision_method_3.h>

#include <benchmark/benchmark.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

namespace {

namespace AG = CGAL::Anisotropic_geodesic;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef AG::Triangle_mesh_domain<Mesh> Domain;
typedef AG::Isotropic_mesh_metric<Domain::Traits> Iso;
typedef AG::Mesh_curvature_tensor_metric<Domain> MC;

struct Data
{
  Mesh mesh;
  std::string name;
  std::unique_ptr<Domain> domain;
  std::unique_ptr<MC> mc;
  double diagonal = 1;
};

const Data& data()
{
  static Data d;
  static bool ready = false;
  if(ready) return d;
  ready = true;
  const std::string cactus = std::string(AG_SOURCE_DIR) + "/data/cache/meshes/cactus.off";
  if(std::ifstream(cactus) && CGAL::IO::read_polygon_mesh(cactus, d.mesh)) {
    CGAL::Subdivision_method_3::Loop_subdivision(d.mesh, CGAL::parameters::number_of_iterations(4));
    d.name = "cactus (Loop x4)";
  } else {
    CGAL::make_icosahedron(d.mesh, K::Point_3(0, 0, 0), 1.0);
    CGAL::Subdivision_method_3::Loop_subdivision(d.mesh, CGAL::parameters::number_of_iterations(7));
    for(auto v : d.mesh.vertices()) {
      const auto& p = d.mesh.point(v);
      d.mesh.point(v) = CGAL::ORIGIN + (p - CGAL::ORIGIN) / std::sqrt(CGAL::to_double((p - CGAL::ORIGIN).squared_length()));
    }
    d.name = "icosphere (level 7)";
  }
  d.domain.reset(new Domain(d.mesh));
  const auto bb = CGAL::bbox_3(d.mesh.points().begin(), d.mesh.points().end());
  d.diagonal = std::sqrt(CGAL::square(bb.xmax() - bb.xmin()) + CGAL::square(bb.ymax() - bb.ymin()) +
                         CGAL::square(bb.zmax() - bb.zmin()));
  // delta relative to the model's size: 1 / (0.01 diagonal) would be the curvature of a
  // feature of one hundredth of its size.
  d.mc.reset(new MC(*d.domain, 0.1 / d.diagonal));
  return d;
}

Mesh::Vertex_index source_vertex() { return *data().mesh.vertices().begin(); }

void label(benchmark::State& state)
{
  state.SetLabel(data().name);
  state.counters["vertices"] = double(data().mesh.number_of_vertices());
}

void BM_domain_construction(benchmark::State& state)
{
  const Data& d = data();
  for(auto _ : state) {
    Domain dom(d.mesh);
    benchmark::DoNotOptimize(dom.number_of_slots());
  }
  label(state);
}

void BM_curvature_metric_construction(benchmark::State& state)
{
  const Data& d = data();
  for(auto _ : state) {
    MC mc(*d.domain, 0.1 / d.diagonal);
    benchmark::DoNotOptimize(&mc);
  }
  label(state);
}

template <class Metric, class Tag>
void fim_solve(benchmark::State& state, const Metric& m)
{
  const Data& d = data();
  AG::Fast_iterative_method<Domain, Metric, Tag> fim(*d.domain, m);  // tensors: set-up, not solve
  fim.add_source_node(d.domain->node(source_vertex()));
  AG::Fim_options<double> o;
  o.tolerance = 1e-12;
  double updates = 0;
  for(auto _ : state) {
    auto f = fim.solve(o);
    updates = double(f.statistics().node_updates);
    benchmark::DoNotOptimize(f.values().data());
  }
  label(state);
  state.counters["updates_per_node"] = updates / double(d.domain->number_of_nodes());
}

void BM_fim_isotropic_sequential(benchmark::State& state) { fim_solve<Iso, CGAL::Sequential_tag>(state, Iso()); }
void BM_fim_isotropic_parallel(benchmark::State& state) { fim_solve<Iso, CGAL::Parallel_tag>(state, Iso()); }
void BM_fim_mc_sequential(benchmark::State& state) { fim_solve<MC, CGAL::Sequential_tag>(state, *data().mc); }
void BM_fim_mc_parallel(benchmark::State& state) { fim_solve<MC, CGAL::Parallel_tag>(state, *data().mc); }

// One MC path from the vertex half-way through the node order (far from the source on the
// Hilbert curve) back to the source.
void BM_mesh_path_mc(benchmark::State& state)
{
  const Data& d = data();
  AG::Fast_iterative_method<Domain, MC, CGAL::Sequential_tag> fim(*d.domain, *d.mc);
  const Domain::Node_index s = d.domain->node(source_vertex());
  fim.add_source_node(s);
  const auto field = fim.solve();
  const std::vector<Domain::Coordinates> sources = {d.domain->coordinates(s)};
  const Domain::Coordinates target = d.domain->coordinates(Domain::Node_index(d.domain->number_of_nodes() / 2));
  double points = 0, reached = 0;
  for(auto _ : state) {
    std::vector<Domain::Coordinates> path;
    const auto r = AG::trace_anisotropic_geodesic_path_on_mesh(field, *d.mc, sources, target, std::back_inserter(path));
    points = double(path.size());
    reached = r.reached ? 1 : 0;
    benchmark::DoNotOptimize(path.data());
  }
  label(state);
  state.counters["points"] = points;
  state.counters["reached"] = reached;
}

void BM_heat_method_precomputation(benchmark::State& state)
{
  const Data& d = data();
  for(auto _ : state) {
    CGAL::Heat_method_3::Surface_mesh_geodesic_distances_3<Mesh> hm(d.mesh);
    benchmark::DoNotOptimize(&hm);
  }
  label(state);
}

void BM_heat_method_query(benchmark::State& state)
{
  const Data& d = data();
  CGAL::Heat_method_3::Surface_mesh_geodesic_distances_3<Mesh> hm(d.mesh);
  hm.add_source(source_vertex());
  Mesh copy = d.mesh;  // for the property map (the const mesh cannot get one)
  auto dist = copy.add_property_map<Mesh::Vertex_index, double>("v:heat", 0).first;
  for(auto _ : state) {
    hm.estimate_geodesic_distances(dist);
    benchmark::DoNotOptimize(dist[source_vertex()]);
  }
  label(state);
}

void BM_shortest_path_tree(benchmark::State& state)
{
  const Data& d = data();
  typedef CGAL::Surface_mesh_shortest_path_traits<K, Mesh> Traits;
  for(auto _ : state) {
    CGAL::Surface_mesh_shortest_path<Traits> sp(d.mesh);
    sp.add_source_point(source_vertex());
    sp.build_sequence_tree();
    benchmark::DoNotOptimize(&sp);
  }
  label(state);
}

BENCHMARK(BM_domain_construction)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_curvature_metric_construction)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_fim_isotropic_sequential)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_fim_isotropic_parallel)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();
BENCHMARK(BM_fim_mc_sequential)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_fim_mc_parallel)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();
BENCHMARK(BM_mesh_path_mc)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_heat_method_precomputation)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_heat_method_query)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_shortest_path_tree)->Unit(benchmark::kMillisecond)->Iterations(1);

} // namespace

BENCHMARK_MAIN();
