# output writer tests (CSV, VTK .vtr/.pvd)
polyseg_add_test(polyseg_output_tests
  SOURCES csv_writer_test.cpp vtk_writer_test.cpp
  LIBRARIES PolySeg::output)
