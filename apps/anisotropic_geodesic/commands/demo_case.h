// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// One case of `anisotropic_geodesic demo`. The gallery (demo_gallery.cpp) lists the cases by
// domain; the demo runs them in turn into their own subfolders and shows them by group in
// index.html.

#ifndef AG_CLI_DEMO_CASE_H
#define AG_CLI_DEMO_CASE_H

#include "output/output.h"
#include "run/settings.h"

#include <functional>
#include <string>
#include <vector>

namespace ag_cli {

/// A demo case: its folder name, its group (cases of a group are shown side by side), the run
/// into a folder, and one caption line from its summary.
struct Demo_case
{
  std::string name;
  std::string group;
  std::function<Json(const Output_target&)> run;
  std::function<std::string(const Json&)> caption;
};

/*!
The cases of the demo, by group: the plane, parametric surfaces, implicit surfaces and volume
images (`implicit_torus`, `skull`, `brain`), triangle meshes (`cactus`, `bunny`), shape clusters
and their matching. A case whose data file (data/cache/, scripts/fetch_data.sh) is missing is
left out with a line on stdout. `common` carries the demo's --threads and --verbose.
*/
std::vector<Demo_case> demo_cases(const Solver_settings& common);

} // namespace ag_cli

#endif // AG_CLI_DEMO_CASE_H
