grader_exercise(barycentric
  LANGUAGE cpp
  CASES barycentric_cases.cpp
  PROBE barycentric_probe.cpp
  JUDGE barycentric_exercise.cpp barycentric_judge.cpp barycentric_charts.cpp
  PREREQUISITE_CLIENT barycentric_prerequisite_client.cpp
  PREREQUISITE_SERVER barycentric_prerequisite_server.cpp
  TESTS tests/barycentric_test.cpp)
