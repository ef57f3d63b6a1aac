grader_exercise(tangent_space
  LANGUAGE cpp
  RENDERS
  CASES tangent_space_cases.cpp
  PROBE tangent_space_probe.cpp
  JUDGE tangent_space_exercise.cpp tangent_space_judge.cpp
  TESTS tests/tangent_space_test.cpp)
