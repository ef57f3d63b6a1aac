grader_exercise(scanline
  LANGUAGE cpp
  DEPENDS bresenham barycentric
  TIMED
  CASES scanline_cases.cpp
  PROBE scanline_probe.cpp
  JUDGE scanline_exercise.cpp scanline_judge.cpp scanline_charts.cpp
  TESTS tests/scanline_test.cpp)
