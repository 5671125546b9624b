#!/usr/bin/env python3
"""Every code identifier that docs/architecture.md and docs/life-of-a-frame.md quote exists in
the code, and every "FILE: function" step of docs/life-of-a-frame.md names a file that has it.

A quoted token (between backticks) counts as code when it is a C++ name: qualified (A::b),
camelCase, PascalCase with more than one word, a k-constant (kName) or written as a call (name()).
Each part of a qualified name must occur in the sources (src/, tests/, bench/, shaders/,
scripts/, cmake/). Names of other projects that the document cites are listed below.
Exit 0 when all are found; otherwise the missing names, one a line, and exit 1.
"""
import os
import re
import sys

# Names of other projects' APIs that the document quotes: Highway's BlendedStore, assimp's
# post-processing steps (aiProcess_ and the name), pbrt's OffsetRayOrigin.
EXTERNAL = {"BlendedStore", "FlipUVs", "JoinIdenticalVertices", "OffsetRayOrigin",
            "ValidateDataStructure"}

root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "..")
DOCS = ("architecture.md", "life-of-a-frame.md")
doc = "\n".join(open(os.path.join(root, "docs", d), encoding="utf-8").read() for d in DOCS)

names = set()
for token in re.findall(r"`([^`\n]+)`", doc):
    m = re.fullmatch(r"([A-Za-z_][A-Za-z0-9_]*(?:::[A-Za-z_~][A-Za-z0-9_]*)*)(\(.*\))?", token.strip())
    if not m:
        continue
    name = m.group(1)
    if ("::" in name or re.search(r"[a-z][A-Z]", name) or m.group(2) is not None
            or re.fullmatch(r"[A-Z][a-z]+[A-Z][A-Za-z0-9]*", name)
            or re.fullmatch(r"k[A-Z][A-Za-z0-9]*", name)):
        names.add(name)

source = []
for folder in ("src", "tests", "bench", "shaders", "scripts", "cmake"):
    for path, _, files in os.walk(os.path.join(root, folder)):
        for f in files:
            with open(os.path.join(path, f), encoding="utf-8", errors="ignore") as text:
                source.append(text.read())
source.append(open(os.path.join(root, "CMakeLists.txt"), encoding="utf-8").read())
code = "\n".join(source)
words = set(re.findall(r"[A-Za-z_~][A-Za-z0-9_]*", code))

missing = sorted(n for n in names - EXTERNAL
                 if not all(part in words for part in n.split("::")))
for n in missing:
    print(f"docs quote `{n}`, which the code does not have")

# The life of a frame: "src/x/y.cpp: Name" and the names after it in that step ("`a`, `b`")
# are in that file; every file it names exists.
life = open(os.path.join(root, "docs", "life-of-a-frame.md"), encoding="utf-8").read()
steps = 0
for m in re.finditer(r"`?((?:src|shaders)/[\w/.]+)(?::\s+([A-Za-z_][\w:~]*))?[`,.):\s]", life):
    path, name = m.group(1).rstrip("/."), m.group(2)
    full = os.path.join(root, path)
    if not os.path.exists(full):
        print(f"docs/life-of-a-frame.md names {path}, which does not exist")
        missing.append(path)
        continue
    if name and os.path.isfile(full):
        steps += 1
        text = open(full, encoding="utf-8", errors="ignore").read()
        if name.split("::")[-1] not in re.findall(r"[A-Za-z_~][A-Za-z0-9_]*", text):
            print(f"docs/life-of-a-frame.md: {path} has no {name}")
            missing.append(name)
print(f"identifiers: {len(names)} quoted, {steps} life-of-a-frame steps, {len(missing)} missing")
sys.exit(1 if missing else 0)
