grader_exercise(matrices
  LANGUAGE cpp
  RENDERS
  CASES matrices_cases.cpp
  PROBE matrices_probe.cpp
  JUDGE matrices_exercise.cpp matrices_judge.cpp matrices_charts.cpp
  TESTS tests/matrices_test.cpp)
