find_package(benchmark REQUIRED)

file(GLOB _bench_srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp")
# kdl_bench.cpp needs Orocos KDL: built below, only when it is found.
list(FILTER _bench_srcs EXCLUDE REGEX "/kdl_bench\\.cpp$")
foreach(src IN LISTS _bench_srcs)
  get_filename_component(name "${src}" NAME_WE)
  add_executable(${name} "${src}")
  target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}/tests")
  target_link_libraries(${name} PRIVATE ftk::ftk benchmark::benchmark_main ftk_warnings)
  target_compile_definitions(${name} PRIVATE FTK_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
endforeach()
# The design benchmark also compares the NLopt backends when they are built; it links ftk_design's
# NLopt shapes (apps/CMakeLists.txt) where the tools are built, rather than compiling them again.
if(TARGET design_bench AND FTK_HAVE_NLOPT)
  target_link_libraries(design_bench PRIVATE ftk::nlopt)
  target_compile_definitions(design_bench PRIVATE FTK_BENCH_WITH_NLOPT=1)
  if(TARGET ftk_design_nlopt_shapes AND TARGET ftk::precompiled)
    target_link_libraries(design_bench PRIVATE ftk_design_nlopt_shapes)
    target_compile_definitions(design_bench PRIVATE FTK_PRECOMPILED_NLOPT=1)
  endif()
endif()

# FK + Jacobian of the PA-10 against Orocos KDL (Debian: liborocos-kdl-dev), which must compute
# the same pose and Jacobian first. Debian's orocos_kdl config defines no imported target, only
# orocos_kdl_LIBRARIES (the bare library name) and orocos_kdl_INCLUDE_DIRS.
find_package(orocos_kdl CONFIG QUIET)
set(_ftk_kdl_library "")
if(TARGET orocos-kdl)
  set(_ftk_kdl_library orocos-kdl)
elseif(orocos_kdl_FOUND)
  find_library(FTK_OROCOS_KDL_LIBRARY NAMES ${orocos_kdl_LIBRARIES}
    HINTS "${orocos_kdl_DIR}/../..")
  if(FTK_OROCOS_KDL_LIBRARY)
    set(_ftk_kdl_library "${FTK_OROCOS_KDL_LIBRARY}")
  endif()
endif()
if(_ftk_kdl_library)
  message(STATUS "ftk: kdl_bench built (Orocos KDL ${orocos_kdl_VERSION})")
  add_executable(kdl_bench kdl_bench.cpp)
  target_include_directories(kdl_bench PRIVATE "${PROJECT_SOURCE_DIR}/tests")
  # As system headers: warnings in KDL's headers and what they include are not ours to fix.
  target_include_directories(kdl_bench SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(kdl_bench PRIVATE ftk::ftk benchmark::benchmark ${_ftk_kdl_library}
    ftk_warnings)
  target_compile_definitions(kdl_bench PRIVATE FTK_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  # The agreement check alone (well under a second), in the ci workflow's ctest run.
  add_test(NAME bench.kdl_agrees COMMAND kdl_bench --check-only)
  set_tests_properties(bench.kdl_agrees PROPERTIES TIMEOUT 60)
else()
  message(STATUS "ftk: kdl_bench not built (Orocos KDL not found: liborocos-kdl-dev)")
endif()

# The structured-arm campaign (issue 10): a program of its own, not a Google Benchmark.
#   structured_campaign [cases_4joint=500] [cases_7joint=100] [seed=1]
add_executable(structured_campaign structured_campaign.cpp)
target_include_directories(structured_campaign PRIVATE "${PROJECT_SOURCE_DIR}/tests")
target_link_libraries(structured_campaign PRIVATE ftk::ftk ftk_warnings)

# These benchmarks call functions ftk::precompiled compiles (the measure, its two methods, the
# two-failure measure, the map and the coordinate ascent of the shapes of
# include/ftk/detail/shapes.hpp). Linking it, each runs the library's instance of the same code
# instead of compiling a copy of its own, which took minutes of CI's build per benchmark.
if(TARGET ftk::precompiled)
  foreach(name design_bench manifold_bench map_bench measure_bench two_failures_bench
      structured_campaign)
    if(TARGET ${name})
      target_link_libraries(${name} PRIVATE ftk::precompiled)
    endif()
  endforeach()
endif()
