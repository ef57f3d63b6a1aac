grader_exercise(bresenham
  LANGUAGE cpp
  TIMED
  CASES bresenham_cases.cpp
  PROBE bresenham_probe.cpp
  JUDGE bresenham_exercise.cpp bresenham_judge.cpp bresenham_charts.cpp
  PREREQUISITE_CLIENT bresenham_prerequisite_client.cpp
  PREREQUISITE_SERVER bresenham_prerequisite_server.cpp
  TESTS tests/bresenham_test.cpp)
