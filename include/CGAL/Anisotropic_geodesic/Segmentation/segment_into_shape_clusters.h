// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_SEGMENTATION_SEGMENT_INTO_SHAPE_CLUSTERS_H
#define CGAL_ANISOTROPIC_GEODESIC_SEGMENTATION_SEGMENT_INTO_SHAPE_CLUSTERS_H

#include <CGAL/Anisotropic_geodesic/Errors.h>
#include <CGAL/Anisotropic_geodesic/Field/Distance_field.h>
#include <CGAL/Anisotropic_geodesic/Named_parameters.h>
#include <CGAL/Anisotropic_geodesic/Solver/Fast_iterative_method.h>
#include <CGAL/Anisotropic_geodesic/Solver/Fim_options.h>
#include <CGAL/Anisotropic_geodesic/internal/check_parameters.h>
#include <CGAL/Anisotropic_geodesic/internal/optional_members.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/number_utils.h>
#include <CGAL/property_map.h>
#include <CGAL/tags.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Anisotropic_geodesic {

/*!
\ingroup PkgAnisotropicGeodesicSegmentation

\brief Which reading of the paper's default radius, "half of the maximum of the geodesic
distances from the seed point to all points on the surface" (section 5.1), the segmentation
uses when no explicit `epsilon` is given (method notes, section 8).
*/
enum class Shape_cluster_radius
{
  /// Each seed gets its own radius: `fraction` times the largest distance from that seed to the
  /// nodes of the region being segmented (the whole domain at level 0, the parent cluster below).
  /// One unbounded solve per seed. The default.
  PER_SEED,
  /// One radius per region: `fraction` times the largest distance from the region's first seed
  /// (the node of smallest key) to the region's nodes, used for every seed of the region (the
  /// reading of the paper's Fig. 3, "the same for all of the clusters"). One unbounded solve per
  /// region, then one solve bounded by the radius per seed.
  GLOBAL,
  /// \cond SKIP_IN_MANUAL
  // The spellings before the package took CGAL's upper-case enumerators.
  per_seed [[deprecated("use Shape_cluster_radius::PER_SEED")]] = PER_SEED,
  global [[deprecated("use Shape_cluster_radius::GLOBAL")]] = GLOBAL
  /// \endcond
};

/*!
\ingroup PkgAnisotropicGeodesicSegmentation

\brief The settings of a `Shape_cluster_segmentation`. Each has a default; set only those you need.
*/
template <class FT>
struct Shape_cluster_options
{
  /// The radii `epsilon_0 > epsilon_1 > ... ` of the levels, in distance units. Empty (the
  /// default): `number_of_levels` levels with the radius of `radius` and `fraction`.
  std::vector<FT> epsilons;
  /// The number of levels when `epsilons` is empty (at least 1).
  int number_of_levels = 1;
  /// The reading of the default radius.
  Shape_cluster_radius radius = Shape_cluster_radius::PER_SEED;
  /// The fraction of the largest distance that makes the default radius, in `(0, 1]`: the paper's half.
  FT fraction = FT(0.5);
  /// If set, the nodes `n` (slot indices) for which `surface_nodes(n)` is `true` stand for the
  /// surface: seeds are taken among them, the default radius is measured on them, and the seeding
  /// of a region ends when they are all covered; the other nodes only receive their Voronoi label.
  /// On an implicit band the paper's "points on the surface" are the nodes next to the
  /// iso-surface, not the outer layers of the band, which are farther (the metric is slow across
  /// the level sets) and would each become a seed. A region without such a node uses all its
  /// nodes. Unset: every node.
  std::function<bool(std::size_t)> surface_nodes;
  /// Keys closer than this fraction of the largest absolute key count as equal (and the seed is
  /// then the node of smaller index): rounding noise, e.g. `g1 g2` of order 1e-30 on the flat
  /// parts of a surface, must not decide the seed order. The keys are rounded to multiples of
  /// `key_tolerance * max |key|`; 0 compares them exactly.
  FT key_tolerance = FT(1e-9);
  /// The distances of how many labels each node keeps in the Voronoi solve (1 to 4, see
  /// `Fim_options::label_slots`): more slots make the labels the exact argmin over separate solves
  /// also where several clusters meet.
  int voronoi_label_slots = 4;
  /// The solver settings (tolerance, threads, stencil sweeps, progress). The segmentation sets the
  /// stop distance, the labels slots and the region of each solve itself; the result does not
  /// depend on the number of threads.
  Fim_options<FT> solver;
};

/*!
\ingroup PkgAnisotropicGeodesicSegmentation

\brief What a segmentation did.
*/
struct Shape_cluster_statistics
{
  /// Solves run (radius solves, seed waves, Voronoi solves).
  std::size_t solves = 0;
  /// Local updates evaluated by the solver over all solves.
  std::size_t node_updates = 0;
  /// Node visits of the segmentation itself outside the solver (scans of regions and fields).
  std::size_t node_visits = 0;
  /// Wall-clock seconds (tensor preparation excluded).
  double seconds = 0;
  /// With the default radius, the levels requested but not computed because they saturated:
  /// a level that splits no cluster of the level above would be repeated identically by every
  /// further level (each region and its radius are the same), so the refinement stops there.
  int saturated_levels = 0;
};

/*!
\ingroup PkgAnisotropicGeodesicSegmentation

\brief The result of a shape-cluster segmentation: per level the clusters (seed, radius, parent,
size), the label of every node, and which clusters touch.

Level 0 covers the whole domain; the clusters of level `l + 1` partition each cluster of level `l`
(their `parent`). Labels of a level are numbered from 0 in the order of the parent clusters, and
inside a parent in the order in which the seeds were taken. Labels are stored per slot of the
discretization, `-1` for slots that are not nodes (and for nodes no seed reaches, which happens
only for a node unreachable from the rest of its region: it then becomes a seed of its own).

\tparam Discretization a model of `FimDiscretization`
*/
template <class Discretization>
class Shape_clusters
{
public:
  /// \name Types
  /// @{

  /// The number type.
  typedef typename Discretization::FT FT;
  /// The node index.
  typedef typename Discretization::Node_index Node_index;

  /// One cluster of one level.
  struct Cluster
  {
    /// Its label in its level.
    int label = 0;
    /// The label of the cluster of the level above that contains it (-1 at level 0).
    int parent = -1;
    /// The seed node.
    Node_index seed = Discretization::null_node;
    /// The radius `epsilon` of the seed's wave `D_eps(seed)`.
    FT epsilon = FT(0);
    /// The number of nodes with this label (its generalised Voronoi cell).
    std::size_t number_of_nodes = 0;
  };
  /// @}

  /// \name Access
  /// @{

  /// The discretization.
  const Discretization& discretization() const { return *d_; }
  /// The number of levels.
  int number_of_levels() const { return int(levels_.size()); }
  /// The clusters of level `level`, indexed by label.
  const std::vector<Cluster>& clusters(int level) const { return levels_.at(std::size_t(level)).clusters; }
  /// The number of clusters of level `level`.
  std::size_t number_of_clusters(int level) const { return clusters(level).size(); }
  /// The label of node `n` at level `level` (-1 for a slot that is not a node).
  std::int32_t label(int level, Node_index n) const { return levels_.at(std::size_t(level)).labels[n]; }
  /// The labels of level `level`, indexed by slot.
  const std::vector<std::int32_t>& labels(int level) const { return levels_.at(std::size_t(level)).labels; }
  /// The seeds of level `level`, indexed by label.
  std::vector<Node_index> seeds(int level) const
  {
    std::vector<Node_index> s;
    for(const Cluster& c : clusters(level)) s.push_back(c.seed);
    return s;
  }
  /// The pairs `(a, b)`, `a < b`, of labels of level `level` whose clusters touch (a node of one is
  /// a stencil vertex of a node of the other), sorted.
  const std::vector<std::pair<int, int>>& adjacency(int level) const
  {
    return levels_.at(std::size_t(level)).adjacency;
  }
  /// What the segmentation did.
  const Shape_cluster_statistics& statistics() const { return stats_; }

  /*!
  Writes the label of every node at level `level` to `label_map` (`put(label_map, n, label)`).
  \tparam LabelMap a writable property map with key `Node_index` and an integer value type
  */
  template <class LabelMap>
  void copy_labels(int level, LabelMap label_map) const
  {
    const std::vector<std::int32_t>& l = labels(level);
    for(std::size_t n = 0; n < l.size(); ++n)
      if(d_->is_node(Node_index(n))) put(label_map, Node_index(n), l[n]);
  }

  /*!
  The area of every cluster of level `level`, indexed by label: the sum of `get(area_map, n)` over
  its nodes.
  \tparam AreaMap a readable property map with key `Node_index` and value `FT` (for a parametric
  grid, `parametric_node_areas()`)
  */
  template <class AreaMap>
  std::vector<FT> areas(int level, AreaMap area_map) const
  {
    std::vector<FT> a(number_of_clusters(level), FT(0));
    const std::vector<std::int32_t>& l = labels(level);
    for(std::size_t n = 0; n < l.size(); ++n)
      if(l[n] >= 0) a[std::size_t(l[n])] += FT(get(area_map, Node_index(n)));
    return a;
  }

  /// The nodes of cluster `label` of level `level`, in increasing index order. Linear time.
  std::vector<Node_index> nodes(int level, int label) const
  {
    std::vector<Node_index> out;
    const std::vector<std::int32_t>& l = labels(level);
    for(std::size_t n = 0; n < l.size(); ++n)
      if(l[n] == label) out.push_back(Node_index(n));
    return out;
  }
  /// @}

  /// \cond SKIP_IN_MANUAL
  struct Level
  {
    std::vector<Cluster> clusters;
    std::vector<std::int32_t> labels;
    std::vector<std::pair<int, int>> adjacency;
  };
  explicit Shape_clusters(const Discretization& d) : d_(&d) {}
  std::vector<Level> levels_;
  Shape_cluster_statistics stats_;

private:
  const Discretization* d_;
  /// \endcond
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// The default seed key: |K| for a metric with `gaussian_curvature(n, x)` (the curvature metrics
// MC), g1 g2 for a difference-curvature metric (which has `eigenvalues(n)`), otherwise 0 (seeds
// in node order).
template <class TensorField, class Discretization, class FT>
struct Default_seed_key
{
  typedef typename Discretization::Node_index Node_index;
  const TensorField* m;
  const Discretization* d;
  friend FT get(const Default_seed_key& k, Node_index n)
  {
    typedef decltype(k.d->coordinates(n)) Coordinates;
    if constexpr(has_member<optional_member::gaussian_curvature, TensorField, Node_index, Coordinates>) {
      return FT(CGAL::abs(k.m->gaussian_curvature(n, k.d->coordinates(n))));
    } else if constexpr(has_member<optional_member::eigenvalues, TensorField, Node_index>) {
      const auto g = k.m->eigenvalues(n);
      return FT(g[0] * g[1]);
    } else {
      (void)k;
      (void)n;
      return FT(0);
    }
  }
};

template <class FT>
void check_shape_cluster_options(const Shape_cluster_options<FT>& o)
{
  auto num = [](const FT& x) { return internal::number_to_string(x); };
  for(std::size_t i = 0; i < o.epsilons.size(); ++i) {
    const double e = CGAL::to_double(o.epsilons[i]);
    if(!std::isfinite(e) || !(e > 0))
      throw Invalid_input("shape clusters: epsilon_" + std::to_string(i) + " = " + num(o.epsilons[i]) +
                          " must be finite and positive");
    if(i > 0 && !(o.epsilons[i] < o.epsilons[i - 1]))
      throw Invalid_input("shape clusters: epsilon_" + std::to_string(i) + " = " + num(o.epsilons[i]) +
                          " must be smaller than epsilon_" + std::to_string(i - 1) + " = " + num(o.epsilons[i - 1]) +
                          " (the levels refine)");
  }
  if(o.epsilons.empty() && o.number_of_levels < 1)
    throw Invalid_input("shape clusters: number of levels " + std::to_string(o.number_of_levels) + " must be >= 1");
  const double f = CGAL::to_double(o.fraction);
  if(!(f > 0) || !(f <= 1))
    throw Invalid_input("shape clusters: radius fraction " + num(o.fraction) + " must be in (0, 1]");
  const double kt = CGAL::to_double(o.key_tolerance);
  if(!(kt >= 0) || !(kt < 1))
    throw Invalid_input("shape clusters: key tolerance " + num(o.key_tolerance) + " must be in [0, 1)");
  if(o.voronoi_label_slots < 1 || o.voronoi_label_slots > 4)
    throw Invalid_input("shape clusters: Voronoi label slots " + std::to_string(o.voronoi_label_slots) +
                        " must be in 1..4");
  if(o.radius != Shape_cluster_radius::PER_SEED && o.radius != Shape_cluster_radius::GLOBAL)
    throw Invalid_input("shape clusters: unknown radius reading");
}

} // namespace internal
/// \endcond

/*!
\ingroup PkgAnisotropicGeodesicSegmentation

\brief Multi-level segmentation into local shape clusters (paper section 5.1, method notes
section 8), on any `FimDiscretization` (parametric grid, implicit band, triangle mesh) with any
`TensorField`.

One level over a region (the whole domain, or one cluster of the level above):
-# the region's nodes are sorted by increasing key (`|K|` for the curvature metric, `g1 g2` for the
   difference-curvature metric, or any per-node key), ties to the smaller node index;
-# the first node not yet covered becomes a seed; its wave, restricted to the region, stops at the
   radius `epsilon` (the solver's stop distance), and the nodes it reaches, `D_eps(seed)`, are
   covered; this repeats until every node of the region is covered;
-# one multi-source solve from all the region's seeds labels every node with its nearest seed
   (the generalised Voronoi diagram: labels kept per node for `voronoi_label_slots` seeds, each
   from that seed's distances only, so the label is the argmin over separate solves; ties to the
   seed taken first).

The levels refine: level `l + 1` repeats this inside every cluster of level `l`, with radius
`epsilons[l + 1]` or the default radius computed inside the cluster. With the default radius,
a level that splits no cluster would be repeated identically by every further level: the
refinement stops there (fewer levels than `number_of_levels`; `statistics().saturated_levels`
counts those not computed).

The tensors are evaluated once, in the constructor; every solve reuses them. Each solve costs the
nodes its front visits plus a linear pass over the slots (the solver's state arrays).
The result is a pure function of the input: the same for any number of threads.

\tparam Discretization a model of `FimDiscretization`
\tparam TensorField a model of `TensorField`
\tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or `CGAL::Parallel_if_available_tag`
*/
template <class Discretization, class TensorField, class ConcurrencyTag = CGAL::Parallel_if_available_tag>
class Shape_cluster_segmentation
{
public:
  /// \name Types
  /// @{

  /// The number type.
  typedef typename Discretization::FT FT;
  /// The node index.
  typedef typename Discretization::Node_index Node_index;
  /// The solver.
  typedef Fast_iterative_method<Discretization, TensorField, ConcurrencyTag> Solver;
  /// The result.
  typedef Shape_clusters<Discretization> Result;
  /// @}

  /*!
  Prepares the segmentation of `d` under the metric `m` (both must outlive this object).
  \throws Invalid_input for a tensor that is not finite or not SPD (see `Fast_iterative_method`).
  */
  Shape_cluster_segmentation(const Discretization& d, const TensorField& m) : d_(&d), m_(&m), fim_(d, m) {}

  /// The solver (with the tensors of the metric).
  const Solver& solver() const { return fim_; }

  /*!
  Segments with the seed order of `key` (a readable property map from `Node_index` to a number:
  seeds are taken in increasing key order).
  \throws Invalid_input naming the bad value if an epsilon is not finite and positive or the
  epsilons do not decrease, the number of levels is below 1, the fraction is not in `(0, 1]`,
  the label slots are not in 1..4, a key is NaN, or a solver option is invalid.
  */
  template <class KeyMap>
  Result segment(KeyMap key, const Shape_cluster_options<FT>& options = Shape_cluster_options<FT>())
  {
    internal::check_shape_cluster_options(options);
    const auto t0 = std::chrono::steady_clock::now();
    const Discretization& d = *d_;
    const std::size_t slots = d.number_of_slots();
    Result res(d);
    res.stats_ = Shape_cluster_statistics();

    // Every node with its key, in seed order.
    std::vector<std::pair<FT, Node_index>> order;
    order.reserve(d.number_of_nodes());
    for(std::size_t i = 0; i < slots; ++i) {
      const Node_index n = Node_index(i);
      if(!d.is_node(n)) continue;
      const FT k = FT(get(key, n));
      if(CGAL::to_double(k) != CGAL::to_double(k))
        throw Invalid_input("shape clusters: the seed key of node " + std::to_string(i) + " is NaN");
      order.push_back({k, n});
    }
    if(order.empty()) throw Invalid_input("shape clusters: the discretization has no node");
    double kmax = 0;
    for(const auto& kn : order) kmax = (std::max)(kmax, std::abs(CGAL::to_double(kn.first)));
    const double quantum = CGAL::to_double(options.key_tolerance) * kmax;
    if(quantum > 0 && std::isfinite(quantum))
      for(auto& kn : order) kn.first = FT(std::floor(CGAL::to_double(kn.first) / quantum + 0.5));
    std::sort(order.begin(), order.end(), [](const std::pair<FT, Node_index>& a, const std::pair<FT, Node_index>& b) {
      return a.first < b.first || (!(b.first < a.first) && a.second < b.second);
    });
    std::vector<std::size_t> rank(slots, 0);  // position in the seed order
    for(std::size_t i = 0; i < order.size(); ++i) rank[order[i].second] = i;

    const int levels = options.epsilons.empty() ? options.number_of_levels : int(options.epsilons.size());
    region_.assign(slots, 0);
    covered_.assign(slots, 0);
    for(int level = 0; level < levels; ++level) {
      typename Result::Level L;
      L.labels.assign(slots, -1);
      // The regions of this level: the whole domain, or each cluster of the level above (its nodes
      // in seed order).
      std::vector<std::vector<Node_index>> regions;
      std::vector<int> parents;
      if(level == 0) {
        regions.emplace_back();
        for(const auto& kn : order) regions.back().push_back(kn.second);
        parents.push_back(-1);
      } else {
        const auto& up = res.levels_.back();
        regions.resize(up.clusters.size());
        for(const auto& kn : order) {
          const std::int32_t c = up.labels[kn.second];
          if(c >= 0) regions[std::size_t(c)].push_back(kn.second);
        }
        for(std::size_t c = 0; c < regions.size(); ++c) parents.push_back(int(c));
        res.stats_.node_visits += order.size();
      }
      for(std::size_t r = 0; r < regions.size(); ++r)
        segment_region(regions[r], parents[r], level, level == 0, options, L, res.stats_);
      compute_adjacency(L, res.stats_);
      const bool saturated = level > 0 && options.epsilons.empty() && L.clusters.size() == res.levels_.back().clusters.size();
      if(saturated) {
        res.stats_.saturated_levels = levels - level;
        break;
      }
      res.levels_.push_back(std::move(L));
    }
    res.stats_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return res;
  }

  /*!
  Segments with the default seed order of the paper (section 5.1): `|K|` if the metric has the
  optional member `gaussian_curvature(n, x)` (`Curvature_tensor_metric`,
  `Mesh_curvature_tensor_metric`), `g1 g2` if it has `eigenvalues(n)`
  (`Difference_curvature_tensor_metric`, `Mesh_difference_curvature_tensor_metric`), otherwise the
  node order (an isotropic metric: give the key of your choice to the other overload).
  \throws Invalid_input as the other overload.
  */
  Result segment(const Shape_cluster_options<FT>& options = Shape_cluster_options<FT>())
  {
    return segment(internal::Default_seed_key<TensorField, Discretization, FT>{m_, d_}, options);
  }

  /// \cond SKIP_IN_MANUAL
private:
  typedef typename Solver::Field Field;

  Field run(const Fim_options<FT>& o, Shape_cluster_statistics& st)
  {
    Field f = fim_.solve(o);
    ++st.solves;
    st.node_updates += f.statistics().node_updates;
    return f;
  }

  // Seeds, waves and the Voronoi solve in one region; appends its clusters to L.
  void segment_region(const std::vector<Node_index>& nodes, int parent, int level, bool whole,
                      const Shape_cluster_options<FT>& opt, typename Result::Level& L, Shape_cluster_statistics& st)
  {
    const FT inf = std::numeric_limits<FT>::infinity();
    Fim_options<FT> o = opt.solver;
    o.region = whole ? nullptr : &region_;
    if(!whole)
      for(Node_index n : nodes) region_[n] = 1;
    bool filtered = bool(opt.surface_nodes);
    if(filtered) {
      filtered = false;
      for(Node_index n : nodes)
        if(opt.surface_nodes(std::size_t(n))) { filtered = true; break; }
      st.node_visits += nodes.size();
    }
    auto on_surface = [&](Node_index n) { return !filtered || opt.surface_nodes(std::size_t(n)); };
    const bool fixed = !opt.epsilons.empty();
    FT region_eps = fixed ? opt.epsilons[std::size_t(level)] : FT(0);
    auto largest = [&](const Field& f) {
      FT m(0);
      for(Node_index n : nodes)
        if(f.value(n) < inf && f.value(n) > m && on_surface(n)) m = f.value(n);
      st.node_visits += nodes.size();
      return m;
    };
    std::vector<Node_index> seeds;
    std::vector<FT> eps;
    std::size_t remaining = 0;
    for(Node_index n : nodes) remaining += on_surface(n) ? 1 : 0;
    for(std::size_t i = 0; i < nodes.size() && remaining > 0; ++i) {
      const Node_index s = nodes[i];
      if(covered_[s] || !on_surface(s)) continue;
      fim_.clear_sources();
      fim_.add_source_node(s, 0);
      o.label_slots = 1;
      FT e;
      Field f = [&]() {
        if(!fixed && opt.radius == Shape_cluster_radius::PER_SEED) {
          o.stop_distance = inf;
          Field g = run(o, st);
          e = opt.fraction * largest(g);
          return g;
        }
        if(!fixed && seeds.empty()) {  // global reading: the radius from the first seed
          o.stop_distance = inf;
          Field g = run(o, st);
          region_eps = opt.fraction * largest(g);
          e = region_eps;
          return g;
        }
        e = region_eps;
        o.stop_distance = e;
        return run(o, st);
      }();
      seeds.push_back(s);
      eps.push_back(e);
      covered_[s] = 1;  // (the seed has the value 0: covered below too)
      --remaining;
      for(Node_index n : nodes)
        if(!covered_[n] && f.value(n) <= e) {
          covered_[n] = 1;
          if(on_surface(n)) --remaining;
        }
      st.node_visits += nodes.size();
    }
    // The generalised Voronoi diagram of the seeds.
    const int first = int(L.clusters.size());
    fim_.clear_sources();
    for(std::size_t k = 0; k < seeds.size(); ++k) fim_.add_source_node(seeds[k], int(k));
    o.stop_distance = inf;
    o.label_slots = opt.voronoi_label_slots;
    const Field v = run(o, st);
    for(std::size_t k = 0; k < seeds.size(); ++k) {
      typename Result::Cluster c;
      c.label = first + int(k);
      c.parent = parent;
      c.seed = seeds[k];
      c.epsilon = eps[k];
      L.clusters.push_back(c);
    }
    for(Node_index n : nodes) {
      const std::int32_t l = v.label(n);
      if(l >= 0) {
        L.labels[n] = first + l;
        ++L.clusters[std::size_t(first + l)].number_of_nodes;
      }
      covered_[n] = 0;
      region_[n] = 0;
    }
    st.node_visits += nodes.size();
  }

  void compute_adjacency(typename Result::Level& L, Shape_cluster_statistics& st) const
  {
    typedef typename Solver::Local_update U;
    const U& up = fim_.local_update();
    Node_index ids[U::max_vertices];
    std::vector<std::pair<int, int>>& adj = L.adjacency;
    for(std::size_t i = 0; i < L.labels.size(); ++i) {
      const std::int32_t a = L.labels[i];
      if(a < 0) continue;
      const int nv = up.gather(Node_index(i), ids);
      for(int k = 0; k < nv; ++k) {
        if(ids[k] == Discretization::null_node) continue;
        const std::int32_t b = L.labels[ids[k]];
        if(b >= 0 && b != a) adj.push_back({(std::min)(a, b), (std::max)(a, b)});
      }
      // Keep the list short while scanning (neighbouring nodes repeat the same pairs).
      if(adj.size() > 4096) {
        std::sort(adj.begin(), adj.end());
        adj.erase(std::unique(adj.begin(), adj.end()), adj.end());
      }
    }
    std::sort(adj.begin(), adj.end());
    adj.erase(std::unique(adj.begin(), adj.end()), adj.end());
    st.node_visits += L.labels.size();
  }

  const Discretization* d_;
  const TensorField* m_;
  Solver fim_;
  std::vector<std::uint8_t> region_, covered_;
  /// \endcond
};

/*!
\ingroup PkgAnisotropicGeodesicFunctions

\brief Segments a domain into multi-level local shape clusters and writes the labels of the finest
level to `label_map`: the one-shot form of `Shape_cluster_segmentation`.

\tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or `CGAL::Parallel_if_available_tag`
\tparam Discretization a model of `FimDiscretization`
\tparam TensorField a model of `TensorField`
\tparam LabelMap a writable property map with key `Discretization::Node_index` and an integer value
\tparam NamedParameters a sequence of named parameters

\param d the discretization
\param m the tensor field
\param label_map receives the label of every node at the finest level
\param np an optional sequence of named parameters among the ones listed below

\cgalNamedParamsBegin
  \cgalParamNBegin{cluster_radius}
    \cgalParamDescription{`Shape_cluster_options::epsilons`: the radius `epsilon` of one level, or a
    range of radii `epsilon_0 > epsilon_1 > ...`, one per level}
    \cgalParamType{`FT` or a range of `FT`}
    \cgalParamDefault{the radius given by `algorithm` and `number_of_levels` levels}
  \cgalParamNEnd
  \cgalParamNBegin{algorithm}
    \cgalParamDescription{`Shape_cluster_options::radius`, the reading of the default radius}
    \cgalParamType{`Shape_cluster_radius`}
    \cgalParamDefault{`Shape_cluster_radius::PER_SEED`}
  \cgalParamNEnd
  \cgalParamNBegin{number_of_levels}
    \cgalParamDescription{`Shape_cluster_options::number_of_levels`, the number of levels when no radius is given}
    \cgalParamType{`int`}
    \cgalParamDefault{1}
  \cgalParamNEnd
  \cgalParamNBegin{scalar_map}
    \cgalParamDescription{the seed key: seeds are taken in increasing key order}
    \cgalParamType{a readable property map from `Node_index` to `FT`}
    \cgalParamDefault{`g1 g2` for a metric with `eigenvalues(n)`, else the node order}
  \cgalParamNEnd
  \cgalParamNBegin{tolerance}
    \cgalParamDescription{the solver tolerance `Fim_options::tolerance`}
    \cgalParamType{`FT`}
    \cgalParamDefault{1e-12}
  \cgalParamNEnd
\cgalNamedParamsEnd

\returns the segmentation (all levels, seeds, radii, adjacency, statistics)
\throws Invalid_input as `Shape_cluster_segmentation::segment()`
*/
template <class ConcurrencyTag = CGAL::Parallel_if_available_tag, class Discretization, class TensorField,
          class LabelMap, class NamedParameters = CGAL::parameters::Default_named_parameters>
Shape_clusters<Discretization>
segment_into_shape_clusters(const Discretization& d, const TensorField& m, LabelMap label_map,
                            const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef typename Discretization::FT FT;
  // The named parameters onto the options (the defaults are those of the struct).
  internal::reject_renamed_parameters<NamedParameters>();
  Shape_cluster_options<FT> o;
  o.solver.tolerance = choose_parameter(get_parameter(np, internal::np_tags::tolerance), o.solver.tolerance);
  o.radius = choose_parameter(get_parameter(np, CGAL::internal_np::algorithm), o.radius);
  o.number_of_levels = choose_parameter(get_parameter(np, internal::np_tags::number_of_levels), o.number_of_levels);
  const auto eps = get_parameter(np, internal::np_tags::cluster_radius);
  typedef std::decay_t<decltype(eps)> Eps;
  if constexpr(std::is_same<Eps, CGAL::internal_np::Param_not_found>::value) {
    // default radius
  } else if constexpr(std::is_arithmetic<Eps>::value || std::is_convertible<Eps, FT>::value) {
    o.epsilons.push_back(FT(eps));
  } else {
    for(const auto& e : eps) o.epsilons.push_back(FT(e));
  }
  Shape_cluster_segmentation<Discretization, TensorField, ConcurrencyTag> seg(d, m);
  const auto key = get_parameter(np, CGAL::internal_np::scalar_map);
  Shape_clusters<Discretization> res = [&] {
    if constexpr(std::is_same<std::decay_t<decltype(key)>, CGAL::internal_np::Param_not_found>::value) return seg.segment(o);
    else return seg.segment(key, o);
  }();
  res.copy_labels(res.number_of_levels() - 1, label_map);
  return res;
}

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_SEGMENTATION_SEGMENT_INTO_SHAPE_CLUSTERS_H
