#!/usr/bin/env python3
"""The layering test: every #include in the tree crosses module boundaries
only the way docs/architecture.md draws them, and the modules form no cycle.

A module is a folder: runtime (runtime/include/ltl2cbf_rt, the embeddable
runtime), runtime_host (runtime/host: ltl2cbf_rt/host/), grammar, each folder
of compiler/include/ltl2cbf and compiler/src (the compiler's modules), sim,
figures and view (view/include/ltl2cbf/{figures,view}, view/src/...), the CLI
(tools/ltl2cbf) and the Python module (python/src). A file's
includes of another module must be among that module's allowed dependencies
(ALLOWED, transitively closed). Exits 1 with each offending include as
file:line: error: ..., or a cycle.

    python3 tests/layering/check_layers.py [ROOT]      (--edges prints the include graph)
"""
import os
import re
import sys

# Direct dependencies; what a module may include is their transitive closure.
ALLOWED = {
    "runtime": [],                # Eigen only: embeddable, no compiler header
    "support": [],
    "grammar": ["support"],
    "ltl": ["grammar"],
    "automata": ["ltl"],
    "mission": ["ltl"],
    "barrier": ["mission", "runtime"],
    "resolve": ["barrier", "grammar"],
    "geometry": ["barrier", "automata"],
    "plan": ["geometry", "resolve"],
    "emit": ["plan", "runtime_host"],
    "driver": ["plan"],
    "runtime_host": ["runtime"],  # host only: status names, the sparse rows and QP
    "run": ["runtime", "support"],
    "sim": ["plan", "runtime_host", "run"],
    "dds": ["support", "sim", "run", "mission", "plan", "automata", "runtime_host"],  # ROS 2 over Cyclone DDS (dds/)
    "figures": ["plan", "run"],
    "view": ["driver", "run", "runtime_host"],
    "tools": ["driver", "emit", "figures", "sim", "view", "dds"],
    "python": ["driver", "emit", "sim", "dds"],
}

INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"')


def closure(module, seen=None):
    seen = set() if seen is None else seen
    for d in ALLOWED.get(module, []):
        if d not in seen:
            seen.add(d)
            closure(d, seen)
    return seen


def module_of_header(path):
    """The module an include path names, or None (system, Eigen, third party)."""
    if path.startswith("ltl2cbf_rt/host/"):
        return "runtime_host"
    if path.startswith("ltl2cbf_rt/"):
        return "runtime"
    m = re.match(r"ltl2cbf/([a-z_]+)/", path)
    if m:
        return m.group(1)
    if path == "ltl2cbf/driver.hpp":
        return "driver"
    return None


def module_of_file(rel):
    parts = rel.split("/")
    if parts[:2] == ["runtime", "host"]:
        return "runtime_host"
    if parts[0] in ("runtime", "grammar", "sim", "dds", "tools"):
        return parts[0]
    if parts[:2] == ["python", "src"]:
        return "python"
    if parts[:3] == ["view", "include", "ltl2cbf"] or parts[:2] == ["view", "src"]:
        return parts[3] if parts[1] == "include" else parts[2]
    if parts[:3] == ["compiler", "include", "ltl2cbf"]:
        return "driver" if parts[3] == "driver.hpp" else parts[3]
    if parts[:2] == ["compiler", "src"]:
        return parts[2]
    return None


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    root = os.path.abspath(args[0] if args else os.path.join(os.path.dirname(__file__), "..", ".."))
    errors, edges = [], {}
    for top in ("runtime", "grammar", "compiler", "sim", "dds", "view", "tools", "python/src"):
        for dirpath, _, files in os.walk(os.path.join(root, top)):
            for f in sorted(files):
                if not f.endswith((".hpp", ".cpp", ".h", ".c")):
                    continue
                path = os.path.join(dirpath, f)
                rel = os.path.relpath(path, root)
                src = module_of_file(rel)
                if src is None:
                    continue
                if src not in ALLOWED:
                    errors.append("%s:1: error: module '%s' is not in the layering table" % (rel, src))
                    continue
                allowed = closure(src)
                with open(path, encoding="utf-8") as text:
                    for line_no, line in enumerate(text, 1):
                        m = INCLUDE.match(line)
                        if not m:
                            continue
                        dst = module_of_header(m.group(1))
                        if dst is None or dst == src:
                            continue
                        edges.setdefault(src, set()).add(dst)
                        if dst not in allowed:
                            errors.append('%s:%d: error: module %s includes "%s" of module %s, which it may not '
                                          "(it may include: %s)" % (rel, line_no, src, m.group(1), dst,
                                                                    ", ".join(sorted(allowed)) or "nothing"))
    # A cycle among the modules as they are (the table is a DAG; this also
    # catches a table edited into one).
    state = {}

    def visit(m, stack):
        state[m] = 1
        for d in sorted(edges.get(m, ())):
            if state.get(d) == 1:
                errors.append("error: module cycle: %s" % " -> ".join(stack + [m, d]))
            elif d not in state:
                visit(d, stack + [m])
        state[m] = 2

    for m in sorted(edges):
        if m not in state:
            visit(m, [])
    if "--edges" in sys.argv:
        for m in sorted(edges):
            print("%s -> %s" % (m, ", ".join(sorted(edges[m]))))
    for e in errors:
        print(e)
    print("layering: %d modules, %d include edges between modules, %d errors"
          % (len(ALLOWED), sum(len(v) for v in edges.values()), len(errors)))
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
