#!/usr/bin/env python3
"""The static analyzer's mode per folder (scripts/tidy_cached.py, SHALLOW_ANALYSIS_DIRS) on
planted bugs in a gtest file: the mode CI runs on tests/ must report every one of them, and
whatever the deep mode (CI's mode for the product's code) reports on the same file is among
them, so the choice for tests loses nothing on this file.

Usage: analyzer_modes_test.py SOURCE_ROOT WORK_DIR
"""

import json
import os
import re
import shutil
import subprocess
import sys
import unittest

ROOT = os.path.abspath(sys.argv[1])
WORK = os.path.abspath(sys.argv[2])
SCRIPT = os.path.join(ROOT, "scripts", "tidy_cached.py")

# One bug per TEST, each after gtest assertions, as a test's own mistakes sit.
SOURCE = """
// Bugs the static analyzer must report inside gtest bodies.
#include <gtest/gtest.h>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace {
struct Node { int value = 0; };
Node* Find(std::vector<Node>& nodes, int v) {
  for (auto& n : nodes) if (n.value == v) return &n;
  return nullptr;
}

TEST(Seeded, NullAfterExpect) {
  std::vector<Node> nodes(3);
  for (int i = 0; i < 3; ++i) nodes[i].value = i;
  EXPECT_EQ(nodes.size(), 3U);
  EXPECT_TRUE(!nodes.empty());
  Node* n = nodes.size() > 5 ? &nodes[0] : nullptr;
  EXPECT_GE(nodes.size(), 3U);
  const int found = n->value;  // null dereference
  EXPECT_EQ(found, 7);
}

TEST(Seeded, UseAfterMove) {
  std::string a = "abc";
  EXPECT_EQ(a.size(), 3U);
  std::string b = std::move(a);
  EXPECT_EQ(b, "abc");
  EXPECT_EQ(a.size(), 0U);  // use after move
}

TEST(Seeded, Leak) {
  int* p = new int(4);
  EXPECT_EQ(*p, 4);
  EXPECT_GT(*p, 1);
}  // leak

TEST(Seeded, DivideByZero) {
  std::vector<int> v;
  EXPECT_TRUE(v.empty());
  int count = v.empty() ? 0 : 1;
  EXPECT_EQ(count, 0);
  const int ratio = 10 / count;  // division by zero
  EXPECT_EQ(ratio, 0);
}

TEST(Seeded, Uninitialised) {
  int x;
  std::vector<int> v{1, 2};
  EXPECT_EQ(v.size(), 2U);
  if (v.size() > 5) x = 1;
  const int y = x + 1;  // garbage value
  EXPECT_EQ(y, 2);
}
}  // namespace
"""

PLANTED = {"core.NullDereference", "cplusplus.Move", "cplusplus.NewDeleteLeaks",
           "core.DivideZero", "core.UndefinedBinaryOperatorResult"}


class AnalyzerModesTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.project = os.path.join(WORK, "project")
        shutil.rmtree(cls.project, ignore_errors=True)
        units = ["tests/seeded_bugs_test.cc", "core/seeded_bugs.cc"]
        for unit in units:
            os.makedirs(os.path.join(cls.project, os.path.dirname(unit)), exist_ok=True)
            with open(os.path.join(cls.project, unit), "w", encoding="utf-8") as out:
                out.write(SOURCE)
        os.makedirs(os.path.join(cls.project, "build"))
        with open(os.path.join(cls.project, ".clang-tidy"), "w", encoding="utf-8") as out:
            out.write("Checks: '-*,readability-redundant-string-init,clang-analyzer-*'\n"
                      "WarningsAsErrors: '*'\n")
        with open(os.path.join(cls.project, "build", "compile_commands.json"), "w",
                  encoding="utf-8") as out:
            json.dump([{"directory": cls.project, "file": unit,
                        "arguments": ["c++", "-std=c++20", "-c", unit, "-o", unit + ".o"]}
                       for unit in units], out)
        subprocess.run(["git", "init", "-q", cls.project], check=True)
        subprocess.run(["git", "-C", cls.project, "add", ".clang-tidy", *units], check=True)
        result = subprocess.run([sys.executable, SCRIPT, "-p", os.path.join(cls.project, "build"),
                                 "-j", "2", "--mode", "off", *units],
                                cwd=cls.project, capture_output=True, text=True, check=False)
        cls.output = result.stdout + result.stderr
        cls.found = {unit: set() for unit in units}
        unit = None
        for line in cls.output.splitlines():
            if line.startswith("== "):
                unit = line[3:].strip()
            match = re.search(r"\[clang-analyzer-([\w.]+)", line)
            if match and unit in cls.found:
                cls.found[unit].add(match.group(1))

    def test_the_mode_for_tests_reports_every_planted_bug(self):
        self.assertEqual(self.found["tests/seeded_bugs_test.cc"], PLANTED, self.output)

    def test_the_deep_mode_finds_nothing_the_mode_for_tests_misses(self):
        self.assertTrue(self.found["core/seeded_bugs.cc"], self.output)  # it ran, deep
        self.assertLessEqual(self.found["core/seeded_bugs.cc"],
                             self.found["tests/seeded_bugs_test.cc"], self.output)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
