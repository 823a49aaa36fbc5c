#!/usr/bin/env python3
"""Mutation run: applies each deliberate bug of tests/mutation/mutants.txt, one at a time, to a
scratch copy of the source tree, rebuilds it incrementally, runs the whole ctest suite (stopping
at the first failure) and restores the file. A mutant is caught when the suite fails, survived
when it passes, invalid when it does not build (never counted). Prints one line per mutant and
the totals; the same table goes to <scratch>/results.txt.

Usage: tests/mutation/run_mutants.sh [--mutants=FILE] [--list] [--check] [--rev=REV] [ID ...]
  --mutants=FILE  the mutant file (default tests/mutation/mutants.txt; e.g.
             tests/mutation/mutants-issue25.txt, the set written before reading the tests)
  --list     print the mutants and exit
  --check    check that every original snippet occurs exactly once in its file, and exit
  --rev=REV  test the tree of git revision REV instead of the working tree (e.g. the suite before
             a test was added; mutants.txt is still read from the working tree)
  --later=RE run the tests matching the ctest regex RE after all the others (still the whole
             suite): a mutant that only they catch is reported "caught-later", i.e. the suite
             without them lets it through (before/after tests were added, in one run)
  --tests=RE      run only the ctest tests matching RE (ctest -R), and with --targets=T1,T2
             build only those targets: how many mutants a set of new tests catches on its own,
             in a fraction of a whole-suite run (caught by the new suite = caught by the old
             suite or by these)
  ID ...     run only these mutants, in this order (default: all, in the file's order)
Environment: SMOOTHBENCH_MUTATION_DIR (scratch directory, default <repo>/build/mutation),
SMOOTHBENCH_MUTATION_JOBS (build and ctest jobs, default 2).

The scratch tree is kept between runs, so that only the first run builds everything; its files
are brought up to date with the working tree (tracked and untracked, not ignored) before the run.
"""
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parent.parent
MUTANTS = HERE / "mutants.txt"
SCRATCH = Path(os.environ.get("SMOOTHBENCH_MUTATION_DIR", REPO / "build" / "mutation"))
TREE = SCRATCH / "tree"
BUILD = TREE / "build" / "release"
JOBS = os.environ.get("SMOOTHBENCH_MUTATION_JOBS", "2")


class Mutant:
    def __init__(self, ident, path, why, original, mutated):
        self.ident, self.path, self.why = ident, path, why
        self.original, self.mutated = original, mutated


def parse_mutants(text):
    """Blocks of: '=== ID path', 'why: ...', '--- original', lines, '+++ mutated', lines."""
    mutants = []
    block = None
    section = None
    for line in text.splitlines():
        if line.startswith("=== "):
            if block:
                mutants.append(block)
            ident, path = line[4:].split(maxsplit=1)
            block = {"id": ident, "path": path.strip(), "why": "", "original": [], "mutated": []}
            section = None
        elif block is None or (section is None and (line.startswith("#") or not line.strip())):
            continue
        elif section is None and line.startswith("why:"):
            block["why"] = line[4:].strip()
        elif line == "--- original":
            section = "original"
        elif line == "+++ mutated":
            section = "mutated"
        elif section:
            block[section].append(line)
    if block:
        mutants.append(block)
    result = []
    for b in mutants:
        original = "\n".join(b["original"]).rstrip("\n")
        mutated = "\n".join(b["mutated"]).rstrip("\n")
        if not original or original == mutated:
            sys.exit(f"mutant {b['id']}: empty original or mutated equal to original")
        result.append(Mutant(b["id"], b["path"], b["why"], original, mutated))
    idents = [m.ident for m in result]
    if len(set(idents)) != len(idents):
        sys.exit("mutant ids are not unique")
    return result


def check(mutants, root):
    bad = 0
    for m in mutants:
        file = root / m.path
        count = file.read_text().count(m.original) if file.exists() else -1
        if count != 1:
            print(f"{m.ident}: original occurs {count} times in {m.path}")
            bad += 1
    return bad


def source_files(root):
    if root != REPO:
        return [p.relative_to(root).as_posix() for p in root.rglob("*") if p.is_file()]
    listed = subprocess.run(
        ["git", "-C", str(REPO), "ls-files", "-co", "--exclude-standard", "-z"],
        check=True, capture_output=True).stdout.decode().split("\0")
    return [f for f in listed if f and (REPO / f).is_file()]


def export_revision(rev):
    """The tree of `rev`, extracted under the scratch directory."""
    root = SCRATCH / "revision"
    if root.exists():
        shutil.rmtree(root)
    root.mkdir(parents=True)
    archive = subprocess.run(["git", "-C", str(REPO), "archive", rev], check=True,
                             capture_output=True).stdout
    subprocess.run(["tar", "-x", "-C", str(root)], input=archive, check=True)
    return root


def sync_tree(root):
    """Copies changed files only, so that the scratch build stays incremental."""
    TREE.mkdir(parents=True, exist_ok=True)
    wanted = set(source_files(root))
    copied = 0
    for rel in wanted:
        src, dst = root / rel, TREE / rel
        if dst.is_file() and dst.read_bytes() == src.read_bytes():
            continue
        dst.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(src, dst)
        copied += 1
    for dst in TREE.rglob("*"):
        rel = dst.relative_to(TREE).as_posix()
        if rel.startswith("build/") or rel == "build" or not dst.is_file():
            continue
        if rel not in wanted:
            dst.unlink()
    return copied


def run(command, cwd, log):
    with open(log, "w") as out:
        return subprocess.run(command, cwd=cwd, stdout=out, stderr=subprocess.STDOUT).returncode


def configure():
    if (BUILD / "CMakeCache.txt").exists():
        return
    command = ["cmake", "--preset", "release", "-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"]
    if shutil.which("ld.lld"):
        command.append("-DCMAKE_EXE_LINKER_FLAGS=-fuse-ld=lld")
    if run(command, TREE, SCRATCH / "configure.log") != 0:
        sys.exit(f"configure failed: see {SCRATCH / 'configure.log'}")


TARGETS = []  # --targets: build only these (default: everything)
TESTS = None  # --tests: run only the ctest tests matching this regex


def build(log):
    targets = ["--target", *TARGETS] if TARGETS else []
    return run(["cmake", "--build", str(BUILD), "-j", JOBS, *targets], TREE, log) == 0


def first_failed_test():
    failed = BUILD / "Testing" / "Temporary" / "LastTestsFailed.log"
    if not failed.exists():
        return "(suite failed)"
    lines = failed.read_text().split()
    return lines[0].split(":", 1)[-1] if lines else "(suite failed)"


def suite(log, later=None):
    """True when the whole suite passes; "later" when only the tests matching `later` fail."""
    failed = BUILD / "Testing" / "Temporary" / "LastTestsFailed.log"
    if failed.exists():
        failed.unlink()
    command = ["ctest", "--test-dir", str(BUILD), "-j", JOBS, "--stop-on-failure",
               "--timeout", "600"]
    if TESTS:
        command += ["-R", TESTS]
    if not later:
        return run(command, TREE, log) == 0
    if run(command + ["-E", later], TREE, log) != 0:
        return False
    if run(command + ["-R", later], TREE, str(log) + ".later") != 0:
        return "later"
    return True


def main(argv):
    global TARGETS, TESTS
    for a in argv:
        if a.startswith("--targets="):
            TARGETS = [t for t in a.split("=", 1)[1].split(",") if t]
        elif a.startswith("--tests="):
            TESTS = a.split("=", 1)[1]
    files = [Path(a.split("=", 1)[1]) for a in argv if a.startswith("--mutants=")]
    mutant_file = files[0].resolve() if files else MUTANTS
    mutants = parse_mutants(mutant_file.read_text())
    if "--list" in argv:
        for m in mutants:
            print(f"{m.ident:5} {m.path:40} {m.why}")
        return 0
    if "--check" in argv:
        return 1 if check(mutants, REPO) else 0
    chosen = [a for a in argv if not a.startswith("--")]
    if chosen:
        unknown = set(chosen) - {m.ident for m in mutants}
        if unknown:
            sys.exit(f"unknown mutant ids: {' '.join(sorted(unknown))}")
        by_id = {m.ident: m for m in mutants}
        mutants = [by_id[i] for i in dict.fromkeys(chosen)]  # in the order given
    SCRATCH.mkdir(parents=True, exist_ok=True)
    revs = [a.split("=", 1)[1] for a in argv if a.startswith("--rev=")]
    root = export_revision(revs[0]) if revs else REPO
    if check(mutants, root):
        sys.exit(f"fix {mutant_file.name} first (see --check)")

    os.environ.setdefault("CCACHE_BASEDIR", str(REPO.parent))  # hits shared with the checkout
    started = time.time()
    copied = sync_tree(root)
    configure()
    print(f"scratch tree {TREE} ({copied} files updated); building and running the suite once",
          flush=True)
    if not build(SCRATCH / "build.log"):
        sys.exit(f"the unmutated tree does not build: see {SCRATCH / 'build.log'}")
    later = next((a.split("=", 1)[1] for a in argv if a.startswith("--later=")), None)
    if suite(SCRATCH / "suite.log", later) is not True:
        sys.exit(f"the unmutated suite fails ({first_failed_test()}): see {SCRATCH / 'suite.log'}")

    lines = []
    counts = {"caught": 0, "caught-later": 0, "survived": 0, "invalid": 0}
    for m in mutants:
        file = TREE / m.path
        original_text = file.read_text()
        t0 = time.time()
        file.write_text(original_text.replace(m.original, m.mutated, 1))
        log = SCRATCH / f"{m.ident}.log"
        try:
            outcome = suite(log, later) if build(log) else None
            if outcome is None:
                verdict, by = "invalid", "does not build"
            elif outcome is True:
                verdict, by = "survived", ""
            elif outcome == "later":
                verdict, by = "caught-later", first_failed_test()
            else:
                verdict, by = "caught", first_failed_test()
        finally:
            file.write_text(original_text)  # a newer time than the object: rebuilt next time
        counts[verdict] += 1
        line = f"{m.ident:5} {verdict:8} {time.time() - t0:6.0f} s  {m.path}: {m.why}"
        if by:
            line += f"  [{by}]"
        print(line, flush=True)
        lines.append(line)
    build(SCRATCH / "build.log")  # leave the scratch build unmutated
    caught = counts["caught"] + counts["caught-later"]
    valid = caught + counts["survived"]
    total = f"caught {caught} of {valid} ({100.0 * caught / max(valid, 1):.0f} %)"
    if later:
        before = counts["caught"]
        total += (f"; without the tests matching '{later}': {before} of {valid}"
                  f" ({100.0 * before / max(valid, 1):.0f} %)")
    total += (f"; survived {counts['survived']}, invalid {counts['invalid']};"
              f" {time.time() - started:.0f} s")
    print(total)
    results = "results.txt" if mutant_file == MUTANTS else f"results-{mutant_file.stem}.txt"
    if TESTS:
        results = results.replace(".txt", "-selected-tests.txt")
    (SCRATCH / results).write_text("\n".join(lines + [total]) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
