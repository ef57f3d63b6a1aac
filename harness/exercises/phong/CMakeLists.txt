grader_exercise(phong
  LANGUAGE glsl
  CASES phong_cases.cpp
  PROBE phong_probe.cpp
  JUDGE phong_exercise.cpp phong_judge.cpp phong_charts.cpp
  VIEW phong_view.cpp
  TESTS tests/phong_test.cpp
  BENCH tests/render_cost.cpp)  # the render half of the engine, measured on phong's render tests
