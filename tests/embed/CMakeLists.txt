# A tiny external project that embeds the installed PolySeg moment core:
#   cmake -S tests/embed -B <dir> -DCMAKE_PREFIX_PATH=<install prefix>
cmake_minimum_required(VERSION 3.22)
project(PolySegEmbedExample LANGUAGES CXX)

find_package(PolySeg 0.1 REQUIRED COMPONENTS pbe)

add_executable(invert_table_5_1 main.cpp)
target_link_libraries(invert_table_5_1 PRIVATE PolySeg::pbe)
