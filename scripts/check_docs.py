#!/usr/bin/env python3
"""Fails when the method document (docs/algorithms.md) and the code that cites it drift apart.

Checks, over the repository's tracked files (git ls-files; a walk of the tree when there is no git):
  1. no file outside docs/ cites the old design document that lived outside the repository;
  2. every "docs/algorithms.md section N" (or "sections N and M", "sections N, M and K"; N may be N.M; the words may
     wrap onto the next comment line) names a section heading of docs/algorithms.md ("## N." or "### N.M");
  3. every `file:function` the document names exists: the file is in the repository and contains the name;
  4. every test the document's section 6 names exists: a GoogleTest Suite.Name in tests/, or a CTest name added with
     add_test(NAME ...).
Python 3 standard library only. Usage: check_docs.py [REPO_ROOT] (default: the parent of this script's folder).
"""
import os
import re
import subprocess
import sys

DOC = "docs/algorithms.md"
# The old document's name, spelled so that this script does not cite it itself.
OLD_DOC = "ALGORITHMS" + ".md"
TEXT_SUFFIXES = (".md", ".txt", ".glsl", ".comp", ".h", ".hpp", ".cpp", ".c", ".py", ".sh", ".json", ".cmake",
                 ".html", ".js", ".css", ".yml", ".yaml", ".in")
TEXT_NAMES = ("CMakeLists.txt",)
SKIP_DIRS = {".git", "build", "out"}

# A citation may wrap onto the next comment line ("docs/algorithms.md\n// section 4").
_GAP = r"(?:\s|//|#|\*)+"
CITATION = re.compile(r"docs/algorithms\.md,?" + _GAP + r"sections?" + _GAP +
                      r"((?:\d+(?:\.\d+)?)(?:(?:\s*,\s*|\s+and\s+|\s+or\s+)\d+(?:\.\d+)?)*)")
SECTION_HEADING = re.compile(r"^(#{2,3})\s+(\d+(?:\.\d+)?)\.?\s", re.MULTILINE)
FILE_FUNCTION = re.compile(r"`([A-Za-z0-9_./-]+\.[A-Za-z0-9]+):([A-Za-z_][A-Za-z0-9_]*)`")
TEST_NAME = re.compile(r"`([A-Z][A-Za-z0-9_]*)\.([A-Z][A-Za-z0-9_]*)`")
CTEST_NAME = re.compile(r"`([a-z][a-z0-9_]*)`")


def tracked_files(root):
    try:
        out = subprocess.run(["git", "-C", root, "ls-files", "-z"], check=True, capture_output=True).stdout
        return [f for f in out.decode("utf-8", "replace").split("\0") if f]
    except (OSError, subprocess.CalledProcessError):
        files = []
        for d, dirs, names in os.walk(root):
            dirs[:] = [x for x in dirs if x not in SKIP_DIRS]
            files += [os.path.relpath(os.path.join(d, n), root) for n in names]
        return files


def is_text(path):
    return path.endswith(TEXT_SUFFIXES) or os.path.basename(path) in TEXT_NAMES


def read(root, path):
    try:
        with open(os.path.join(root, path), encoding="utf-8", errors="replace") as f:
            return f.read()
    except OSError:
        return None


def sections_of(doc_text):
    return {m.group(2) for m in SECTION_HEADING.finditer(doc_text)}


def line_of(text, pos):
    return text.count("\n", 0, pos) + 1


def check(root):
    problems = []
    doc_text = read(root, DOC)
    if doc_text is None:
        return ["%s is missing" % DOC]
    sections = sections_of(doc_text)
    files = [f for f in tracked_files(root) if is_text(f)]
    for path in files:
        text = read(root, path)
        if text is None:
            continue
        # 1. The old design document.
        if not path.startswith("docs/"):
            for m in re.finditer(re.escape(OLD_DOC), text):
                problems.append("%s:%d: cites %s (outside the repository): cite %s instead" %
                                (path, line_of(text, m.start()), OLD_DOC, DOC))
        # 2. Sections that exist.
        for m in CITATION.finditer(text):
            for n in re.findall(r"\d+(?:\.\d+)?", m.group(1)):
                if n not in sections:
                    problems.append("%s:%d: cites %s section %s, which does not exist (sections: %s)" %
                                    (path, line_of(text, m.start()), DOC, n, ", ".join(sorted(sections))))
    # 3. file:function entries of the document.
    entries = FILE_FUNCTION.findall(doc_text)
    if not entries:
        problems.append("%s: names no `file:function` (the paper-term table is gone?)" % DOC)
    for path, function in entries:
        text = read(root, path)
        if text is None:
            problems.append("%s: `%s:%s`: no file %s" % (DOC, path, function, path))
        elif not re.search(r"\b%s\b" % re.escape(function), text):
            problems.append("%s: `%s:%s`: %s has no %s" % (DOC, path, function, path, function))
    # 4. Tests named in section 6.
    m = re.search(r"^## 6\..*?(?=^## \d|\Z)", doc_text, re.MULTILINE | re.DOTALL)
    if m:
        tests = "\n".join(read(root, f) or "" for f in files if f.startswith("tests/") and f.endswith(".cpp"))
        cmake = "\n".join(read(root, f) or "" for f in files if os.path.basename(f) == "CMakeLists.txt")
        for suite, name in TEST_NAME.findall(m.group(0)):
            if not re.search(r"TEST(?:_F|_P)?\(\s*%s\s*,\s*%s\s*\)" % (suite, name), tests):
                problems.append("%s section 6: test %s.%s not found in tests/" % (DOC, suite, name))
        for name in CTEST_NAME.findall(m.group(0)):
            if not re.search(r"add_test\(\s*NAME\s+%s\b" % name, cmake):
                problems.append("%s section 6: CTest %s not found in any add_test(NAME ...)" % (DOC, name))
    return problems


def main():
    root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), ".."))
    problems = check(root)
    for p in problems:
        print(p)
    if problems:
        print("check_docs: %d problem(s)" % len(problems))
        return 1
    print("check_docs: %s and its citations agree" % DOC)
    return 0


if __name__ == "__main__":
    sys.exit(main())
