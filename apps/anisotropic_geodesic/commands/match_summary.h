// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// The shapes that `match` compares, read from the summary.json that `segment` wrote, through
// checked access: a missing key, a wrong type, a negative count or eigenvalue, a duplicate label
// is a Usage_error naming the option, the file and the key (never a raw JSON type error, a null
// dereference, or a signature silently taken as zero).

#ifndef AG_CLI_MATCH_SUMMARY_H
#define AG_CLI_MATCH_SUMMARY_H

#include "output/output.h"

#include <CGAL/Anisotropic_geodesic/Signature/shape_cluster_signature.h>

#include <string>
#include <vector>

namespace ag_cli {

/// One segmented shape: where it came from and the signatures of the clusters of one level.
struct Match_shape
{
  std::string option;
  std::string source;
  std::string name;
  int level = 0;
  int finest_level = 0;  // the last level of the summary (pictures exist for it only)
  std::vector<CGAL::Anisotropic_geodesic::Shape_cluster_signature<double>> clusters;
};

/// The clusters of `level` (the finest when negative) of the summary `j` that `--option given` names.
Match_shape shape_from_summary(const Json& j, const std::string& option, const std::string& given, int level);

/// Reads `given` (a folder with a summary.json, or the file) and calls shape_from_summary().
Match_shape read_match_shape(const std::string& option, const std::string& given, int level);

} // namespace ag_cli

#endif // AG_CLI_MATCH_SUMMARY_H
