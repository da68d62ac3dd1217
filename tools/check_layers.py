#!/usr/bin/env python3
"""The layers of src/ as docs/architecture.md declares them, checked.

The table in docs/architecture.md has one row per library (a folder under
src/) and a "may include" column: the libraries whose headers it includes,
comma-separated, or "nothing". This script fails (exit 1, one line per
problem) when

  - a file under src/ includes a library its row does not list: an *upward*
    include when the included library itself depends, through the table, on
    the includer (the layers would form a cycle), *undeclared* otherwise; the
    line names the file, the line number and the include;
  - a row lists a library that no file of that library includes any more
    (the table would no longer say what the code does);
  - the declared layers contain a cycle, or the rows and the folders of src/
    differ;
  - a library's CMakeLists.txt links an oac_* library other than those it
    includes, or fails to link one it includes, or links it with the wrong
    scope: PUBLIC when one of its headers includes it (its users compile that
    header too), PRIVATE when only its .cpp files do;
  - a unit test (tests/unit/LIB/) includes a library that LIB does not reach
    through the table, nor one of the extra libraries tests/CMakeLists.txt
    names for it (OAC_TEST_EXTRA_LIBRARIES_<test>): the test links LIB alone,
    so such an include works only while the code it uses is header-only.

Usage: check_layers.py [ROOT]  (ROOT: the checkout, default: this file's ../)
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([A-Za-z0-9_]+)/[^>"]*[>"]')
LINK_CALL = re.compile(r"target_link_libraries\s*\(([^()]*(?:\([^()]*\)[^()]*)*)\)", re.S)
SCOPES = {"PUBLIC", "PRIVATE", "INTERFACE"}


def parse_table(root: Path, architecture: Path) -> tuple[dict[str, set[str]], list[str]]:
    """{library: libraries it may include} from the table's "may include" column."""
    problems: list[str] = []
    shown = architecture.relative_to(root)
    declared: dict[str, set[str]] = {}
    column = None
    for number, line in enumerate(architecture.read_text().splitlines(), 1):
        if not line.startswith("|"):
            if declared:
                break  # the end of the layer table
            column = None
            continue
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if column is None:
            if "may include" in cells:
                column = cells.index("may include")
            continue
        if set(cells[0]) <= set("-: "):
            continue  # the |---|---| line under the header
        name = re.match(r"`([a-z_]+)`", cells[0])
        if not name or column >= len(cells):
            problems.append(f"{shown}:{number}: a row of the layer table without `library` or \"may include\"")
            continue
        text = cells[column]
        names = set() if text == "nothing" else {n.strip().strip("`") for n in text.split(",")}
        bad = [n for n in names if not re.fullmatch(r"[a-z_]+", n)]
        if bad:
            problems.append(f"{shown}:{number}: \"may include\" of {name.group(1)} must be library names "
                            f"separated by commas, or nothing; got {text!r}")
        declared[name.group(1)] = names
    if not declared:
        problems.append(f"{shown}: no table with a \"may include\" column")
    return declared, problems


def depends_on(declared: dict[str, set[str]], lower: str, upper: str) -> bool:
    """Whether `lower` reaches `upper` through declared includes."""
    seen, todo = set(), [lower]
    while todo:
        lib = todo.pop()
        if lib == upper:
            return True
        if lib not in seen:
            seen.add(lib)
            todo.extend(declared.get(lib, ()))
    return False


def cycle_in(declared: dict[str, set[str]]) -> list[str] | None:
    state: dict[str, int] = {}  # 1 visiting, 2 done

    def visit(lib: str, path: list[str]) -> list[str] | None:
        state[lib] = 1
        for dep in sorted(declared.get(lib, ())):
            if state.get(dep) == 1:
                return path + [lib, dep]
            if dep in declared and dep not in state:
                found = visit(dep, path + [lib])
                if found:
                    return found
        state[lib] = 2
        return None

    for lib in sorted(declared):
        if lib not in state:
            found = visit(lib, [])
            if found:
                return found[found.index(found[-1]):]
    return None


def included_libraries(folder: Path, libraries: set[str]) -> tuple[dict[str, list[tuple[Path, int, str]]], set[str]]:
    """{included library: [(file, line, text)]} of a library's own sources, and those included from a header."""
    uses: dict[str, list[tuple[Path, int, str]]] = {}
    from_headers: set[str] = set()
    for source in sorted(folder.iterdir()):
        if source.suffix not in (".cpp", ".hpp", ".h"):
            continue
        for number, line in enumerate(source.read_text().splitlines(), 1):
            match = INCLUDE.match(line)
            if not match or match.group(1) not in libraries or match.group(1) == folder.name:
                continue
            uses.setdefault(match.group(1), []).append((source, number, line.strip()))
            if source.suffix != ".cpp":
                from_headers.add(match.group(1))
    return uses, from_headers


def linked_libraries(cmake: Path, library: str) -> dict[str, str]:
    """{oac_* library: scope} of `target_link_libraries(oac_<library> ...)` in its CMakeLists.txt."""
    links: dict[str, str] = {}
    for call in LINK_CALL.finditer(re.sub(r"#[^\n]*", "", cmake.read_text())):
        words = call.group(1).split()
        if not words or words[0] != f"oac_{library}":
            continue
        scope = "no scope"  # a link without PUBLIC or PRIVATE before it says neither; reported as wrong
        for word in words[1:]:
            if word in SCOPES:
                scope = word
            elif word.startswith("oac_"):
                links[word[len("oac_"):]] = scope
    return links


EXTRA_LIBRARIES = re.compile(r"set\(\s*OAC_TEST_EXTRA_LIBRARIES_([A-Za-z0-9_]+)((?:\s+oac_[a-z_]+)+)\s*\)")


def reachable(declared: dict[str, set[str]], start: set[str]) -> set[str]:
    """The libraries `start` includes through the table, `start` among them."""
    seen, todo = set(), list(start)
    while todo:
        lib = todo.pop()
        if lib not in seen:
            seen.add(lib)
            todo.extend(declared.get(lib, ()))
    return seen


def check_unit_tests(root: Path, declared: dict[str, set[str]], folders: set[str]) -> list[str]:
    """Each tests/unit/LIB/ file's includes against what LIB (and its named extras) reaches."""
    unit = root / "tests" / "unit"
    cmake = root / "tests" / "CMakeLists.txt"
    if not unit.is_dir():
        return []
    extras: dict[str, set[str]] = {}
    if cmake.exists():
        for match in EXTRA_LIBRARIES.finditer(re.sub(r"#[^\n]*", "", cmake.read_text())):
            extras[match.group(1)] = {w[len("oac_"):] for w in match.group(2).split()}
    problems: list[str] = []
    for folder in sorted(p for p in unit.iterdir() if p.is_dir() and p.name in declared):
        for source in sorted(folder.glob("*.cpp")):
            allowed = reachable(declared, {folder.name} | extras.get(source.stem, set()))
            for number, line in enumerate(source.read_text().splitlines(), 1):
                match = INCLUDE.match(line)
                if match and match.group(1) in folders and match.group(1) not in allowed:
                    problems.append(f"{source.relative_to(root)}:{number}: {line.strip()}: a unit test of "
                                    f"{folder.name} includes {match.group(1)}, which oac_{folder.name} does not "
                                    f"link; move the test up or name the library in tests/CMakeLists.txt")
    return problems


def check(root: Path) -> list[str]:
    architecture = root / "docs" / "architecture.md"
    src = root / "src"
    declared, problems = parse_table(root, architecture)
    folders = {p.name for p in src.iterdir() if p.is_dir()}
    table = architecture.relative_to(root)

    for lib in sorted(folders - declared.keys()):
        problems.append(f"src/{lib}/ has no row in the layer table of {table}")
    for lib in sorted(declared.keys() - folders):
        problems.append(f"{table} has a row for {lib}, which is no folder under src/")
    for lib, names in sorted(declared.items()):
        for name in sorted(names - folders):
            problems.append(f"{table}: {lib} may include {name}, which is no folder under src/")
    cycle = cycle_in(declared)
    if cycle:
        problems.append(f"{table}: the declared layers form a cycle: {' -> '.join(cycle)}")

    for lib in sorted(folders & declared.keys()):
        uses, from_headers = included_libraries(src / lib, folders)
        for used in sorted(uses.keys() - declared[lib]):
            upward = depends_on(declared, used, lib)
            for source, number, text in uses[used]:
                kind = (f"upward include: {used} is above {lib} ({used} depends on {lib})" if upward else
                        f"undeclared include: {used} is not in the \"may include\" of {lib} in {table}")
                problems.append(f"{source.relative_to(root)}:{number}: {text}: {kind}")
        for unused in sorted(declared[lib] - uses.keys()):
            problems.append(f"{table}: {lib} may include {unused}, but no file of src/{lib}/ includes it; "
                            f"take it out of the table")

        cmake = src / lib / "CMakeLists.txt"
        links = linked_libraries(cmake, lib)
        where = cmake.relative_to(root)
        for used in sorted(uses.keys() - links.keys()):
            problems.append(f"{where}: oac_{lib} includes {used} ({uses[used][0][0].relative_to(root)}:"
                            f"{uses[used][0][1]}) but does not link oac_{used}")
        for linked in sorted(links.keys() - uses.keys()):
            problems.append(f"{where}: oac_{lib} links oac_{linked}, which none of its files includes")
        for used in sorted(uses.keys() & links.keys()):
            wanted = "PUBLIC" if used in from_headers else "PRIVATE"
            if links[used] != wanted:
                why = "a header of it includes" if wanted == "PUBLIC" else "only its .cpp files include"
                problems.append(f"{where}: oac_{lib} links oac_{used} {links[used]}, but {why} {used}: "
                                f"link it {wanted}")
    problems += check_unit_tests(root, declared, folders)
    return problems


def main() -> int:
    root = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parent.parent
    problems = check(root.resolve())
    for problem in problems:
        print(problem)
    if problems:
        print(f"{len(problems)} layer problem(s); the layers are declared in docs/architecture.md")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
