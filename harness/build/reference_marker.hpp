// Compiled into every object made from solutions/ (CMake forces it in with -include): a string
// that no public file holds. The sandbox's tests look for it, and for pieces of every other
// secret, everywhere a confined compiler or test program could look (tests/sandbox_test.cpp).
#pragma once

// Written in two pieces, so that this file (which a student kit holds) does not hold it whole.
[[gnu::used]] static char const grader_reference_marker[] = "csc43043-reference-" "marker-5e0d7c31";
