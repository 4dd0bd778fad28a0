// Benchmarks of the Fast Iterative Method on constant tensors, where the exact solution
// g(x) = sqrt(x^T M^-1 x) gives the error of each run next to its speed.
//
//   build/benchmark/Anisotropic_geodesic/bench_fim --benchmark_filter=Plane2
//
// Counters: nodes/s (throughput), updates/node, iterations, Linf and mean error (all nodes and
// interior nodes, |x_i| <= 0.95), max exact value, peak memory of the solve (MB).

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Anisotropic_geodesic.h>

#include <benchmark/benchmark.h>

#include <cmath>
#include <fstream>
#include <string>

namespace AG = CGAL::Anisotropic_geodesic;
typedef AG::Anisotropic_geodesic_traits<CGAL::Simple_cartesian<double>> Traits;

namespace {

// Resets the peak resident set size of the process (Linux), so that the peak measured after a
// solve is the solve's own.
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

// R(30 deg) diag(1, 0.01) R^T: speed anisotropy 10.
Eigen::Matrix2d tensor_2()
{
  const double a = M_PI / 6;
  Eigen::Matrix2d r;
  r << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  return r * Eigen::Vector2d(1, 0.01).asDiagonal() * r.transpose();
}

// Rx(20 deg) Rz(30 deg) diag(1, 0.1, 0.01) (.)^T.
Eigen::Matrix3d tensor_3()
{
  const double a = M_PI / 6, b = M_PI / 9;
  Eigen::Matrix3d rz, rx;
  rz << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  rx << 1, 0, 0, 0, std::cos(b), -std::sin(b), 0, std::sin(b), std::cos(b);
  const Eigen::Matrix3d r = rx * rz;
  return r * Eigen::Vector3d(1, 0.1, 0.01).asDiagonal() * r.transpose();
}

template <int D, class Stencil>
void run(benchmark::State& state, int n, const Eigen::Matrix<double, D, D>& m, const Stencil& stencil)
{
  typedef AG::Regular_grid<Traits, D> Grid;
  typedef AG::Constant_tensor_field<Traits, D> Field;
  typedef AG::Fast_iterative_method<Grid, Field, CGAL::Parallel_if_available_tag> Fim;
  const int threads = int(state.range(0));
  const double h = 2.0 / (n - 1);
  typename Grid::Grid_index sizes;
  std::array<double, D> spacing;
  sizes.fill(n);
  spacing.fill(h);
  const Eigen::Matrix<double, D, D> minv = m.inverse();
  double seconds = 0, peak = 0;
  for(auto _ : state) {
    reset_peak_memory();
    const auto t0 = std::chrono::steady_clock::now();
    Grid grid(sizes, spacing, Eigen::Matrix<double, D, 1>::Constant(-1.0));
    Fim fim(grid, Field(m), stencil);
    fim.add_source(Eigen::Matrix<double, D, 1>::Zero());
    AG::Fim_options<double> o;
    o.number_of_threads = threads;
    auto field = fim.solve(o);
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    peak = peak_memory_mb();
    state.PauseTiming();
    double linf = 0, sum = 0, linf_in = 0, sum_in = 0, vmax = 0;
    std::size_t count = 0, count_in = 0;
    for(std::size_t k = 0; k < grid.number_of_slots(); ++k) {
      if(!grid.is_node(typename Grid::Node_index(k))) continue;
      const auto x = grid.coordinates(typename Grid::Node_index(k));
      const double exact = std::sqrt(x.dot(minv * x));
      const double e = std::abs(field.value(typename Grid::Node_index(k)) - exact);
      linf = std::max(linf, e);
      sum += e;
      ++count;
      vmax = std::max(vmax, exact);
      if(x.cwiseAbs().maxCoeff() <= 0.95) {
        linf_in = std::max(linf_in, e);
        sum_in += e;
        ++count_in;
      }
    }
    const auto& st = field.statistics();
    state.counters["nodes/s"] = double(count) / seconds;
    state.counters["updates/node"] = double(st.node_updates) / double(count);
    state.counters["iterations"] = double(st.iterations);
    state.counters["threads"] = double(st.threads);
    state.counters["Linf"] = linf;
    state.counters["mean_err"] = sum / double(count);
    state.counters["Linf_interior"] = linf_in;
    state.counters["mean_err_interior"] = sum_in / double(count_in);
    state.counters["max_value"] = vmax;
    state.counters["peak_MB"] = peak;
    state.counters["solve_s"] = seconds;
    state.counters["fim_s"] = st.seconds;
    state.ResumeTiming();
  }
}

// Issue target: 1001^2 nodes, ratio 10 at 30 degrees, under 0.3 s on 2 cores at interior Linf <= 0.014.
void Plane2_1001_stencil16(benchmark::State& s) { run<2>(s, 1001, tensor_2(), AG::wide_stencil_2()); }
void Plane2_1001_stencil8(benchmark::State& s) { run<2>(s, 1001, tensor_2(), AG::box_stencil<2>()); }
void Plane2_1001_stencil4(benchmark::State& s) { run<2>(s, 1001, tensor_2(), AG::axis_stencil<2>()); }
// Issue target: 201^3 nodes, eigenvalues (1, 0.1, 0.01) rotated, under 7 s on 2 cores, 0.6 GB, mean error <= 0.075.
void Space3_201_stencil26(benchmark::State& s) { run<3>(s, 201, tensor_3(), AG::box_stencil<3>()); }
void Space3_201_stencil6(benchmark::State& s) { run<3>(s, 201, tensor_3(), AG::axis_stencil<3>()); }

} // namespace

BENCHMARK(Plane2_1001_stencil16)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();
BENCHMARK(Plane2_1001_stencil8)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();
BENCHMARK(Plane2_1001_stencil4)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();
BENCHMARK(Space3_201_stencil26)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK(Space3_201_stencil6)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

BENCHMARK_MAIN();
