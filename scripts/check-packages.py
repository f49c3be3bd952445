#!/usr/bin/python3
"""Proves that scripts/install-deps.sh installs every package a build uses.

    scripts/check-packages.py [--set run|test] [--product-set run|test] [--without PACKAGE] BUILD...

For each configured BUILD folder it collects what CMake and the compiler took from the system:
the config file of every package CMake found (the *_DIR entries of CMakeCache.txt), every file
CMake found (FILEPATH entries: compilers, tools, libraries), and, once the folder is built, every
header an object file included (ninja's dependency log) and every library a link named. Each
file must be owned (dpkg -S) by a package in the hard-dependency closure (apt-cache depends
--recurse, no recommends) of the packages install-deps.sh names for --set. What the product
(everything outside tests/ and examples/) uses must already be in the closure of --product-set,
so that scripts/run-example.sh, which installs only that set, can build it.

Exits 0 when every file is owned so, 1 with one line per file that is not, 2 on a bad call.
"""

import argparse
import os
import re
import subprocess
import sys
from pathlib import Path

SCRIPTS = Path(__file__).resolve().parent
LIBRARY_SUFFIX = re.compile(r"\.(so(\.[0-9]+)*|a)$")
LINKER_FOLDERS = ("/usr/lib/x86_64-linux-gnu", "/usr/lib", "/lib/x86_64-linux-gnu", "/lib")


def packages_of(package_set):
    listed = subprocess.run([str(SCRIPTS / "install-deps.sh"), "--list", package_set],
                            check=True, capture_output=True, text=True).stdout.split()
    return listed


def closure(packages):
    """The packages named and everything they hard-depend on, recursively (virtual ones too)."""
    output = subprocess.run(["apt-cache", "depends", "--recurse", "--no-recommends", "--no-suggests",
                             "--no-conflicts", "--no-breaks", "--no-replaces", "--no-enhances", *packages],
                            check=True, capture_output=True, text=True).stdout
    return {line.strip().strip("<>") for line in output.splitlines() if line and not line[0].isspace()}


def owners(paths):
    """path -> set of the packages owning it (dpkg -S), for every path some package owns."""
    found = {}
    paths = sorted(paths)
    for start in range(0, len(paths), 500):
        result = subprocess.run(["dpkg-query", "-S", *paths[start:start + 500]],
                                capture_output=True, text=True)
        for line in result.stdout.splitlines():
            if line.startswith("diversion by"):
                continue
            names, separator, path = line.partition(": /")
            if separator:
                found.setdefault("/" + path, set()).update(
                    name.strip().split(":")[0] for name in names.split(","))
    return found


def aliases(path):
    """A path and its other name on a merged /usr (/lib is /usr/lib)."""
    if path.startswith("/usr/"):
        return [path, path[len("/usr"):]]
    if path.startswith(("/lib", "/bin", "/sbin")):
        return [path, "/usr" + path]
    return [path]


def candidates(path):
    """The names dpkg may know a file by, in the order to ask: as found, then resolved. The
    resolved name counts only when no package owns the file as found (a link made by
    update-alternatives): libz.so -> libz.so.1 is zlib1g-dev's link to zlib1g's library, and
    linking with -lz needs zlib1g-dev."""
    found = aliases(path)
    resolved = os.path.realpath(path)
    return [found] if resolved == path else [found, aliases(resolved)]


def owner_of(path, owned):
    for names in candidates(path):
        packages = set().union(*(owned.get(name, set()) for name in names))
        if packages:
            return packages
    return set()


class Uses:
    """What a build took from the system: file -> why (the first reason found is kept). Files
    of the project's own trees (`ours`: the source and build folders) are not the system's."""

    def __init__(self, ours):
        self.ours = tuple(ours)
        self.product = {}  # needed to build the programs and libraries
        self.tests = {}    # needed only by tests/ and examples/

    def add(self, path, why, product):
        if not path.startswith("/") or path.startswith(self.ours):
            return
        (self.product if product else self.tests).setdefault(path, why)


def read_cache(build, uses):
    """What configure found. It cannot tell the product's finds from the tests', so it is held to
    --set: a build configured without tests (the example preset) holds the product to its set."""
    cache = build / "CMakeCache.txt"
    if not cache.is_file():
        raise SystemExit(f"check-packages: {build} is not configured (no CMakeCache.txt)")
    for line in cache.read_text(errors="replace").splitlines():
        match = re.match(r"^([A-Za-z0-9_.+-]+):(PATH|FILEPATH)=(/.+)$", line)
        if not match:
            continue
        name, kind, value = match.groups()
        if value.endswith("-NOTFOUND") or not os.path.exists(value):
            continue
        if kind == "PATH" and name.endswith("_DIR"):
            package = name[:-len("_DIR")]
            for config in (f"{package}Config.cmake", f"{package.lower()}-config.cmake"):
                if (Path(value) / config).is_file():
                    uses.add(str(Path(value) / config), f"{name} in {cache}", product=False)
        elif kind == "FILEPATH" and os.path.isfile(value):
            uses.add(value, f"{name} in {cache}", product=False)


def is_test_path(text):
    return re.search(r"(^|[ /])(tests|examples)/", text) is not None


def linked_by_name(word):
    """The file the linker takes for -lNAME from the system's library folders, if any."""
    if not word.startswith("-l") or len(word) == 2:
        return None
    for folder in LINKER_FOLDERS:
        for suffix in (".so", ".a"):
            path = f"{folder}/lib{word[2:]}{suffix}"
            if os.path.exists(path):
                return path
    return None


def read_ninja(build, uses):
    """Headers from ninja's dependency log and libraries from the link commands."""
    if not (build / ".ninja_deps").is_file():
        return
    deps = subprocess.run(["ninja", "-C", str(build), "-t", "deps"], check=True,
                          capture_output=True, text=True).stdout
    target = None
    for line in deps.splitlines():
        if line and not line[0].isspace():
            target = line.split(":")[0]
        elif line.strip().startswith("/"):
            uses.add(line.strip(), f"included by {target}", product=not is_test_path(target or ""))
    commands = subprocess.run(["ninja", "-C", str(build), "-t", "commands"], check=True,
                              capture_output=True, text=True).stdout
    for command in commands.splitlines():
        if " -o " not in command or " -c " in command:
            continue
        output = command.split(" -o ", 1)[1].split()[0]
        for word in command.split():
            library = word if word.startswith("/") and LIBRARY_SUFFIX.search(word) else linked_by_name(word)
            if library:
                uses.add(library, f"linked into {output}", product=not is_test_path(command))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--set", default="test", choices=["run", "test"],
                        help="the package set the builds may use (default: test)")
    parser.add_argument("--product-set", choices=["run", "test"],
                        help="the set the product's own code may use (default: --set)")
    parser.add_argument("--without", action="append", default=[], metavar="PACKAGE",
                        help="check as if install-deps.sh did not name PACKAGE (to test the check)")
    parser.add_argument("builds", nargs="+", type=Path, help="configured (and maybe built) build folders")
    args = parser.parse_args()
    product_set = args.product_set or args.set

    sets = {name: [package for package in packages_of(name) if package not in args.without]
            for name in {args.set, product_set}}
    allowed = {name: closure(packages) for name, packages in sets.items()}
    uses = Uses([str(SCRIPTS.parent) + "/", *(str(build.resolve()) + "/" for build in args.builds)])
    for build in args.builds:
        read_cache(build, uses)
        read_ninja(build, uses)

    files = {**uses.tests, **uses.product}
    owned = owners({name for path in files for names in candidates(path) for name in names})
    problems = []
    for path, why in sorted(files.items()):
        package_set = product_set if path in uses.product else args.set
        found = owner_of(path, owned)
        if not found:
            problems.append(f"{path} ({why}) belongs to no Debian package: install it from Debian, "
                            f"not by hand")
        elif not found & allowed[package_set]:
            listed = ", ".join(sorted(found))
            problems.append(f"{path} ({why}) comes from {listed}, which the '{package_set}' packages of "
                            f"scripts/install-deps.sh do not install: add it there")
    for problem in problems:
        print(f"check-packages: {problem}", file=sys.stderr)
    sizes = ", ".join(f"{name}: {len(sets[name])} packages, {len(allowed[name])} with their dependencies"
                      for name in sorted(sets))
    print(f"check-packages: {len(files)} files from {len(args.builds)} build(s) ({sizes}): "
          f"{len(problems)} not installed by scripts/install-deps.sh")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
