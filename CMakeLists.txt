cmake_minimum_required(VERSION 3.25)
project(ftk
  VERSION 0.1.0
  DESCRIPTION "Design of optimally fault-tolerant redundant manipulators"
  LANGUAGES CXX)

include(GNUInstallDirs)
include(CMakeDependentOption)

option(FTK_BUILD_APPS "Build the ftk_analyze and ftk_design tools" ${PROJECT_IS_TOP_LEVEL})
option(FTK_BUILD_TESTS "Build the test suite (unit, command-line and packaging tests)" ${PROJECT_IS_TOP_LEVEL})
option(FTK_BUILD_UNIT_TESTS "With FTK_BUILD_TESTS: build the GoogleTest unit tests too" ON)
option(FTK_BUILD_BENCHMARKS "Build the Google Benchmark binaries" ${PROJECT_IS_TOP_LEVEL})
option(FTK_INSTALL "Generate the install rules" ${PROJECT_IS_TOP_LEVEL})
option(FTK_WITH_URDF "Build the optional ftk::urdf target (urdfdom)" ON)
option(FTK_WITH_NLOPT "Build the optional ftk::nlopt target (NLopt)" ON)
option(FTK_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)

# ---- core: header-only on Eigen ---------------------------------------------------------------
if(NOT TARGET Eigen3::Eigen)
  find_package(Eigen3 3.4 REQUIRED NO_MODULE)
endif()

add_library(ftk INTERFACE)
add_library(ftk::ftk ALIAS ftk)
target_include_directories(ftk INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ftk INTERFACE Eigen3::Eigen)
target_compile_features(ftk INTERFACE cxx_std_17)

# ---- optional parts ---------------------------------------------------------------------------
include(cmake/ftkOptionalTargets.cmake)

# ---- warnings for ftk's own binaries (not propagated to users) --------------------------------
add_library(ftk_warnings INTERFACE)
target_compile_options(ftk_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-Wall -Wextra -Wpedantic
    $<$<BOOL:${FTK_WARNINGS_AS_ERRORS}>:-Werror>>)

if(FTK_BUILD_APPS)
  add_subdirectory(apps)
endif()

if(FTK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(FTK_BUILD_BENCHMARKS)
  add_subdirectory(tests/bench)
endif()

if(FTK_INSTALL)
  include(cmake/ftkInstall.cmake)
endif()
