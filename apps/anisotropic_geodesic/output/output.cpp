// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#include "output/output.h"

#include "commands/cli_error.h"

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>
#include <vector>

namespace ag_cli {

namespace fs = std::filesystem;

void prepare_output_directory(const std::string& directory, const std::string& option)
{
  if(directory.empty())
    throw Usage_error(bad_argument(option, directory, "the output directory name is empty"));
  std::error_code ec;
  const fs::path dir(directory);
  if(fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw Usage_error(bad_argument(option, directory, "exists and is not a directory"));
  fs::create_directories(dir, ec);
  if(ec)
    throw Usage_error(bad_argument(option, directory, "cannot create the directory: " + ec.message()));
  // Creating a file is the only reliable test of writability (permissions, read-only mounts, root).
  const fs::path probe = dir / ".anisotropic_geodesic_write_test";
  {
    std::ofstream os(probe);
    if(!os || !(os << "ok") || !os.flush())
      throw Usage_error(bad_argument(option, directory, "the directory is not writable"));
  }
  fs::remove(probe, ec);
}

std::string join_path(const std::string& directory, const std::string& name)
{
  return (fs::path(directory) / name).string();
}

void write_text(const std::string& path, const std::string& text)
{
  std::ofstream os(path, std::ios::binary);
  if(!os || !(os << text) || !os.flush())
    throw std::runtime_error("cannot write '" + path + "'");
}

void write_json(const std::string& path, const Json& j)
{
  write_text(path, j.dump(2) + "\n");
}

double nice_step(double max, int count)
{
  if(!(max > 0) || !std::isfinite(max)) return 1;
  const double raw = max / count;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  double best = p;
  for(double m : {2.0, 2.5, 5.0, 10.0})
    if(std::abs(std::log(m * p / raw)) < std::abs(std::log(best / raw))) best = m * p;
  return best;
}

std::string find_data(const std::string& relative)
{
  std::vector<std::string> roots;
  if(const char* env = std::getenv("AG_DATA_CACHE")) roots.push_back(env);
  roots.push_back("data/cache");
  char exe[4096];
  const ssize_t n = readlink("/proc/self/exe", exe, sizeof(exe) - 1);
  if(n > 0) {
    std::string e(exe, std::size_t(n));
    for(int up = 0; up < 3 && e.find('/') != std::string::npos; ++up) e = e.substr(0, e.rfind('/'));
    roots.push_back(e + "/data/cache");
  }
  for(const std::string& r : roots)
    if(std::ifstream(r + "/" + relative).good()) return r + "/" + relative;
  return "";
}

} // namespace ag_cli
