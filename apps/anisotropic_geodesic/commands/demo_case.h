// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// One case of `anisotropic_geodesic demo`. Each domain's command file lists its cases; the demo
// runs them in turn into their own subfolders and shows them by group in index.html.

#ifndef AG_CLI_DEMO_CASE_H
#define AG_CLI_DEMO_CASE_H

#include "output/output.h"
#include "domains/plane_problem.h"

#include <functional>
#include <string>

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

} // namespace ag_cli

#endif // AG_CLI_DEMO_CASE_H
