grader_exercise(normals
  LANGUAGE cpp
  RENDERS
  TIMED
  CASES normals_cases.cpp
  PROBE normals_probe.cpp
  JUDGE normals_exercise.cpp normals_judge.cpp normals_charts.cpp
  PREREQUISITE_CLIENT normals_prerequisite_client.cpp
  PREREQUISITE_SERVER normals_prerequisite_server.cpp
  TESTS tests/normals_test.cpp)
