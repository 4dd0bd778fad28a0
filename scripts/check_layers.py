#!/usr/bin/env python3
"""Checks the layers of the package's headers (manual, section "Architecture").

    domain -> geometry -> metric -> discretization -> local update -> solver -> field
           -> path / segmentation -> signature;   IO beside

A header may include the package's headers of its own layer and of earlier layers, and the base
(Errors.h, Anisotropic_geodesic_traits.h, internal/), which includes only the base. Path and
Segmentation share a rank but are siblings: neither includes the other. IO may include any layer;
no layer includes IO. The umbrella header CGAL/Anisotropic_geodesic.h lists its headers in layer
order and lists every public header.

    python3 scripts/check_layers.py [include_dir]   # exit 1 and one line per violation
    python3 scripts/check_layers.py --self-test     # checks that the checker finds violations
"""
import os
import re
import sys
import tempfile

PACKAGE = "CGAL/Anisotropic_geodesic"
UMBRELLA = "CGAL/Anisotropic_geodesic.h"

# Layer of the first folder below CGAL/Anisotropic_geodesic/ (rank, name). Top-level headers
# other than the base are the one-shot entry points, which return a field.
FOLDERS = {
    "Domain": (1, "domain"),
    "Geometry": (2, "geometry"),
    "Predicates": (2, "geometry"),
    "Metric": (3, "metric"),
    "Discretization": (4, "discretization"),
    "Local_update": (5, "local update"),
    "Solver": (6, "solver"),
    "Field": (7, "field"),
    "Path": (8, "path"),
    "Segmentation": (8, "segmentation"),
    "Signature": (9, "signature"),
    "IO": (10, "IO"),
}
BASE = (0, "base")
BASE_FILES = {"Errors.h", "Anisotropic_geodesic_traits.h", "Named_parameters.h"}
ENTRY = (7, "field")
# The one include against the order, and why it makes no cycle.
EXCEPTIONS = {
    ("Solver/Fast_iterative_method.h", "Field/Distance_field.h"):
        "the solver returns the field it fills; Distance_field includes only Solver/Fim_options.h",
}
INCLUDE = re.compile(r'^\s*#\s*include\s*<(' + re.escape(PACKAGE) + r'/[^>]+)>', re.M)


def layer_of(rel):
    """The layer of a header given by its path below CGAL/Anisotropic_geodesic/."""
    parts = rel.split("/")
    if len(parts) == 1:
        return BASE if parts[0] in BASE_FILES else ENTRY
    if parts[0] == "internal":
        return BASE
    if parts[0] not in FOLDERS:
        raise ValueError("check_layers: folder '%s' of %s has no layer; add it to FOLDERS" % (parts[0], rel))
    return FOLDERS[parts[0]]


def allowed(src, dst):
    """Whether a header of layer `src` may include one of layer `dst`."""
    if src == BASE:
        return dst == BASE
    if dst[1] == "IO":
        return src[1] == "IO"
    if src[0] == dst[0]:
        return src[1] == dst[1]  # siblings (path, segmentation) do not include each other
    return dst[0] < src[0]


def headers(root):
    top = os.path.join(root, PACKAGE)
    for d, _, files in os.walk(top):
        for f in files:
            if f.endswith(".h"):
                p = os.path.join(d, f)
                yield os.path.relpath(p, top).replace(os.sep, "/"), p


def check(root):
    problems = []
    public = []
    for rel, path in sorted(headers(root)):
        src = layer_of(rel)
        if "/internal/" not in "/" + rel and src != BASE:
            public.append(rel)
        with open(path, encoding="utf-8") as f:
            text = f.read()
        for m in INCLUDE.finditer(text):
            inc = m.group(1)[len(PACKAGE) + 1:]
            if not os.path.exists(os.path.join(root, PACKAGE, inc)):
                problems.append("%s includes %s, which does not exist" % (rel, inc))
                continue
            dst = layer_of(inc)
            if not allowed(src, dst) and (rel, inc) not in EXCEPTIONS:
                problems.append("%s (layer %s) includes %s (layer %s): a later layer or a sibling"
                                % (rel, src[1], inc, dst[1]))
    umbrella = os.path.join(root, UMBRELLA)
    if os.path.exists(umbrella):
        with open(umbrella, encoding="utf-8") as f:
            listed = [m.group(1)[len(PACKAGE) + 1:] for m in INCLUDE.finditer(f.read())]
        last = BASE
        for inc in listed:
            if not os.path.exists(os.path.join(root, PACKAGE, inc)):
                problems.append("%s includes %s, which does not exist" % (UMBRELLA, inc))
                continue
            lay = layer_of(inc)
            if lay[0] < last[0]:
                problems.append("%s lists %s (layer %s) after a header of layer %s: order it by layer"
                                % (UMBRELLA, inc, lay[1], last[1]))
            last = max(last, lay)
        for rel in public:
            if rel not in listed:
                problems.append("%s does not include the public header %s" % (UMBRELLA, rel))
    return problems


def write(root, rel, text):
    p = os.path.join(root, PACKAGE, rel)
    os.makedirs(os.path.dirname(p), exist_ok=True)
    with open(p, "w", encoding="utf-8") as f:
        f.write(text)


def self_test():
    """A tree with one violation of each kind must give exactly these problems; a clean one none."""
    inc = "#include <" + PACKAGE + "/%s>\n"
    with tempfile.TemporaryDirectory() as root:
        write(root, "Errors.h", "")
        write(root, "Domain/A.h", inc % "Errors.h")
        write(root, "Metric/M.h", inc % "Domain/A.h")
        write(root, "Solver/S.h", inc % "Metric/M.h")
        write(root, "Path/P.h", inc % "Solver/S.h")
        write(root, "IO/W.h", inc % "Path/P.h")
        with open(os.path.join(root, UMBRELLA), "w") as f:
            f.write("".join(inc % h for h in ("Domain/A.h", "Metric/M.h", "Solver/S.h", "Path/P.h", "IO/W.h")))
        clean = check(root)
        if clean:
            print("check_layers self-test: a clean tree gave", clean)
            return 1
        write(root, "Domain/A.h", inc % "Metric/M.h")               # later layer
        write(root, "Segmentation/G.h", inc % "Path/P.h")           # sibling
        write(root, "Metric/M.h", inc % "IO/W.h")                   # IO from a layer
        with open(os.path.join(root, UMBRELLA), "w") as f:          # wrong order, one missing
            f.write("".join(inc % h for h in ("Metric/M.h", "Domain/A.h", "Solver/S.h", "Path/P.h", "IO/W.h")))
        found = check(root)
        expected = ["Domain/A.h (layer domain) includes Metric/M.h",
                    "Metric/M.h (layer metric) includes IO/W.h",
                    "Segmentation/G.h (layer segmentation) includes Path/P.h",
                    "lists Domain/A.h (layer domain) after a header of layer metric",
                    "does not include the public header Segmentation/G.h"]
        missing = [e for e in expected if not any(e in p for p in found)]
        if missing or len(found) != len(expected):
            print("check_layers self-test: expected", expected, "found", found)
            return 1
    print("check_layers self-test: %d violations found as expected" % len(expected))
    return 0


def main(argv):
    if len(argv) > 1 and argv[1] == "--self-test":
        return self_test()
    root = argv[1] if len(argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "include")
    problems = check(root)
    for p in problems:
        print("check_layers:", p)
    if not problems:
        print("check_layers: %d headers, every include goes to its own or an earlier layer"
              % sum(1 for _ in headers(root)))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
