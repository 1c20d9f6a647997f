polyseg_add_benchmark(polyseg_transport_bench SOURCES transport_bench.cpp
  LIBRARIES PolySeg::transport)
