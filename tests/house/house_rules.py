#!/usr/bin/env python3
"""The house rules of paprsek's sources, checked (ctest house_rules):

- a shape's kind is tested outside src/geometry in at most 12 places (holds_alternative<,
  get_if<, ShapeKind:: and shapeAs<, counted per line): consumers reach a shape through the one
  dispatch of geometry/shapes.h (visitShape, worldForm, convexSolid);
- no source file under src/ is longer than 800 lines;
- no function is longer than 150 lines, and none in src/apps longer than 80.

usage: house_rules.py SOURCE_DIR [--report]   (--report lists the longest functions)
"""
import re
import sys
from pathlib import Path

MAX_SHAPE_SWITCHES = 12
MAX_FILE_LINES = 800
MAX_FUNCTION_LINES = 150
MAX_APPS_FUNCTION_LINES = 80
SWITCH = re.compile(r"holds_alternative<|get_if<|ShapeKind::|shapeAs<")
CONTROL = re.compile(r"\b(if|for|while|switch|catch|do|else|try)\s*(\(.*\))?\s*$", re.S)
SCOPE = re.compile(r"\b(namespace|class|struct|union|enum)\b[^()]*$", re.S)
FUNCTION_TAIL = re.compile(
    r"\)\s*(const|noexcept|override|final|mutable|&|\s)*(->\s*[\w:<>,\s*&]+)?\s*$", re.S)


def strip(text):
    """Comments and literals blanked, newlines kept (line numbers stay)."""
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
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif text.startswith('R"', i):
            m = re.match(r'R"([^(]*)\(', text[i:])
            end = text.find(")" + m.group(1) + '"', i) if m else -1
            j = n if end < 0 else end + len(m.group(1)) + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(c + " " * (j - i - 1) + c)
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def functions(text):
    """(name, first line, line count) of every function defined at namespace or class scope."""
    code = strip(text)
    found = []
    stack = []  # per open brace: "scope", "function" or "block"
    header_start = 0
    for i, c in enumerate(code):
        if c == "{":
            header = code[header_start:i]
            inside_function = any(s[0] == "function" for s in stack)
            kind = "block"
            if not inside_function:
                h = header.strip()
                if SCOPE.search(h) and "(" not in h.split("=")[0][-200:]:
                    kind = "scope"
                elif h.startswith("extern"):
                    kind = "scope"
                elif (FUNCTION_TAIL.search(h) or re.search(r"\)\s*:\s*\w", h)) and not CONTROL.search(h) \
                        and "=" not in h.split("(")[0]:
                    kind = "function"
                if kind == "function":
                    lead = len(header) - len(header.lstrip())
                    start = code.count("\n", 0, header_start + lead) + 1
                    name = re.findall(r"([~\w:]+)\s*\(", h)
                    stack.append(("function", start, name[0] if name else "?"))
                    header_start = i + 1
                    continue
            stack.append((kind, 0, ""))
            header_start = i + 1
        elif c == "}":
            if stack:
                kind, start, name = stack.pop()
                if kind == "function":
                    end = code.count("\n", 0, i) + 1
                    found.append((name, start, end - start + 1))
            header_start = i + 1
        elif c == ";":
            header_start = i + 1
    return found


def main():
    root = Path(sys.argv[1])
    report = "--report" in sys.argv
    problems = []
    sources = sorted(p for p in (root / "src").rglob("*") if p.suffix in (".h", ".cpp"))
    switches = []
    longest = []
    for path in sources:
        rel = path.relative_to(root).as_posix()
        text = path.read_text(encoding="utf-8")
        lines = text.count("\n")
        if lines > MAX_FILE_LINES:
            problems.append(f"{rel}: {lines} lines (at most {MAX_FILE_LINES})")
        if not rel.startswith("src/geometry/"):
            for number, line in enumerate(strip(text).splitlines(), 1):
                if SWITCH.search(line):
                    switches.append(f"{rel}:{number}")
        limit = MAX_APPS_FUNCTION_LINES if rel.startswith("src/apps/") else MAX_FUNCTION_LINES
        for name, start, count in functions(text):
            longest.append((count, f"{rel}:{start} {name}"))
            if count > limit:
                problems.append(f"{rel}:{start}: {name} is {count} lines (at most {limit})")
    if len(switches) > MAX_SHAPE_SWITCHES:
        problems.append(f"{len(switches)} shape type tests outside src/geometry (at most "
                        f"{MAX_SHAPE_SWITCHES}): " + ", ".join(switches))
    if report:
        for count, where in sorted(longest, reverse=True)[:25]:
            print(f"{count:5d} {where}")
        print(f"shape type tests outside src/geometry: {len(switches)}")
    for p in problems:
        print("house_rules: " + p, file=sys.stderr)
    if not problems:
        print(f"house_rules: {len(sources)} sources, {len(longest)} functions, "
              f"{len(switches)} shape type tests outside src/geometry: within the rules")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
