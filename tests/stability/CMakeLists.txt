# The stiff/extreme suite (cases/stiff/suite.toml), reduced, its manifest reader, and the
# bad-input property test of the pbe inversion and DQMOM solve.
polyseg_add_test(polyseg_stability_tests
  SOURCES stiff_suite_test.cpp stiff_physics_test.cpp suite_reader_test.cpp bad_input_property_test.cpp
  LIBRARIES PolySeg::cases)
target_compile_definitions(polyseg_stability_tests PRIVATE POLYSEG_STIFF_DIR="${PROJECT_SOURCE_DIR}/cases/stiff")
# The work-precision plot script's own checks (observed orders, Pareto front).
add_test(NAME plot_study_self_test COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/cases/plot/plot_study.py --self-test)
