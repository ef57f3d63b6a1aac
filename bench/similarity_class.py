#!/usr/bin/env python3
"""The similarity report's benchmark: a generated class of N submissions (default 300), each file of
each exercise one of: the stub untouched, the reference, a known-wrong variant of the reference
(the calibration's), the alternative, each with its names renamed and a comment of its own so that no
two are the same text; then `grader similarity CLASS` timed, RUNS times (the median is printed).

    bench/similarity_class.py [N] [RUNS] [KEEP]   (after the build; KEEP: a folder to leave the class in)
"""
import json
import random
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

repo = Path(__file__).resolve().parent.parent
count = int(sys.argv[1]) if len(sys.argv) > 1 else 300
runs = int(sys.argv[2]) if len(sys.argv) > 2 else 3
rng = random.Random(43043)

files = sorted(p.relative_to(repo / "exercises") for p in (repo / "exercises").rglob("*")
               if p.suffix in (".cpp", ".glsl"))


def exercise_folder(file):
    for folder in (repo / "harness" / "exercises").iterdir():
        if (folder / "tests" / "alternative" / file).exists() or folder.name == file.stem:
            return folder
    return None


def variants(file):
    found = {"stub": [(repo / "exercises" / file).read_text()]}
    reference = repo / "solutions" / file
    if reference.exists():
        text = reference.read_text()
        found["reference"] = [text]
        folder = exercise_folder(file)
        calibration = folder / "tests" / "calibration.json" if folder else None
        wrong = []
        if calibration and calibration.exists():
            for mutant in json.loads(calibration.read_text()).get("known_wrong", []):
                if mutant.get("file", str(file)) != str(file):
                    continue
                t = text
                for change in mutant["changes"]:
                    t = t.replace(change["find"], change["replace"], 1)
                if t != text:
                    wrong.append(t)
        found["wrong"] = wrong or [text]
    folder = exercise_folder(file)
    if folder and (folder / "tests" / "alternative" / file).exists():
        found["alternative"] = [(folder / "tests" / "alternative" / file).read_text()]
    return found


def disguise(text, student):
    names = sorted(set(re.findall(r"\b[a-z][a-z_0-9]{2,}\b", text)) - {"int", "float", "for", "return", "const", "auto",
                                                                        "void", "vec3", "vec2", "std", "glm", "include"})
    for name in rng.sample(names, min(3, len(names))):
        text = re.sub(r"\b%s\b" % name, name + "_" + student, text)
    return "// " + student + "\n" + text


kinds = ["stub", "reference", "wrong", "wrong", "alternative", "alternative"]
keep = Path(sys.argv[3]) if len(sys.argv) > 3 else None
with tempfile.TemporaryDirectory(prefix="similarity-bench-") as work:
    class_folder = (keep or Path(work)) / "class"
    by_file = {f: variants(f) for f in files}
    for k in range(count):
        student = "s%03d" % k
        for f, found in by_file.items():
            kind = rng.choice([x for x in kinds if x in found])
            text = rng.choice(found[kind])
            target = class_folder / student / f
            target.parent.mkdir(parents=True, exist_ok=True)
            target.write_text(text if kind == "stub" else disguise(text, student))
        for header in (repo / "exercises").glob("*.hpp"):
            shutil.copy(header, class_folder / student / header.name)
    seconds, done = [], None
    for run in range(runs):
        out = Path(work) / ("out%d" % run)
        start = time.monotonic()
        done = subprocess.run([str(repo / "build" / "grader"), "similarity", str(class_folder), "--out", str(out)],
                              capture_output=True, text=True)
        seconds.append(time.monotonic() - start)
        if done.returncode != 0:
            sys.exit("grader similarity failed: " + done.stdout + done.stderr)
    if done:
        print(done.stdout.strip())
    if seconds:
        print("%d submissions, %d files each: %s s (median %.1f s of %d runs)" %
              (count, len(files), ", ".join("%.1f" % s for s in seconds), statistics.median(seconds), runs))
