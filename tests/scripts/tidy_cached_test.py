#!/usr/bin/env python3
"""scripts/tidy_cached.py on a tiny project of its own: what a cache hit prints is what a fresh
run prints, both passes report, and a missing or corrupt entry is linted again.

Usage: tidy_cached_test.py SOURCE_ROOT WORK_DIR
"""

import json
import os
import shutil
import subprocess
import sys
import unittest

ROOT = os.path.abspath(sys.argv[1])
WORK = os.path.abspath(sys.argv[2])
SCRIPT = os.path.join(ROOT, "scripts", "tidy_cached.py")

# One finding per pass: a redundant string initialiser (readability, the checks pass) and a
# division by zero (core.DivideZero, the analyzer pass).
SOURCE = """#include <string>
int Ratio(int a) {
  int zero = 0;
  return a / zero;
}
std::string Name() {
  std::string name = "";
  return name;
}
"""


def run(project, *arguments):
    cache = os.path.join(project, "cache")
    result = subprocess.run([sys.executable, SCRIPT, "-p", os.path.join(project, "build"),
                             "-j", "1", "--cache-dir", cache, *arguments,
                             os.path.join(project, "unit.cc")],
                            cwd=project, capture_output=True, text=True, check=False)
    return result.returncode, result.stdout


class TidyCachedTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.project = os.path.join(WORK, "project")
        shutil.rmtree(cls.project, ignore_errors=True)
        os.makedirs(os.path.join(cls.project, "build"))
        with open(os.path.join(cls.project, "unit.cc"), "w", encoding="utf-8") as out:
            out.write(SOURCE)
        with open(os.path.join(cls.project, ".clang-tidy"), "w", encoding="utf-8") as out:
            out.write("Checks: '-*,readability-redundant-string-init,clang-analyzer-core.*'\n"
                      "WarningsAsErrors: '*'\n")
        with open(os.path.join(cls.project, "build", "compile_commands.json"), "w",
                  encoding="utf-8") as out:
            json.dump([{"directory": cls.project, "file": "unit.cc",
                        "arguments": ["c++", "-std=c++20", "-c", "unit.cc", "-o", "unit.o"]}],
                      out)
        subprocess.run(["git", "init", "-q", cls.project], check=True)
        subprocess.run(["git", "-C", cls.project, "add", ".clang-tidy", "unit.cc"], check=True)

    def findings(self, output):
        return sorted(line for line in output.splitlines() if "error:" in line)

    def test_a_hit_prints_what_a_fresh_run_prints(self):
        code_off, off = run(self.project, "--mode", "off")
        self.assertEqual(code_off, 1)
        found = self.findings(off)
        self.assertTrue(any("readability-redundant-string-init" in f for f in found), off)
        self.assertTrue(any("clang-analyzer-core.DivideZero" in f for f in found), off)
        code_fresh, fresh = run(self.project, "--mode", "recache")
        code_hit, hit = run(self.project, "--mode", "use")
        self.assertEqual((code_fresh, code_hit), (1, 1))
        self.assertEqual(self.findings(fresh), found)
        self.assertEqual(self.findings(hit), found)
        self.assertIn("2 hits, 0 misses", hit)

    def test_a_corrupt_or_missing_entry_is_linted_again(self):
        run(self.project, "--mode", "recache")
        entries = []
        for folder, _, names in os.walk(os.path.join(self.project, "cache")):
            entries += [os.path.join(folder, n) for n in names if n.endswith(".json")]
        self.assertEqual(len(entries), 2, "one entry per pass")
        with open(entries[0], "w", encoding="utf-8") as out:
            out.write('{"format": 3, "returncode": 0, "output": "", "checksum": "bad"}')
        os.remove(entries[1])
        code, output = run(self.project, "--mode", "use")
        self.assertEqual(code, 1)
        self.assertIn("0 hits, 2 misses", output)
        self.assertEqual(len(self.findings(output)), 2)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
