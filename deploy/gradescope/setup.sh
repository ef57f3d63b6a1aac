#!/usr/bin/env bash
# Gradescope runs this once, as root, in /autograder/source, when it builds the autograder's
# image: the grader's packages (Debian's or Ubuntu's names) and its build, without its own tests.
set -euo pipefail
cd "$(dirname "$0")/grader"
./setup.sh -DGRADER_BUILD_TESTS=OFF -DGRADER_BUILD_BENCHMARKS=OFF
