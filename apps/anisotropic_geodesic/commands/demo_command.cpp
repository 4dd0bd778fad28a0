// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// `anisotropic_geodesic demo`: the gallery of built-in cases (demo_gallery.cpp), each run into
// its own subfolder (summary.json, VTI, PNG), and an index.html that shows the pictures by group.

#include "commands/cli_error.h"
#include "commands/commands.h"
#include "commands/common_options.h"
#include "commands/demo_case.h"
#include "commands/parse_arguments.h"
#include "output/output.h"

#include <chrono>
#include <functional>
#include <iostream>
#include <sstream>

namespace ag_cli {

namespace {

std::string html_escape(const std::string& s)
{
  std::string r;
  for(char c : s) {
    switch(c) {
      case '&': r += "&amp;"; break;
      case '<': r += "&lt;"; break;
      case '>': r += "&gt;"; break;
      case '"': r += "&quot;"; break;
      default: r += c;
    }
  }
  return r;
}

struct Demo_result
{
  std::string name, group, caption, picture;
};

std::string index_html(const std::vector<Demo_result>& results)
{
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>anisotropic_geodesic demo</title>\n"
       "<style>body{font-family:sans-serif;margin:2em} .row{display:flex;flex-wrap:wrap;gap:1.5em}"
       " figure{margin:0;width:400px} img{width:400px;border:1px solid #ccc}"
       " figcaption{font-size:0.9em}</style></head><body>\n"
       "<h1>anisotropic_geodesic demo</h1>\n"
       "<p>Distance g with sqrt(grad g<sup>T</sup> M grad g) = 1 from the white seeds; dark lines are "
       "isolines, white lines separate the seeds' regions. Each picture links to its folder "
       "(summary.json, distance.vti for ParaView).</p>\n";
  std::string group;
  for(const Demo_result& r : results) {
    if(r.group != group) {
      h << (group.empty() ? "" : "</div>\n") << "<h2>" << html_escape(r.group) << "</h2>\n<div class=\"row\">\n";
      group = r.group;
    }
    h << "<figure><a href=\"" << r.name << "/summary.json\">";
    if(!r.picture.empty()) h << "<img src=\"" << r.name << "/" << r.picture << "\" alt=\"" << r.name << "\">";
    else h << r.name;
    h << "</a><figcaption><b>" << html_escape(r.name) << "</b>: " << html_escape(r.caption)
      << "</figcaption></figure>\n";
  }
  if(!group.empty()) h << "</div>\n";
  h << "</body></html>\n";
  return h.str();
}

po::options_description demo_options()
{
  po::options_description d("Options");
  d.add_options()
    ("help,h", "print this help and exit")
    ("out", po::value<std::string>()->default_value("demo_output"), "output directory")
    ("threads", po::value<std::string>(), "threads, 0 for every core (default 0)")
    ("verbose", po::bool_switch(), "progress of each solve on stderr")
    ("only", po::value<std::vector<std::string>>(), "run only the cases whose name contains this text; repeatable "
                                                    "(a match case needs its segment cases)");
  return d;
}

} // namespace

int run_demo(const Invocation& in)
{
  const po::variables_map vm = parse_options(in.args, demo_options());
  if(vm.count("help")) {
    std::cout << "usage: anisotropic_geodesic demo [--out DIR]\n\n"
                 "Runs the built-in cases, each into DIR/<case>/ (summary.json, distance.vti, PNG),\n"
                 "and writes DIR/index.html with the pictures.\n\n"
              << demo_options();
    return 0;
  }
  const std::string dir = vm["out"].as<std::string>();
  Solver_settings common;
  if(vm.count("threads")) common.threads = parse_count("threads", vm["threads"].as<std::string>());
  common.verbose = vm["verbose"].as<bool>();
  prepare_output_directory(dir);
  std::vector<Demo_result> results;
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<std::string> only = repeated_option(vm, "only");
  for(const Demo_case& c : demo_cases(common)) {
    bool wanted = only.empty();
    for(const std::string& o : only) wanted = wanted || c.name.find(o) != std::string::npos;
    if(!wanted) continue;
    Output_target out;
    out.directory = join_path(dir, c.name);
    out.command_line = in.command_line;
    out.title = c.name;
    const Json s = c.run(out);
    Demo_result r{c.name, c.group, c.caption(s), s["picture"].is_null() ? "" : s["picture"]["file"].get<std::string>()};
    const double seconds = s.contains("solver") ? s["solver"]["seconds"].get<double>() : 0.0;
    std::cout << "demo: " << c.name << " (" << seconds << " s): " << r.caption << "\n";
    results.push_back(r);
  }
  write_text(join_path(dir, "index.html"), index_html(results));
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "demo: " << results.size() << " cases in " << total << " s; results in " << dir
            << "/, pictures listed in " << join_path(dir, "index.html") << "\n";
  return 0;
}

} // namespace ag_cli
