// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#include "commands/match_summary.h"

#include "commands/cli_error.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

namespace ag_cli {

namespace {

// Every access names the key path ("segments[3].signature.eigenvalues[1]") in its error.
class Checked_summary
{
public:
  Checked_summary(const std::string& option, const std::string& given) : option_(option), given_(given) {}

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const
  {
    throw Usage_error(bad_argument(option_, given_, "key '" + key + "' " + problem));
  }

  const Json& at(const Json& j, const std::string& path, const std::string& key) const
  {
    if(!j.is_object()) fail(path, "is not an object");
    const auto it = j.find(key);
    if(it == j.end()) fail(join(path, key), "is missing (make the summary with `anisotropic_geodesic segment`)");
    return *it;
  }

  const Json& array_at(const Json& j, const std::string& path, const std::string& key, std::size_t size) const
  {
    const Json& a = at(j, path, key);
    if(!a.is_array()) fail(join(path, key), "is not an array");
    if(size > 0 && a.size() != size) fail(join(path, key), "has " + std::to_string(a.size()) + " entries, not " + std::to_string(size));
    return a;
  }

  double number(const Json& v, const std::string& key, double lo) const
  {
    if(v.is_null()) fail(key, "is null (a value that was not finite when written)");
    if(!v.is_number()) fail(key, "is not a number");
    const double x = v.get<double>();
    if(!std::isfinite(x)) fail(key, "is not finite");
    if(x < lo) {
      std::ostringstream s;
      s << "= " << x << " is negative";
      fail(key, s.str());
    }
    return x;
  }

  long long integer(const Json& v, const std::string& key, long long lo, long long hi) const
  {
    if(!v.is_number_integer()) fail(key, "is not an integer");
    const bool too_large = v.is_number_unsigned() && v.get<unsigned long long>() > static_cast<unsigned long long>(hi);
    const long long x = too_large ? hi : v.get<long long>();
    if(too_large || x < lo || x > hi)
      fail(key, "= " + v.dump() + " is not between " + std::to_string(lo) + " and " + std::to_string(hi));
    return x;
  }

  static std::string join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

private:
  std::string option_, given_;
};

// DIR (a folder with summary.json) or the summary file itself.
std::string summary_path(const std::string& given)
{
  const std::string in_dir = join_path(given, "summary.json");
  if(std::ifstream(in_dir).good()) return in_dir;
  return given;
}

} // namespace

Match_shape shape_from_summary(const Json& j, const std::string& option, const std::string& given, int level)
{
  typedef CGAL::Anisotropic_geodesic::Shape_cluster_signature<double> Signature;
  const Checked_summary c(option, given);
  Match_shape s;
  s.option = option;
  s.source = given;
  const int int_max = std::numeric_limits<int>::max();
  const int levels = int(c.integer(c.at(c.at(j, "", "segmentation"), "segmentation", "levels"), "segmentation.levels", 1, 1000));
  s.level = level < 0 ? levels - 1 : level;
  s.finest_level = levels - 1;
  if(s.level >= levels)
    throw Usage_error(bad_argument("level", std::to_string(level), "'" + given + "' has levels 0.." + std::to_string(levels - 1)));
  s.name = given;
  if(j.is_object() && j.contains("domain") && j["domain"].is_object() && j["domain"].contains("spec") &&
     j["domain"]["spec"].is_string())
    s.name = j["domain"]["spec"].get<std::string>();
  const Json& segments = c.array_at(j, "", "segments", 0);
  std::set<int> labels;
  for(std::size_t i = 0; i < segments.size(); ++i) {
    const Json& seg = segments[i];
    const std::string p = "segments[" + std::to_string(i) + "]";
    if(int(c.integer(c.at(seg, p, "level"), p + ".level", 0, levels - 1)) != s.level) continue;
    Signature sg;
    sg.label = int(c.integer(c.at(seg, p, "label"), p + ".label", 0, int_max));
    if(!labels.insert(sg.label).second) c.fail(p + ".label", "= " + std::to_string(sg.label) + " repeats a label of level " + std::to_string(s.level));
    sg.number_of_nodes = std::size_t(c.integer(c.at(seg, p, "nodes"), p + ".nodes", 0, std::numeric_limits<long long>::max() / 2));
    sg.area = c.number(c.at(seg, p, "area"), p + ".area", 0);
    const Json& signature = c.at(seg, p, "signature");
    const std::string q = p + ".signature";
    const Json& ev = c.array_at(signature, q, "eigenvalues", 4);
    const Json& mean = c.array_at(signature, q, "mean", 4);
    for(std::size_t k = 0; k < 4; ++k) {
      // The eigenvalues of a covariance are not negative.
      sg.eigenvalues[k] = c.number(ev[k], q + ".eigenvalues[" + std::to_string(k) + "]", 0);
      sg.mean[int(k)] = c.number(mean[k], q + ".mean[" + std::to_string(k) + "]", -std::numeric_limits<double>::infinity());
    }
    s.clusters.push_back(sg);
  }
  std::sort(s.clusters.begin(), s.clusters.end(), [](const Signature& a, const Signature& b) { return a.label < b.label; });
  if(s.clusters.empty()) throw Usage_error(bad_argument(option, given, "has no segments at level " + std::to_string(s.level)));
  return s;
}

Match_shape read_match_shape(const std::string& option, const std::string& given, int level)
{
  const std::string path = summary_path(given);
  std::ifstream in(path);
  if(!in) throw Usage_error(bad_argument(option, given, "no such folder with a summary.json, nor a readable file"));
  Json j;
  try {
    j = Json::parse(in);
  } catch(const std::exception& e) {
    throw Usage_error(bad_argument(option, given, std::string("not a JSON summary: ") + e.what()));
  }
  if(!j.is_object() || !j.contains("segments") || !j.contains("segmentation"))
    throw Usage_error(bad_argument(option, given, "has no segments: make it with `anisotropic_geodesic segment`"));
  return shape_from_summary(j, option, given, level);
}

} // namespace ag_cli
