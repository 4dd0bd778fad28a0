// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// libFuzzer harness: the command line's reading of a segment summary.json (match_summary.cpp)
// on arbitrary text, then the matching of the shape with itself. A JSON parse error or a
// Usage_error naming the key is the expected outcome of bad input.

#include "commands/cli_error.h"
#include "commands/match_summary.h"

#include <CGAL/Anisotropic_geodesic/Signature/match_shape_clusters.h>

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  namespace AG = CGAL::Anisotropic_geodesic;
  static const bool limited = (AG::set_memory_limit(std::uint64_t(256) << 20), AG::set_work_limit(1e8), true);
  (void)limited;
  ag_cli::Json j = ag_cli::Json::parse(reinterpret_cast<const char*>(data), reinterpret_cast<const char*>(data) + size,
                                       nullptr, false);
  if(j.is_discarded()) return 0;
  const int level = int(size % 3) - 1;  // the finest, 0 or 1
  try {
    const ag_cli::Match_shape s = ag_cli::shape_from_summary(j, "a", "fuzz.json", level);
    (void)AG::match_shape_clusters(s.clusters, s.clusters);
  } catch(const ag_cli::Usage_error&) {
  } catch(const AG::Invalid_input&) {
  } catch(const AG::Resource_limit&) {
  }
  return 0;
}
