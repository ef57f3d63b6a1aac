grader_exercise(env_mapping
  LANGUAGE glsl
  CASES env_mapping_cases.cpp
  PROBE env_mapping_probe.cpp env_mapping_environment.cpp
  JUDGE env_mapping_exercise.cpp env_mapping_judge.cpp env_mapping_charts.cpp
  SHADERS shaders/env_mapping_unit_test.frag shaders/env_mapping_skybox.frag shaders/env_mapping_background.frag
          shaders/env_mapping_sphere.vert shaders/env_mapping_sphere.frag
  TESTS tests/env_mapping_test.cpp)
