// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// libFuzzer harness: the command line's parsers of option values (commands/parse_arguments.cpp)
// on arbitrary text. The first byte picks the parser; a Usage_error naming the option and the
// value is the expected outcome of bad input.

#include "commands/cli_error.h"
#include "commands/parse_arguments.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  using namespace ag_cli;
  if(size < 1) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  const int dimension = 2 + (data[0] >> 7);
  try {
    switch(data[0] % 11) {
      case 0: (void)parse_number("x", text); break;
      case 1: (void)parse_count("x", text); break;
      case 2: (void)parse_numbers("x", text); break;
      case 3: (void)parse_grid_sizes("x", text); break;
      case 4: (void)parse_point("x", text, dimension); break;
      case 5: (void)parse_extent("x", text, dimension); break;
      case 6: (void)parse_periodic_axes("x", text, dimension); break;
      case 7: (void)split_metric_text(text); break;
      case 8: (void)parse_constant_metric("x", text, dimension); break;
      case 9: (void)parse_memory_size("x", text); break;
      default: (void)parse_point_array<3>("x", text); break;
    }
  } catch(const Usage_error&) {
  }
  return 0;
}
