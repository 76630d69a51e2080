#!/usr/bin/env bash
# The library dependency graph of docs/overview.md, generated from CMake's
# own view of the targets (cmake --graphviz), so that the picture cannot drift
# from the build.
#
#   scripts/dependency_graph.sh           rewrite the graph in docs/overview.md
#   scripts/dependency_graph.sh --check   exit 1 if the committed graph differs
#                                         or if an arrow points upward
#   scripts/dependency_graph.sh --check-dot FILE
#                                         the layer check alone on a DOT file
#                                         (the test of the check itself)
#
# Configures the source tree once more in a scratch folder (the libraries and
# the program only, no tests or benchmarks) and converts the DOT file into a
# Mermaid graph between the markers
#   <!-- dependency-graph:begin --> ... <!-- dependency-graph:end -->
# The layers, bottom up: core <- problems <- solvers (the solver base, every
# backend and the bundle) <- control <- experiments (with reproduce) <- cli,
# and the Python module (python/) beside cli at the top.
# An arrow from a library to one of a higher layer is an error, and so is a
# catchopt target that belongs to no layer (add it to LAYERS below).
set -euo pipefail

usage() { echo "usage: $0 [--check | --check-dot FILE]" >&2; exit 2; }
mode=write
dot=""
case "${1:-}" in
  --check) mode=check ;;
  --check-dot) mode=layers; dot="${2:-}"; [[ -n "$dot" ]] || usage ;;
  "") ;;
  *) usage ;;
esac

source_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
doc="$source_dir/docs/overview.md"
scratch="$(mktemp -d "${TMPDIR:-/tmp}/catchopt_graph.XXXXXX")"
trap 'rm -rf "$scratch"' EXIT

if [[ -z "$dot" ]]; then
  dot="$scratch/graph.dot"
  if ! cmake -S "$source_dir" -B "$scratch" -DCATCHOPT_BUILD_TESTS=OFF -DCATCHOPT_BUILD_BENCHMARKS=OFF \
       --graphviz="$dot" >"$scratch/configure.log" 2>&1; then
    cat "$scratch/configure.log" >&2
    echo "dependency_graph: cmake configure failed" >&2
    exit 2
  fi
fi

python3 - "$dot" "$doc" "$mode" <<'PY'
import re
import sys

dot_path, doc_path, mode = sys.argv[1:4]

# Layer of each catchopt target, bottom (0) to top.
LAYERS = [
    ("core", lambda t: t == "catchopt_core"),
    ("problems", lambda t: t == "catchopt_problems"),
    ("solvers", lambda t: t == "catchopt_solvers" or t.startswith("catchopt_solver_")),
    ("control", lambda t: t == "catchopt_control"),
    ("experiments", lambda t: t in ("catchopt_experiments", "catchopt_reproduce")),
    ("cli", lambda t: t == "catchopt"),
    ("python", lambda t: t == "catchopt_python"),
]
# Build plumbing, not a library of the graph; catchopt_all is the installed
# package's catchopt::catchopt, every library bundled (cmake/CatchoptInstall.cmake).
IGNORED = {"catchopt_warnings", "catchopt_all"}
# Third-party targets under the names a reader knows.
THIRD_PARTY = {
    "Eigen3::Eigen": "Eigen", "PkgConfig::URDFDOM": "urdfdom", "PkgConfig::TINYXML": "TinyXML",
    "Ceres::ceres": "Ceres", "PkgConfig::IPOPT": "Ipopt", "PkgConfig::NLOPT": "NLopt",
    "yaml-cpp": "yaml-cpp", "nlohmann_json::nlohmann_json": "nlohmann_json", "SQLite::SQLite3": "SQLite",
    "CLI11::CLI11": "CLI11", "Threads::Threads": "Threads",
    "pybind11::module": "pybind11", "pybind11::headers": "pybind11", "Python3::Module": "Python",
}

labels = {}
edges = []
for line in open(dot_path, encoding="utf-8"):
    node = re.match(r'\s*"(node\d+)" \[ label = "([^"\\]+)', line)
    if node:
        labels[node.group(1)] = node.group(2)
        continue
    edge = re.match(r'\s*"(node\d+)" -> "(node\d+)"', line)
    if edge:
        edges.append((edge.group(1), edge.group(2)))

def is_own(name):
    return (name == "catchopt" or name.startswith("catchopt_")) and name not in IGNORED

def layer_of(name):
    for index, (_, belongs) in enumerate(LAYERS):
        if belongs(name):
            return index
    return None

errors = []
own = sorted({labels[n] for n in labels if is_own(labels[n])})
for name in own:
    if layer_of(name) is None:
        errors.append(f"{name}: belongs to no layer (scripts/dependency_graph.sh, LAYERS)")

links = set()
third_party = {name: set() for name in own}
for a, b in edges:
    source, target = labels[a], labels[b]
    if not is_own(source):
        continue
    if is_own(target):
        links.add((source, target))
        ls, lt = layer_of(source), layer_of(target)
        if ls is not None and lt is not None and lt > ls:
            errors.append(f"{source} ({LAYERS[ls][0]}) -> {target} ({LAYERS[lt][0]}): the arrow points upward")
    elif target not in IGNORED:
        third_party[source].add(THIRD_PARTY.get(target, target))

def node_id(name):
    return name.replace("catchopt_", "") if name != "catchopt" else "catchopt_program"

lines = ["```mermaid", "flowchart TD"]
for index in reversed(range(len(LAYERS))):
    members = [n for n in own if layer_of(n) == index]
    if not members:
        continue
    lines.append(f"  subgraph {LAYERS[index][0]}_layer [{LAYERS[index][0]}]")
    for name in members:
        extra = ", ".join(sorted(third_party[name]))
        text = name + (f"<br/><small>{extra}</small>" if extra else "")
        lines.append(f'    {node_id(name)}["{text}"]')
    lines.append("  end")
for source, target in sorted(links):
    lines.append(f"  {node_id(source)} --> {node_id(target)}")
lines.append("```")
graph = "\n".join(lines) + "\n"

for error in errors:
    print("dependency_graph: " + error, file=sys.stderr)
if mode == "layers":
    sys.exit(1 if errors else 0)

BEGIN, END = "<!-- dependency-graph:begin -->\n", "<!-- dependency-graph:end -->"
text = open(doc_path, encoding="utf-8").read()
start, stop = text.find(BEGIN), text.find(END)
if start < 0 or stop < start:
    print(f"{doc_path}: the markers {BEGIN.strip()} ... {END} are missing", file=sys.stderr)
    sys.exit(2)
updated = text[: start + len(BEGIN)] + graph + text[stop:]

if mode == "check":
    if updated != text:
        print(f"dependency_graph: {doc_path} differs from the build's graph; run scripts/dependency_graph.sh",
              file=sys.stderr)
        errors.append("stale doc")
    sys.exit(1 if errors else 0)
if updated != text:
    open(doc_path, "w", encoding="utf-8").write(updated)
sys.exit(1 if errors else 0)
PY
