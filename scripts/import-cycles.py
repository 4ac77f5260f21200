#!/usr/bin/env python3
"""File-level import cycles in a Rust crate's src/ (no dependencies).

A file depends on another when it names an item of it by path: a `use`
tree starting with `crate::`, `super::` or `self::` (or a child module of
its own, `use init::X` in a mod.rs), or an inline path `crate::a::b::Item`
/ `super::x::Item` in code. A path is resolved to the file of the longest
module prefix it names; an item that module only re-exports (`pub use
child::Item`) is followed to the file that defines it, so a facade mod.rs
does not fold its children into one cycle. Test modules (`#[cfg(test)] mod
... { }`) are left out by default: tests may use what sits above the code
they test. `--with-tests` counts them too.

Prints every cycle (each strongly connected component of more than one
file, with the edges inside it and a line where each edge is made) and exits
1 if there is any, 0 if none.

Usage: scripts/import-cycles.py [--with-tests] [SRC_DIR]   (default: src)
       scripts/import-cycles.py --self-test   (checks the script on small trees)
"""

import os
import re
import sys

IDENT = r"[A-Za-z_][A-Za-z0-9_]*"


def strip_comments_and_strings(text):
    """Blanks comments, string and char literals (keeping newlines), so
    that braces and paths inside them are not read as code."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            depth, j = 1, i + 2
            while j < n and depth:
                if text.startswith("/*", j):
                    depth, j = depth + 1, j + 2
                elif text.startswith("*/", j):
                    depth, j = depth - 1, j + 2
                else:
                    j += 1
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif re.match(r'(b?r#*")', text[i:i + 8]) and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            m = re.match(r'b?r(#*)"', text[i:])
            close = '"' + m.group(1)
            j = text.find(close, i + m.end())
            j = n if j < 0 else j + len(close)
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c == '"' or (c == "b" and text.startswith('b"', i) and (i == 0 or not text[i - 1].isalnum())):
            j = i + (2 if c == "b" else 1)
            while j < n and text[j] != '"':
                j += 2 if text[j] == "\\" else 1
            j += 1
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c == "'":
            # A char literal ('a', '\n', '\u{..}'), not a lifetime ('a).
            m = re.match(r"'(\\(u\{[0-9a-fA-F]+\}|x[0-9a-fA-F]{2}|.)|[^\\'])'", text[i:])
            if m:
                out.append(" " * m.end())
                i += m.end()
            else:
                out.append(c)
                i += 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def module_of(src, path):
    """`src/a/b.rs` -> ['a', 'b']; `src/a/mod.rs` -> ['a']; lib.rs -> []."""
    rel = os.path.relpath(path, src)[:-3].split(os.sep)
    if rel[-1] == "mod" or (len(rel) == 1 and rel[0] in ("lib", "main")):
        rel = rel[:-1]
    return rel


def expand_use_tree(tree):
    """`a::{b, c::{d, e as f}, self}` -> [['a','b'], ['a','c','d'], ['a','c','e'], ['a']]."""
    tree = re.sub(r"\s+as\s+" + IDENT, "", tree)
    tree = re.sub(r"\s+", "", tree)
    out = []

    def walk(prefix, s):
        # split s at top-level commas
        parts, depth, cur = [], 0, ""
        for ch in s:
            if ch == "{":
                depth += 1
            elif ch == "}":
                depth -= 1
            if ch == "," and depth == 0:
                parts.append(cur)
                cur = ""
            else:
                cur += ch
        if cur:
            parts.append(cur)
        for p in parts:
            if "{" in p:
                head, rest = p.split("{", 1)
                walk(prefix + [x for x in head.split("::") if x], rest[:-1])
            else:
                segs = [x for x in p.split("::") if x]
                if segs == ["self"]:
                    out.append(prefix)
                else:
                    out.append(prefix + segs)

    walk([], tree)
    return out


class File:
    def __init__(self, src, path):
        self.path = path
        self.rel = os.path.relpath(path, os.path.dirname(src))
        self.module = module_of(src, path)
        self.is_dir_module = os.path.basename(path) in ("mod.rs", "lib.rs", "main.rs")
        self.refs = []  # (line, scope module path, segments, is_pub_use)
        self.reexports = {}  # name -> absolute segments, or '*' -> [absolute prefixes]


def scan(src, f, with_tests):
    raw = open(f.path, encoding="utf-8").read()
    text = strip_comments_and_strings(raw)
    # Scopes: inline `mod name {` blocks change what `super::`/`self::` mean.
    token = re.compile(
        r"(#\[cfg\(test\)\]\s*)?(?:\bpub(?:\([^)]*\))?\s+)?\bmod\s+(" + IDENT + r")\s*\{"
        r"|(\bpub(?:\([^)]*\))?\s+)?\buse\s+([^;]+);"
        r"|\{|\}"
        r"|\b((?:crate|super|self)(?:::" + IDENT + r")+)"
    )
    stack = []  # (module path, brace depth at open, is_test)
    depth = 0
    mod = list(f.module)
    skip_until = None
    for m in token.finditer(text):
        line = text.count("\n", 0, m.start()) + 1
        tok = m.group(0)
        if m.group(2):
            is_test = bool(m.group(1))
            depth += 1
            stack.append((mod, depth, is_test))
            mod = mod + [m.group(2)]
            if is_test and not with_tests and skip_until is None:
                skip_until = depth
            continue
        if tok == "{":
            depth += 1
            continue
        if tok == "}":
            if stack and stack[-1][1] == depth:
                mod = stack.pop()[0]
            if skip_until is not None and depth == skip_until:
                skip_until = None
            depth -= 1
            continue
        if skip_until is not None:
            continue
        if m.group(4) is not None:
            # `pub(crate) use` re-exports inside the crate as well.
            is_pub = bool(m.group(3))
            for segs in expand_use_tree(m.group(4)):
                f.refs.append((line, mod, segs, is_pub and mod == f.module))
        elif m.group(5):
            f.refs.append((line, mod, m.group(5).split("::"), False))


def absolute(scope, segs, modules):
    """Absolute module-relative segments of a path seen in `scope`, or None
    for a path outside the crate."""
    head = segs[0]
    if head == "crate":
        return segs[1:]
    if head in ("super", "self"):
        base = list(scope)
        i = 0
        while i < len(segs) and segs[i] in ("super", "self"):
            if segs[i] == "super":
                base = base[:-1]
            i += 1
        return base + segs[i:]
    # 2018 relative path: a child module of the scope.
    if tuple(scope + [head]) in modules:
        return scope + segs
    return None


def main():
    if "--self-test" in sys.argv:
        return self_test()
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    return report(args[0] if args else "src", "--with-tests" in sys.argv)


def report(src, with_tests, out=print):
    files = {}
    for root, dirs, names in os.walk(src):
        if os.path.normpath(root) == os.path.normpath(src) and "bin" in dirs:
            dirs.remove("bin")  # src/bin/*: binaries, each its own crate
        for name in sorted(names):
            if name.endswith(".rs"):
                f = File(src, os.path.join(root, name))
                if os.path.basename(f.path) == "main.rs" and os.path.exists(os.path.join(src, "lib.rs")):
                    # The binary is its own crate; its `crate::` is not the lib's.
                    continue
                files[tuple(f.module)] = f
    modules = set(files)
    for f in files.values():
        scan(src, f, with_tests)
    # Re-exports: `pub use` in a module's own scope.
    for f in files.values():
        for _, scope, segs, is_pub in f.refs:
            if not is_pub:
                continue
            a = absolute(scope, segs, modules)
            if a is None:
                continue
            if a and a[-1] == "*":
                f.reexports.setdefault("*", []).append(a[:-1])
            elif a:
                f.reexports[a[-1]] = a

    def resolve(a, seen=()):
        """The file a path's item lives in."""
        k = len(a)
        while k > 0 and tuple(a[:k]) not in modules:
            k -= 1
        target = files.get(tuple(a[:k]))
        if target is None:
            return None
        rest = a[k:]
        if rest and rest[0] != "*" and target.path not in seen:
            nxt = target.reexports.get(rest[0])
            if nxt is not None and nxt != a[:k + 1]:
                return resolve(nxt + rest[1:], seen + (target.path,)) or target
        return target

    edges = {}  # (from rel, to rel) -> first line
    for f in files.values():
        for line, scope, segs, _ in f.refs:
            a = absolute(scope, segs, modules)
            if a is None:
                continue
            t = resolve(a)
            if t is None or t is f:
                continue
            edges.setdefault((f.rel, t.rel), line)
    graph = {}
    for (a, b) in edges:
        graph.setdefault(a, set()).add(b)
    cycles = sccs(sorted({f.rel for f in files.values()}), graph)
    cycles = [c for c in cycles if len(c) > 1]
    if not cycles:
        out("no file-level import cycles in " + src)
        return 0
    for c in sorted(cycles, key=lambda c: sorted(c)):
        members = set(c)
        out("cycle: " + ", ".join(sorted(members)))
        for (a, b), line in sorted(edges.items()):
            if a in members and b in members:
                out(f"  {a}:{line} -> {b}")
    out(f"{len(cycles)} cycle(s)")
    return 1


def self_test():
    """Small trees with a known answer: a cycle through `super::` and an
    inline path, a facade mod.rs whose children use each other through it
    (no cycle), a cycle only a test module makes, and paths in comments and
    strings (ignored)."""
    import tempfile

    cases = [
        (
            "cycle",
            {
                "lib.rs": "pub mod a;\n",
                "a/mod.rs": "pub mod x;\npub mod y;\n",
                "a/x.rs": "use super::y::Y;\npub struct X;\n",
                "a/y.rs": "pub struct Y;\nfn f() -> crate::a::x::X { crate::a::x::X }\n",
            },
            1,
        ),
        (
            "facade",
            {
                "lib.rs": "pub mod a;\n",
                "a/mod.rs": "pub mod x;\npub mod y;\npub use x::X;\npub use y::Y;\n",
                "a/x.rs": "pub struct X;\n",
                "a/y.rs": "use super::X; // crate::a::y\npub struct Y;\nconst S: &str = \"super::y\";\n",
            },
            0,
        ),
        (
            "test-only",
            {
                "lib.rs": "pub mod x;\npub mod y;\n",
                "x.rs": "pub struct X;\n#[cfg(test)]\nmod tests {\n    use crate::y::Y;\n}\n",
                "y.rs": "use crate::x::X;\npub struct Y;\n",
            },
            0,
        ),
    ]
    failed = 0
    for name, tree, want in cases:
        with tempfile.TemporaryDirectory() as d:
            for rel, text in tree.items():
                os.makedirs(os.path.dirname(os.path.join(d, rel)), exist_ok=True)
                with open(os.path.join(d, rel), "w", encoding="utf-8") as f:
                    f.write(text)
            got = report(d, False, out=lambda _: None)
            if got != want:
                print(f"self-test {name}: exit {got}, expected {want}")
                failed += 1
            if name == "test-only" and report(d, True, out=lambda _: None) != 1:
                print("self-test test-only: --with-tests should find the cycle")
                failed += 1
    print("self-test: " + ("ok" if not failed else f"{failed} failure(s)"))
    return 1 if failed else 0


def sccs(nodes, graph):
    """Tarjan's strongly connected components (iterative)."""
    index, low, on, stack, out = {}, {}, set(), [], []
    counter = [0]
    for root in nodes:
        if root in index:
            continue
        work = [(root, iter(sorted(graph.get(root, ()))))]
        index[root] = low[root] = counter[0]
        counter[0] += 1
        stack.append(root)
        on.add(root)
        while work:
            v, it = work[-1]
            advanced = False
            for w in it:
                if w not in index:
                    index[w] = low[w] = counter[0]
                    counter[0] += 1
                    stack.append(w)
                    on.add(w)
                    work.append((w, iter(sorted(graph.get(w, ())))))
                    advanced = True
                    break
                elif w in on:
                    low[v] = min(low[v], index[w])
            if advanced:
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[v])
            if low[v] == index[v]:
                comp = []
                while True:
                    w = stack.pop()
                    on.discard(w)
                    comp.append(w)
                    if w == v:
                        break
                out.append(comp)
    return out


if __name__ == "__main__":
    sys.exit(main())
