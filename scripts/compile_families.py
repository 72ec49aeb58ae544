#!/usr/bin/env python3
"""What GCC compiles for a program, by family of functions (docs/benchmarks.md, "Build").

Compiles FILE (default: the README's opening program, its first ```cpp block) with
`g++ -std=c++17 -O2 -fdump-tree-einline` against this tree's include/, then counts the
statements of every function in the early-inlining dump (after early inlining, before the
optimizers that follow, so it is what GCC's later passes work on) and prints the total, the
largest functions and the share of each family: the library's areas, std::vector's members,
std::string's, the rest of the standard library, Eigen, and the rest (main, lambdas).

Usage: scripts/compile_families.py [FILE.cpp] [--top N]
"""
import argparse
import collections
import glob
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def readme_program():
    text = open(os.path.join(ROOT, "README.md"), encoding="utf-8").read()
    m = re.search(r"^```cpp\n(.*?)^```$", text, re.S | re.M)
    if not m:
        sys.exit("compile_families.py: README.md has no ```cpp block")
    return m.group(1)


def family(name):
    if name.startswith(("std::vector<", "std::_Vector_base<")):
        return "std::vector"
    if name.startswith("std::__cxx11::basic_string") or name.startswith("std::char_traits"):
        return "std::string"
    if name.startswith(("std::", "__gnu_cxx::")):
        return "rest of the standard library"
    if name.startswith("Eigen::"):
        return "Eigen"
    if name.startswith("proxemics::"):
        parts = name.split("<")[0].split("::")
        return "proxemics::" + parts[1] if len(parts) > 2 else "proxemics"
    return "other (main, lambdas)"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("file", nargs="?", help="a C++ file (default: the README's program)")
    ap.add_argument("--top", type=int, default=5, help="how many of the largest functions")
    args = ap.parse_args()
    if args.top < 0:
        sys.exit("compile_families.py: --top must be >= 0, got %d" % args.top)
    with tempfile.TemporaryDirectory() as work:
        src = args.file
        if src is None:
            src = os.path.join(work, "readme.cpp")
            with open(src, "w", encoding="utf-8") as f:
                f.write(readme_program())
        elif not os.path.isfile(src):
            sys.exit("compile_families.py: no file '%s'" % src)
        eigen = subprocess.run(["pkg-config", "--cflags", "eigen3"], capture_output=True,
                               text=True).stdout.split() or ["-I/usr/include/eigen3"]
        cmd = (["g++", "-std=c++17", "-O2", "-fdump-tree-einline", "-I" + os.path.join(ROOT, "include")]
               + eigen + ["-c", os.path.abspath(src), "-o", os.path.join(work, "x.o")])
        done = subprocess.run(cmd, cwd=work, capture_output=True, text=True)
        if done.returncode != 0:
            sys.exit("compile_families.py: g++ failed on %s:\n%s" % (src, done.stderr))
        dumps = glob.glob(os.path.join(work, "*.einline"))
        if len(dumps) != 1:
            sys.exit("compile_families.py: expected one *.einline dump, found %d" % len(dumps))
        count = collections.Counter()
        current = None
        with open(dumps[0], encoding="utf-8", errors="replace") as f:
            for line in f:
                m = re.match(r";; Function (.*?) \(", line)
                if m:
                    current = m.group(1)
                elif current and line.startswith("  ") and line.strip() and \
                        not line.strip().startswith("#"):
                    count[current] += 1
    total = sum(count.values())
    if total == 0:
        sys.exit("compile_families.py: the dump holds no statements")
    print("%s: %d statements in %d functions (g++ -O2, early-inlining dump)"
          % (args.file or "the README program", total, len(count)))
    for name, n in count.most_common(args.top):
        print("  %6d  %s" % (n, name[:110]))
    families = collections.Counter()
    members = collections.Counter()
    for name, n in count.items():
        families[family(name)] += n
        members[family(name)] += 1
    for fam, n in families.most_common():
        print("  %5.1f %%  %6d in %4d functions  %s" % (100.0 * n / total, n, members[fam], fam))


if __name__ == "__main__":
    main()
