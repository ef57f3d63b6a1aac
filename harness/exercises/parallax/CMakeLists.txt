grader_exercise(parallax
  LANGUAGE glsl
  TIMED
  CASES parallax_cases.cpp
  PROBE parallax_probe.cpp
  JUDGE parallax_exercise.cpp parallax_judge.cpp parallax_charts.cpp
  TESTS tests/parallax_test.cpp)
