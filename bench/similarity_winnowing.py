#!/usr/bin/env python3
"""The road not taken, measured: a token-based winnowing pass (Schleimer, Wilkerson and Aiken's, as
MOSS has it) beside similarity-tester, on the same texts. Tokens as sim makes them (names, numbers and
strings each one token; comments and layout gone), k-grams of K tokens hashed, the smallest hash of
each window of W k-grams kept, the stub's fingerprints taken out; a pair's similarity is the larger
share of one's fingerprints found in the other's, as the report's own-share.

    bench/similarity_winnowing.py                 the accuracy pairs of tests/similarity_test.cpp
    bench/similarity_winnowing.py CLASS_FOLDER    also the time for every pair of a class (bench/similarity_class.py's)
"""
import itertools
import re
import sys
import time
import zlib
from pathlib import Path

K, W = 12, 8
repo = Path(__file__).resolve().parent.parent
keywords = set("""auto bool break case char const continue default do double else enum float for if int long namespace
return short signed sizeof static struct switch unsigned void while std glm vec2 vec3 vec4 mat3 mat4 ivec2 uniform in out
inout true false nullptr template typename class public private using""".split())
token = re.compile(r'//[^\n]*|/\*.*?\*/|"(?:\\.|[^"\\])*"|\'(?:\\.|[^\'\\])*\'|#[^\n]*|[A-Za-z_]\w*|\d[\w.]*|\S', re.S)


def tokens(text):
    out = []
    for t in token.findall(text):
        if t.startswith(("//", "/*", "#")):
            continue
        if t[0] in "\"'":
            out.append("S")
        elif t[0].isdigit():
            out.append("N")
        elif t[0].isalpha() or t[0] == "_":
            out.append(t if t in keywords else "I")
        else:
            out.append(t)
    return out


def fingerprints(text):
    t = tokens(text)
    hashes = [zlib.crc32(" ".join(t[i:i + K]).encode()) for i in range(max(0, len(t) - K + 1))]
    kept = set()
    for i in range(max(1, len(hashes) - W + 1)):
        window = hashes[i:i + W]
        if window:
            kept.add(min(window))
    return kept


def similarity(a, b, stub):
    fa, fb = fingerprints(a) - stub, fingerprints(b) - stub
    if len(fa) < 3 or len(fb) < 3:
        return 0.0
    shared = len(fa & fb)
    return max(shared / len(fa), shared / len(fb))


def alternative(file):
    for folder in (repo / "harness" / "exercises").iterdir():
        if (folder / "tests" / "alternative" / file).exists():
            return (folder / "tests" / "alternative" / file).read_text()
    return None


print("winnowing, K=%d tokens, W=%d" % (K, W))
print("the copy in disguise (alt against tests/similarity/disguised), which must be high:")
for file in ["scanline.cpp", "shaders/phong.glsl"]:
    stub = fingerprints((repo / "exercises" / file).read_text())
    print("  %-26s %.2f" % (file, similarity(alternative(file), (repo / "tests/similarity/disguised" / file).read_text(), stub)))
print("independent solutions (alternative against reference), which must be low:")
for path in sorted((repo / "solutions").rglob("*")):
    if path.suffix not in (".cpp", ".glsl"):
        continue
    file = path.relative_to(repo / "solutions")
    alt = alternative(file)
    if alt is None:
        continue
    stub = fingerprints((repo / "exercises" / file).read_text())
    print("  %-26s %.2f" % (file, similarity(alt, path.read_text(), stub)))

if len(sys.argv) > 1:
    class_folder = Path(sys.argv[1])
    students = sorted(p for p in class_folder.iterdir() if p.is_dir())
    files = sorted(p.relative_to(repo / "exercises") for p in (repo / "exercises").rglob("*") if p.suffix in (".cpp", ".glsl"))
    start = time.monotonic()
    flagged = 0
    for file in files:
        stub = fingerprints((repo / "exercises" / file).read_text())
        prints = [fingerprints((s / file).read_text()) - stub for s in students if (s / file).exists()]
        for fa, fb in itertools.combinations(prints, 2):
            if len(fa) >= 3 and len(fb) >= 3:
                shared = len(fa & fb)
                flagged += max(shared / len(fa), shared / len(fb)) >= 0.6
    print("%d submissions, %d files: every pair in %.1f s (one core, Python), %d pairs at or above 60 %%" %
          (len(students), len(files), time.monotonic() - start, flagged))
