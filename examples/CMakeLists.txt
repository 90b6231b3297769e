# A program using mbm's C++ API, built against an installed mbm:
#   cmake --install build --prefix P
#   cmake -S examples -B build-example -DCMAKE_PREFIX_PATH=P && cmake --build build-example
cmake_minimum_required(VERSION 3.25)
project(mbm_examples LANGUAGES CXX)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(mbm 0.1 REQUIRED COMPONENTS benchmark)

add_executable(benchmark_dataset benchmark_dataset.cpp)
target_link_libraries(benchmark_dataset PRIVATE mbm::benchmark)
target_compile_options(benchmark_dataset PRIVATE -Wall -Wextra -Wpedantic)
