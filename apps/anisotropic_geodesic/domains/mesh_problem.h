// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// `distance` and `path` on a triangle mesh read from a file (`--mesh FILE`): the problem as read
// from the command line (mesh_options.cpp), the loaded mesh with its locator, and the run through
// the pipeline with the mesh's adapter (mesh_problem.cpp). The loaded mesh is separate from the
// run so that `segment` reuses it.

#ifndef AG_CLI_MESH_PROBLEM_H
#define AG_CLI_MESH_PROBLEM_H

#include "commands/commands.h"
#include "commands/common_options.h"
#include "domains/surface_model.h"
#include "output/output.h"
#include "run/settings.h"

#include <CGAL/Surface_mesh.h>

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ag_cli {

/// The mesh type of the command line.
typedef CGAL::Surface_mesh<Surface_traits::Point_3> Cli_mesh;

/// `--metric isotropic|curvature[:p=..,rings=..,radius=..]|difference[:..,delta_dc=..,mode=..]`, `--delta`,
/// `--delta-relative`.
struct Mesh_metric_spec
{
  /// "isotropic", "curvature" (MC from jet-fitted curvatures) or "difference" (MDC).
  std::string type = "curvature";
  /// The spec as written, for summary.json and captions.
  std::string text = "curvature";
  /// delta of s = 1/(delta + |k|)^p: absolute (1/length) when set ...
  std::optional<double> delta;
  /// ... else relative to the bounding-box diagonal: delta = delta_relative / diagonal, so that a
  /// mesh's scale does not change the metric's anisotropy.
  double delta_relative = 1;
  double exponent = 1;
  /// The jet-fitting neighbourhood: the `rings`-ring, or the vertices within `radius` (> 0).
  int rings = 2;
  double radius = 0;
  /// MDC: delta_DC, and "normalised" or "paper" (raw differences).
  double delta_dc = 0.1;
  std::string mode = "normalised";
};

/// A seed, probe or target: a vertex index ("v:123") or a 3D point ("x,y,z") located on the mesh.
struct Mesh_point_spec
{
  /// As written, for messages.
  std::string text;
  /// The vertex index (for "v:I").
  std::optional<std::size_t> vertex;
  /// The 3D point (for "x,y,z").
  std::array<double, 3> point{{0, 0, 0}};
};

/// Parses "v:I" or "x,y,z"; `option` names the option in errors (the index is checked on load).
Mesh_point_spec parse_mesh_point(const std::string& option, const std::string& text);

/// Reads `--metric`, `--delta`, `--delta-relative` for a mesh.
Mesh_metric_spec parse_mesh_metric(const std::string& metric, const std::optional<std::string>& delta,
                                   const std::optional<std::string>& delta_relative);

/// --metric (default `default_type`), --delta and --delta-relative of `vm` for a mesh.
Mesh_metric_spec read_mesh_metric(const po::variables_map& vm, const std::string& default_type);

/// A problem on a mesh file.
struct Mesh_problem
{
  std::string file;
  /// Loop subdivisions applied after reading (0: none); vertex indices refer to the result
  /// (Loop keeps the indices of the original vertices).
  int subdivisions = 0;
  Mesh_metric_spec metric;
  /// Seed i gets the label i.
  std::vector<Mesh_point_spec> seeds;
  std::vector<Mesh_point_spec> probes;
  /// Path targets (the `path` subcommand).
  std::vector<Mesh_point_spec> targets;
  Solver_settings solver;
  /// "characteristic" (default) or "steepest" (-grad g, for comparison).
  std::string path_direction = "characteristic";
  /// Metrics drawn side by side in compare.png; the main metric first if missing.
  std::vector<Mesh_metric_spec> compare;
  /// The camera of the pictures (see View) and the axis drawn upwards (0 x, 1 y, 2 z).
  double azimuth = 35;
  double elevation = 30;
  int up_axis = 2;
  /// Whether to draw distance.png when compare.png is drawn too (the demo shows compare.png only).
  bool single_picture = true;
};

/// A point located on the mesh: the face and barycentric weights, the point, and the vertex
/// of the face nearest to it (the vertex itself for "v:I").
struct Mesh_location
{
  std::size_t face = 0;
  std::array<std::size_t, 3> face_vertices{{0, 0, 0}};
  std::array<double, 3> weights{{0, 0, 0}};
  std::array<double, 3> point{{0, 0, 0}};
  std::size_t nearest_vertex = 0;
  /// Whether it was given as a vertex index.
  bool is_vertex = false;
  /// The distance from the given point to the located one (0 for a vertex).
  double offset = 0;
};

/// A mesh read from a file, checked, with its AABB locator.
class Loaded_mesh
{
public:
  /*!
  Reads `file` (OFF, PLY, OBJ through `AG::IO::read_triangle_mesh()`, which checks every index), applies
  `subdivisions` Loop subdivisions, and checks that it is a triangle mesh the solver accepts.
  Throws Usage_error naming `--mesh` and the file: unreadable or empty file, non-triangle faces,
  and what `Triangle_mesh_domain` rejects (non-manifold or isolated vertices, degenerate faces).
  */
  Loaded_mesh(const std::string& file, int subdivisions);
  ~Loaded_mesh();
  Loaded_mesh(const Loaded_mesh&) = delete;
  Loaded_mesh& operator=(const Loaded_mesh&) = delete;

  const Cli_mesh& mesh() const { return mesh_; }
  double bounding_box_diagonal() const { return diagonal_; }
  double mean_edge_length() const { return mean_edge_; }
  /// The summary's "domain" entry (file, counts, components, border edges, sizes).
  Json domain_json() const;

  /// Locates `p` for `option`: a vertex index in range, or a point within a quarter of the
  /// bounding-box diagonal of the mesh; Usage_error naming the option otherwise.
  Mesh_location locate(const std::string& option, const Mesh_point_spec& p) const;

  /// The solver's domain and the locator (defined in mesh_problem.cpp).
  struct Impl;
  const Impl& impl() const { return *impl_; }

private:
  std::string file_;
  int subdivisions_;
  Cli_mesh mesh_;
  double diagonal_ = 0, mean_edge_ = 0;
  std::unique_ptr<Impl> impl_;
};

/*!
Solves `p` on `mesh` and writes into `out.directory`: summary.json, surface.ply (the mesh with
per-vertex distance, colour and label), distance.png (the mesh coloured by distance with
isolines, seeds and paths), with targets path.vtp, with `p.compare` compare.png and a
`comparison` entry. `subcommand` is "distance" or "path".
*/
Json run_mesh_problem(const Mesh_problem& p, const Output_target& out, const std::string& subcommand);

/// The mesh options of `distance`, `path` and `segment`: --mesh, --subdivide, --view, --up.
po::options_description mesh_options();

/// Help text on mesh points and metrics, for --help.
std::string mesh_help();

/// Whether `vm` names a mesh domain (`--mesh`).
bool has_mesh_domain(const po::variables_map& vm);

/// The mesh problem of `vm` (domain, metric, seeds, probes, targets, solver, view).
Mesh_problem read_mesh_problem(const po::variables_map& vm);

/// `distance` or `path` (`subcommand`) on `--mesh`, parsed into `vm`: the run into --out and a
/// few lines on stdout.
int run_mesh_subcommand(const po::variables_map& vm, const Invocation& in, const std::string& subcommand);

} // namespace ag_cli

#endif // AG_CLI_MESH_PROBLEM_H
