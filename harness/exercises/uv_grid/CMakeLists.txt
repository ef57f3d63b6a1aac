grader_exercise(uv_grid
  LANGUAGE cpp
  DEPENDS normals
  RENDERS
  CASES uv_grid_cases.cpp
  PROBE uv_grid_probe.cpp
  JUDGE uv_grid_exercise.cpp uv_grid_judge.cpp uv_grid_charts.cpp
  TESTS tests/uv_grid_test.cpp)
