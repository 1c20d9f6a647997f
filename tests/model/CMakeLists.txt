# The coupled model: scene reader, layer analysis, checkpoints, chute physics.
polyseg_add_test(polyseg_model_tests
  SOURCES scene_reader_test.cpp layers_test.cpp checkpoint_test.cpp chute_physics_test.cpp
          flow_model_test.cpp flow2d_scene_test.cpp flow2d_runner_test.cpp chute_jacobian_test.cpp
  LIBRARIES PolySeg::model)
target_compile_definitions(polyseg_model_tests PRIVATE POLYSEG_CASES_DIR="${PROJECT_SOURCE_DIR}/cases")
