#!/usr/bin/env python3
"""Checks of the user documents, run by CTest. Usage: check_docs.py SOURCE_DIR length|links.

- length: README.md is the front door, at most 200 lines (the reference lives in docs/).
- links: every relative link and image in README.md, CONTRIBUTING.md, CHANGELOG.md and docs/*.md points at a file
  that exists in the tree, and a link's #anchor at a heading of that file (GitHub's anchors). Links inside code
  are not links. Standard library only."""

import glob
import os
import re
import sys

README_MAX_LINES = 200
LINK = re.compile(r"!?\[(?:[^\[\]]|\[[^\]]*\])*\]\(([^()\s]+)(?:\s+\"[^\"]*\")?\)")


def prose_lines(path):
    """(line number, text) of a markdown file outside fenced code blocks, with inline code removed."""
    fenced = False
    with open(path, encoding="utf-8") as stream:
        for number, line in enumerate(stream, start=1):
            if line.lstrip().startswith("```"):
                fenced = not fenced
                continue
            if not fenced:
                yield number, re.sub(r"`[^`]*`", "", line)


def heading_text(path):
    """GitHub's anchors of a markdown file's headings: lower case, punctuation dropped (the backticks of inline code
    too: `arap view` gives arap-view), spaces made hyphens."""
    found = set()
    fenced = False
    with open(path, encoding="utf-8") as stream:
        for line in stream:
            if line.lstrip().startswith("```"):
                fenced = not fenced
            elif not fenced:
                match = re.match(r"#{1,6}\s+(.*?)\s*#*\s*$", line)
                if match:
                    found.add(re.sub(r"[^\w\- ]", "", match.group(1).lower()).replace(" ", "-"))
    return found


def check_links(source):
    files = [os.path.join(source, name) for name in ("README.md", "CONTRIBUTING.md", "CHANGELOG.md")]
    files += sorted(glob.glob(os.path.join(source, "docs", "*.md")))
    problems, count = [], 0
    for path in (f for f in files if os.path.exists(f)):
        shown = os.path.relpath(path, source)
        for number, line in prose_lines(path):
            for target in LINK.findall(line):
                if re.match(r"[a-z][a-z0-9+.-]*:", target):  # https:, mailto:
                    continue
                count += 1
                name, _, anchor = target.partition("#")
                resolved = os.path.normpath(os.path.join(os.path.dirname(path), name)) if name else path
                if not os.path.exists(resolved):
                    problems.append(f"{shown}: line {number}: the link '{target}' points at "
                                    f"{os.path.relpath(resolved, source)}, which does not exist.")
                elif anchor and resolved.endswith(".md") and anchor not in heading_text(resolved):
                    problems.append(f"{shown}: line {number}: the link '{target}' names the anchor #{anchor}, but "
                                    f"{os.path.relpath(resolved, source)} has no heading with that anchor.")
    return problems, count


def main():
    source, check = sys.argv[1], sys.argv[2]
    if check == "length":
        with open(os.path.join(source, "README.md"), encoding="utf-8") as stream:
            lines = stream.read().count("\n")
        if lines > README_MAX_LINES:
            print(f"README.md: {lines} lines, but the front door has at most {README_MAX_LINES}; move the "
                  "reference into docs/.")
            return 1
        print(f"README.md: {lines} lines (at most {README_MAX_LINES}).")
        return 0
    if check == "links":
        problems, count = check_links(source)
        for problem in problems:
            print(problem)
        if count == 0:
            print("No relative link found: the check itself is broken.")
            return 1
        print(f"{count} relative links checked, {len(problems)} broken.")
        return 1 if problems else 0
    print(f"check_docs.py: unknown check '{check}'; expected length or links.")
    return 2


if __name__ == "__main__":
    sys.exit(main())
