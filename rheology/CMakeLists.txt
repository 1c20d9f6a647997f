# mu(I) rheology of the chute flow: friction law, flow-regime check, fully developed (Bagnold)
# flow and the finite-volume momentum operator. Depends on the standard library only.
add_library(polyseg_rheology
  src/chute_column.cpp
  src/flow_regime.cpp
  src/fully_developed.cpp
  src/momentum.cpp
  src/mu_i.cpp
  src/status.cpp)
add_library(PolySeg::rheology ALIAS polyseg_rheology)
set_target_properties(polyseg_rheology PROPERTIES EXPORT_NAME rheology OUTPUT_NAME polyseg_rheology
                                                  POSITION_INDEPENDENT_CODE ON)
target_compile_features(polyseg_rheology PUBLIC cxx_std_20)
target_compile_options(polyseg_rheology PRIVATE ${POLYSEG_WARNINGS})
target_include_directories(polyseg_rheology PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
