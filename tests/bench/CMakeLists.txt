find_package(benchmark REQUIRED)

file(GLOB _bench_srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp")
foreach(src IN LISTS _bench_srcs)
  get_filename_component(name "${src}" NAME_WE)
  add_executable(${name} "${src}")
  target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}/tests")
  target_link_libraries(${name} PRIVATE ftk::ftk benchmark::benchmark_main ftk_warnings)
  target_compile_definitions(${name} PRIVATE FTK_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
endforeach()
# The design benchmark also compares the NLopt backends when they are built.
if(TARGET design_bench AND FTK_HAVE_NLOPT)
  target_link_libraries(design_bench PRIVATE ftk::nlopt)
  target_compile_definitions(design_bench PRIVATE FTK_BENCH_WITH_NLOPT=1)
endif()

# The structured-arm campaign (issue 10): a program of its own, not a Google Benchmark.
#   structured_campaign [cases_4joint=500] [cases_7joint=100] [seed=1]
add_executable(structured_campaign structured_campaign.cpp)
target_include_directories(structured_campaign PRIVATE "${PROJECT_SOURCE_DIR}/tests")
target_link_libraries(structured_campaign PRIVATE ftk::ftk ftk_warnings)
