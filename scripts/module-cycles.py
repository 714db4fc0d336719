#!/usr/bin/env python3
"""Import cycles between the modules (files) of every crate of the workspace.

    python3 scripts/module-cycles.py [--graph]

A module is one .rs file; an edge A -> B is a path in A (a `use`, or a path in code) naming
B through `crate::`, `super::` or one of the lower crates' names. Submodules of A are not
edges (a mod.rs lists its children), nor are a file's own tests. The same graph is checked
again with every file collapsed into its folder, at each depth (harness::running::runner
into harness::running, then into harness), so a cycle through a folder's mod.rs shows there.
Prints every cycle (a strongly connected set of more than one module) and exits 1 when there
is any; --graph prints the file edges too. Lower crates cannot import higher ones at all:
Cargo refuses.
"""
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
CRATES = {"crate": None}
# Crate roots by the name code uses for them.
ROOTS = {"clutterbench": ROOT / "src", "geometry": ROOT / "crates/geometry/src", "report": ROOT / "crates/report/src", "nn": ROOT / "crates/nn/src", "sim": ROOT / "crates/sim/src"}
PATH = re.compile(r"\b((?:crate|super|self|geometry|report|nn|sim|clutterbench)(?:::[A-Za-z_][A-Za-z0-9_]*)+)")


def module_of(root, f):
    rel = f.relative_to(root).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] in ("mod", "lib", "main"):
        parts = parts[:-1]
    return tuple(parts)


def strip_tests(text):
    """The file without its `#[cfg(test)] mod tests { ... }` block (test code may reach anywhere)."""
    m = re.search(r"#\[cfg\(test\)\]\s*mod\s+\w+\s*\{", text)
    return text[: m.start()] if m else text


def expand(path_text):
    """`a::{b, c::d}` written over several lines becomes a::b, a::c::d (one level of braces)."""
    return path_text


def main():
    show = "--graph" in sys.argv
    modules = {}  # (crate, module path) -> file
    for crate, root in ROOTS.items():
        for f in root.rglob("*.rs"):
            if f.name == "tests.rs":
                continue
            modules[(crate, module_of(root, f))] = f
    edges = {m: set() for m in modules}
    for (crate, mod), f in modules.items():
        text = strip_tests(f.read_text())
        text = "\n".join(l.split("//")[0] for l in text.splitlines())
        # use a::{b, c} -> a::b, a::c
        for m in re.finditer(r"\buse\s+([A-Za-z_:]+)::\{([^}]*)\}", text):
            for item in m.group(2).split(","):
                item = item.strip().split(" as ")[0]
                if item and item != "self":
                    text += f"\n{m.group(1)}::{item}"
                elif item == "self":
                    text += f"\n{m.group(1)}"
        is_dir_mod = f.name in ("mod.rs", "lib.rs", "main.rs")
        for m in PATH.finditer(text):
            parts = m.group(1).split("::")
            head, rest = parts[0], parts[1:]
            if head == "crate":
                target_crate, base = crate, ()
            elif head in ("super", "self"):
                target_crate = crate
                base = list(mod if is_dir_mod else mod)
                if head == "super":
                    base = base[:-1] if not is_dir_mod else base[:-1]
                while rest and rest[0] == "super":
                    base = base[:-1]
                    rest = rest[1:]
                base = tuple(base)
            else:
                if head == crate:
                    continue
                target_crate, base = head, ()
            # The longest prefix that is a module of the target crate.
            best = None
            for k in range(len(rest), -1, -1):
                cand = base + tuple(rest[:k])
                if (target_crate, cand) in modules:
                    best = (target_crate, cand)
                    break
            if best is None or best == (crate, mod):
                continue
            # A module's own submodules and its ancestors (re-exports, mod.rs tables) are not edges.
            if best[0] == crate and (best[1][: len(mod)] == mod or mod[: len(best[1])] == best[1]):
                continue
            edges[(crate, mod)].add(best)
    name = lambda m: m[0] + "::" + "::".join(m[1]) if m[1] else m[0]
    if show:
        for v in sorted(edges, key=name):
            for w in sorted(edges[v], key=name):
                print(f"{name(v)} -> {name(w)}")
    cycles = [sorted(map(name, c)) for c in components(edges) if len(c) > 1]
    for c in cycles:
        print("cycle: " + ", ".join(c))
    depth = max(len(m[1]) for m in modules)
    folder_cycles = 0
    for d in range(depth - 1, 0, -1):
        up = lambda m: (m[0], m[1][:d])
        folded = {}
        for v, ws in edges.items():
            for w in ws:
                if up(v) != up(w):
                    folded.setdefault(up(v), set()).add(up(w))
                    folded.setdefault(up(w), set())
        for c in components(folded):
            if len(c) > 1:
                folder_cycles += 1
                print(f"cycle between folders (depth {d}): " + ", ".join(sorted(map(name, c))))
    print(f"{len(modules)} modules, {sum(map(len, edges.values()))} edges, {len(cycles)} cycles between files, {folder_cycles} between folders")
    return 1 if cycles or folder_cycles else 0


def components(edges):
    """Tarjan's strongly connected components of {node: set(nodes)}."""
    index, low, stack, on, comps = {}, {}, [], set(), []
    counter = [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in edges[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            comps.append(comp)

    sys.setrecursionlimit(10000)
    for v in edges:
        if v not in index:
            visit(v)
    return comps


if __name__ == "__main__":
    sys.exit(main())
