find_package(benchmark REQUIRED)

file(GLOB _bench_srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp")
foreach(src IN LISTS _bench_srcs)
  get_filename_component(name "${src}" NAME_WE)
  add_executable(${name} "${src}")
  target_link_libraries(${name} PRIVATE ftk::ftk benchmark::benchmark_main ftk_warnings)
  target_compile_definitions(${name} PRIVATE FTK_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
endforeach()
