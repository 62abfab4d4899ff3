#!/usr/bin/env python3
"""clang-tidy over translation units, re-linting only those whose inputs changed.

Every unit is linted in two passes (make_passes: clang-tidy 22 for the AST checks, 14 for the
static analyzer, shallow on tests: SHALLOW_ANALYSIS_DIRS), each with .clang-tidy and its own
added arguments. A pass's result (clang-tidy's
output and exit code) is stored under a key that hashes everything the result depends on:
  - the pass: `clang-tidy --version`, the bytes of the binary it resolves to, and its arguments;
  - the configuration: every tracked .clang-tidy file, and .clang-format (FormatStyle: file);
  - the compile command, with the source tree's root written as a placeholder;
  - the translation unit as clang's preprocessor sees it, comments kept (`clang++ -E -C` with the
    same command, so every header it includes, generated protobuf headers among them, and every
    NOLINT comment is in the text), with the
    root written as the same placeholder, and the placeholder's own path-filter verdict.
A fresh clone in another folder therefore hits the entries a clone elsewhere stored, and the
stored output gets the new root back. Anything that fails on the way (no clang++, preprocessing
fails, an entry that does not parse or whose checksum is wrong) is a miss: clang-tidy runs.
The cache only saves time; it never changes what is reported.

Usage: tidy_cached.py -p BUILD_DIR [-j N] [--cache-dir DIR] [--mode use|recache|off] FILE...
Exits 1 if any translation unit has a finding (the configuration makes every warning an error).
"""

import argparse
import concurrent.futures
import hashlib
import json
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile
import time

PLACEHOLDER = "@ZERMELO_ROOT@"
FORMAT = 3  # bump when the key or the entry layout changes


def sha256(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def tool_identity(clang_tidy: str) -> bytes:
    path = os.path.realpath(shutil.which(clang_tidy) or clang_tidy)
    version = subprocess.run([clang_tidy, "--version"], capture_output=True, check=True).stdout
    with open(path, "rb") as binary:
        return version + sha256(binary.read()).encode()


def config_identity(root: str) -> tuple[bytes, str]:
    """The tracked .clang-tidy and .clang-format files' bytes, and the root HeaderFilterRegex."""
    listed = subprocess.run(["git", "-C", root, "ls-files", "*.clang-tidy", ".clang-tidy",
                             "*.clang-format", ".clang-format"],
                            capture_output=True, text=True, check=False).stdout.split()
    blob = b""
    header_filter = ""
    for name in sorted(set(listed)):
        with open(os.path.join(root, name), "rb") as config:
            text = config.read()
        blob += name.encode() + b"\0" + text + b"\0"
        if name == ".clang-tidy":
            match = re.search(rb"^HeaderFilterRegex:\s*'([^']*)'", text, re.MULTILINE)
            header_filter = match.group(1).decode() if match else ""
    return blob, header_filter


def command_arguments(entry: dict) -> list[str]:
    if "arguments" in entry:
        return list(entry["arguments"])
    return shlex.split(entry["command"])


def preprocess_arguments(arguments: list[str], clangxx: str) -> list[str]:
    """The compile command turned into clang's preprocessor writing to stdout."""
    result = [clangxx]
    skip = False
    for argument in arguments[1:]:
        if skip:
            skip = False
            continue
        if argument in ("-o", "-MF", "-MT", "-MQ"):
            skip = True
            continue
        if argument in ("-c", "-MD", "-MMD") or argument.startswith("-Werror"):
            continue
        result.append(argument)
    # -C keeps the comments: a NOLINT changes what clang-tidy reports, and a finding quotes its
    # source line, comments and all.
    return result + ["-E", "-C", "-w", "-Wno-unknown-warning-option", "-o", "-"]


class Cache:
    def __init__(self, directory: str, mode: str):
        self.directory = directory
        self.mode = mode
        if mode != "off":
            os.makedirs(directory, exist_ok=True)

    def path(self, key: str) -> str:
        return os.path.join(self.directory, key[:2], key + ".json")

    def load(self, key: str):
        if self.mode != "use":
            return None
        try:
            with open(self.path(key), encoding="utf-8") as stored:
                entry = json.load(stored)
            body = json.dumps([entry["returncode"], entry["output"]]).encode()
            if entry.get("format") != FORMAT or entry.get("checksum") != sha256(body):
                return None
            os.utime(self.path(key))  # recently used: kept by prune()
            return int(entry["returncode"]), str(entry["output"])
        except (OSError, ValueError, KeyError, TypeError):
            return None

    def store(self, key: str, returncode: int, output: str) -> None:
        if self.mode == "off":
            return
        body = json.dumps([returncode, output]).encode()
        entry = {"format": FORMAT, "returncode": returncode, "output": output,
                 "checksum": sha256(body)}
        target = self.path(key)
        try:
            os.makedirs(os.path.dirname(target), exist_ok=True)
            handle, temporary = tempfile.mkstemp(dir=os.path.dirname(target), suffix=".tmp")
            with os.fdopen(handle, "w", encoding="utf-8") as out:
                json.dump(entry, out)
            os.replace(temporary, target)  # atomic: a reader sees the old entry or the new one
        except OSError as error:
            print(f"tidy cache: cannot store {key}: {error}", file=sys.stderr)


    def prune(self, keep: int) -> None:
        """Deletes the least recently used entries beyond `keep`."""
        if self.mode == "off":
            return
        entries = []
        day_ago = time.time() - 86400
        for folder, _, names in os.walk(self.directory):
            entries += [os.path.join(folder, n) for n in names if n.endswith(".json")]
            for name in names:  # left by a run that was killed while storing
                path = os.path.join(folder, name)
                try:
                    if name.endswith(".tmp") and os.stat(path).st_mtime < day_ago:
                        os.remove(path)
                except OSError:
                    pass
        if len(entries) <= keep:
            return
        def last_used(path):
            try:
                return os.stat(path).st_mtime
            except OSError:
                return 0.0
        entries.sort(key=last_used)
        for stale in entries[:len(entries) - keep]:
            try:
                os.remove(stale)
            except OSError:
                pass


class Pass:
    """One clang-tidy run over a translation unit: a binary and the arguments it adds."""

    def __init__(self, name: str, clang_tidy: str, arguments: list[str], base_key: bytes):
        self.name = name
        self.clang_tidy = clang_tidy
        self.arguments = arguments
        self.key = (base_key + b"\0" + tool_identity(clang_tidy) + b"\0" +
                    "\0".join(arguments).encode())


# Test and fuzz sources are analysed in the analyzer's shallow mode. In its deep mode the analyzer
# inlines gtest's assertion templates (value printing, std::string, streams) into every TEST body;
# paths die in their loops (max-loop) and the budget of 225 000 nodes per function is spent there,
# so the test's own statements after the first few EXPECTs go unchecked.
# tests/scripts/analyzer_seeded_bugs_test.py holds both modes to the bugs they must find.
SHALLOW_ANALYSIS_DIRS = ("tests/", "fuzz/")
SHALLOW_ANALYSIS = ["--extra-arg=-Xclang", "--extra-arg=-analyzer-config",
                    "--extra-arg=-Xclang", "--extra-arg=mode=shallow"]


def make_passes(args, base_key: bytes) -> dict[str, Pass]:
    """.clang-tidy's checks in two runs, each by the release that does its part fastest.

    clang-tidy 22 no longer matches its AST checks inside system headers (gRPC, protobuf, gtest,
    Eigen): 3 to 6 times faster than 14 on them. Its static analyzer is 2 to 3 times slower than
    14's on our gtest files, so clang-analyzer-* stays with 14. -Wno-deprecated-declarations:
    clang 22 flags libstdc++ 12's own use of std::get_temporary_buffer (stable_sort) in system
    headers; our code's deprecations are errors in the gcc build already.
    """
    if args.single:
        return {"all": Pass("all", args.clang_tidy, [], base_key)}
    analyzer = ["--checks=-*,clang-analyzer-*"]
    return {"checks": Pass("checks", args.clang_tidy, ["--checks=-clang-analyzer-*",
                                                       "--extra-arg=-Wno-deprecated-declarations"],
                           base_key),
            "analyzer": Pass("analyzer", args.clang_tidy_analyzer, analyzer, base_key),
            "analyzer-shallow": Pass("analyzer-shallow", args.clang_tidy_analyzer,
                                     analyzer + SHALLOW_ANALYSIS, base_key)}


def passes_for(relative_source: str, passes: dict[str, Pass]) -> list[Pass]:
    """The passes one translation unit gets: every check once, the analyzer in its mode."""
    if "all" in passes:
        return [passes["all"]]
    shallow = relative_source.startswith(SHALLOW_ANALYSIS_DIRS)
    return [passes["checks"], passes["analyzer-shallow" if shallow else "analyzer"]]


def lint(source, entry, args, root, passes, cache):
    """Returns (source, returncode, output, [(pass name, hit, seconds clang-tidy ran)])."""
    arguments = command_arguments(entry)
    unit_key = None
    if cache.mode != "off":
        pre = subprocess.run(preprocess_arguments(arguments, args.clangxx),
                             cwd=entry["directory"], capture_output=True, check=False)
        if pre.returncode == 0:
            normalised = pre.stdout.replace(root.encode(), PLACEHOLDER.encode())
            command = "\0".join(arguments).replace(root, PLACEHOLDER).encode()
            where = os.path.relpath(source, root).encode()
            unit_key = where + b"\0" + command + b"\0" + normalised
    returncode = 0
    outputs = []
    runs = []
    for tidy_pass in passes_for(os.path.relpath(source, root), passes):
        key = sha256(tidy_pass.key + b"\0" + unit_key) if unit_key is not None else None
        stored = cache.load(key) if key is not None else None
        if stored is not None:
            code, output = stored
            output = output.replace(PLACEHOLDER, root)
            runs.append((tidy_pass.name, True, 0.0))
        else:
            start = time.monotonic()
            run = subprocess.run([tidy_pass.clang_tidy, "-p", args.build_dir, "--quiet",
                                  *tidy_pass.arguments, source],
                                 capture_output=True, text=True, check=False)
            runs.append((tidy_pass.name, False, time.monotonic() - start))
            code, output = run.returncode, run.stdout + run.stderr
            if key is not None:
                cache.store(key, code, output.replace(root, PLACEHOLDER))
        returncode = returncode or code
        if code != 0 or output.strip():
            outputs.append(output.rstrip())
    return source, returncode, "\n".join(outputs), runs


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-p", dest="build_dir", required=True)
    parser.add_argument("-j", dest="jobs", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--cache-dir", default=os.path.join(
        os.environ.get("XDG_CACHE_HOME", os.path.expanduser("~/.cache")), "zermelo", "tidy"))
    parser.add_argument("--mode", choices=["use", "recache", "off"], default="use")
    parser.add_argument("--clang-tidy", default="clang-tidy-22",
                        help="the clang-tidy of every check but the static analyzer")
    parser.add_argument("--clang-tidy-analyzer", default="clang-tidy-14",
                        help="the clang-tidy of the static analyzer's checks (clang-analyzer-*)")
    parser.add_argument("--single", action="store_true",
                        help="every check in one run of --clang-tidy")
    parser.add_argument("--clangxx", default="clang++")
    parser.add_argument("--slowest", type=int, default=0,
                        help="list the N translation units clang-tidy took longest on")
    parser.add_argument("files", nargs="+")
    args = parser.parse_args()

    root = subprocess.run(["git", "rev-parse", "--show-toplevel"], capture_output=True,
                          text=True, check=True).stdout.strip()
    args.build_dir = os.path.abspath(args.build_dir)
    with open(os.path.join(args.build_dir, "compile_commands.json"), encoding="utf-8") as db:
        entries = {os.path.realpath(os.path.join(e["directory"], e["file"])): e for e in json.load(db)}
    if shutil.which(args.clangxx) is None and args.mode != "off":
        print(f"tidy cache: {args.clangxx} not found, linting without the cache", file=sys.stderr)
        args.mode = "off"
    cache = Cache(args.cache_dir, args.mode)

    config, header_filter = config_identity(root)
    # The header filter is matched against absolute paths: where the root itself matches it, the
    # same placeholder text would be filtered differently, so the verdict is part of the key.
    root_matches = bool(header_filter) and re.search(header_filter, root + "/") is not None
    base_key = (f"format {FORMAT}\0".encode() + config +
                f"\0root-matches-filter {root_matches}".encode())
    for tool in {args.clang_tidy, args.clang_tidy_analyzer}:
        if shutil.which(tool) is None:
            print(f"tidy: {tool} not found (bash scripts/setup.sh installs it)", file=sys.stderr)
            return 1
    passes = make_passes(args, base_key)

    missing = [f for f in args.files if os.path.realpath(f) not in entries]
    if missing:
        print("tidy: not in the compile database: " + " ".join(missing), file=sys.stderr)
        return 1
    failed = []
    timings = []
    hits = 0
    runs = 0
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        jobs = [pool.submit(lint, os.path.realpath(f), entries[os.path.realpath(f)], args, root,
                            passes, cache) for f in args.files]
        for job in concurrent.futures.as_completed(jobs):
            source, returncode, output, unit_runs = job.result()
            for name, hit, seconds in unit_runs:
                runs += 1
                hits += hit
                if not hit:
                    timings.append((seconds, name, source))
            if returncode != 0:
                failed.append((source, output))
    cache.prune(keep=max(4000, 20 * len(args.files)))
    for source, output in sorted(failed):
        print(f"== {os.path.relpath(source, root)}")
        print(output.rstrip())
    if args.slowest and timings:
        for tidy_pass in passes.values():
            spent = sum(t for t, name, _ in timings if name == tidy_pass.name)
            if not spent:
                continue
            print(f"tidy: {spent:.0f} s of clang-tidy in the {tidy_pass.name} pass "
                  f"({tidy_pass.clang_tidy})")
        print(f"tidy: {sum(t for t, _, _ in timings):.0f} s of clang-tidy in all; the slowest:")
        for seconds, name, source in sorted(timings, reverse=True)[:args.slowest]:
            print(f"  {seconds:6.1f} s  {os.path.relpath(source, root)} ({name})")
    total = len(args.files)
    print(f"tidy: {total} translation units, {total - len(failed)} clean, {len(failed)} with "
          f"findings; cache {args.mode}: {hits} hits, {runs - hits} misses "
          f"({100.0 * hits / max(1, runs):.0f} % hit rate; {runs // max(1, total)} passes per unit)")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
