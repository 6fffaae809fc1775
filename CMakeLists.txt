cmake_minimum_required(VERSION 3.25)
project(cytosol LANGUAGES CXX VERSION 0.1)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(CYTOSOL_WERROR "Treat warnings as errors" OFF)
option(CYTOSOL_NATIVE "Tune for this machine's CPU (-march=native)" ON)
option(CYTOSOL_BENCH "Build the Google Benchmark suite" ON)
option(CYTOSOL_SANITIZE "Build with AddressSanitizer and UBSan" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenMP REQUIRED)
find_package(GTest REQUIRED)

add_library(cytosol_flags INTERFACE)
target_compile_options(cytosol_flags INTERFACE -Wall -Wextra -Wpedantic
  $<$<BOOL:${CYTOSOL_WERROR}>:-Werror>
  $<$<AND:$<BOOL:${CYTOSOL_NATIVE}>,$<CONFIG:Release>>:-march=native>)
if(CYTOSOL_SANITIZE)
  target_compile_options(cytosol_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(cytosol_flags INTERFACE -fsanitize=address,undefined)
endif()
target_link_libraries(cytosol_flags INTERFACE Eigen3::Eigen OpenMP::OpenMP_CXX)
target_include_directories(cytosol_flags INTERFACE ${CMAKE_SOURCE_DIR})

enable_testing()
add_subdirectory(solver)
add_subdirectory(harness)
add_subdirectory(tests)
if(CYTOSOL_BENCH)
  add_subdirectory(bench)
endif()
