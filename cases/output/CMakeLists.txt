# polyseg_output: CSV and VTK (.vtr + .pvd) writers for the runner. Depends on nothing of ours.
# Included from cases/CMakeLists.txt with add_subdirectory(output).
add_library(polyseg_output
  src/csv_writer.cpp
  src/text_format.cpp
  src/vtk_writer.cpp)
add_library(PolySeg::output ALIAS polyseg_output)
set_target_properties(polyseg_output PROPERTIES EXPORT_NAME output OUTPUT_NAME polyseg_output
                                                POSITION_INDEPENDENT_CODE ON)
target_compile_features(polyseg_output PUBLIC cxx_std_20)
target_compile_options(polyseg_output PRIVATE ${POLYSEG_WARNINGS})
target_include_directories(polyseg_output
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
