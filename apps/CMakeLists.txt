find_package(CLI11 2.0 REQUIRED CONFIG)
find_package(Threads REQUIRED)

# The tools measure, map and design through the facades (ftk/analyze.hpp, ftk/region/map.hpp,
# ftk/design/run.hpp), whose shapes' measure ftk::precompiled compiles once for all three;
# ftk_design's NLopt backend compiles its shapes in translation units of their own
# (ftk_shape_sources), so that they build in parallel.
foreach(app ftk_analyze ftk_design ftk_map)
  add_executable(${app} ${app}.cpp)
  target_include_directories(${app} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(${app} PRIVATE ftk::ftk CLI11::CLI11 ftk_warnings)
  if(TARGET ftk::precompiled)
    target_link_libraries(${app} PRIVATE ftk::precompiled)
  endif()
  # Where an installed tool looks for `baselines/NAME.csv` and `robots/NAME.urdf` when no such
  # local file exists.
  target_compile_definitions(${app} PRIVATE
    FTK_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
    FTK_DATA_DIR_FROM_BIN="../${CMAKE_INSTALL_DATADIR}/ftk")
  # --urdf where the optional ftk::urdf target exists.
  if(TARGET ftk::urdf)
    target_link_libraries(${app} PRIVATE ftk::urdf)
    target_compile_definitions(${app} PRIVATE FTK_HAVE_URDF=1)
  endif()
  if(FTK_INSTALL)
    install(TARGETS ${app} RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
  endif()
endforeach()

# ftk_merge joins the --shard outputs of ftk_design and ftk_map (apps/campaign.hpp); it measures
# nothing, so it needs neither the precompiled shapes nor URDF.
add_executable(ftk_merge ftk_merge.cpp)
target_include_directories(ftk_merge PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(ftk_merge PRIVATE ftk::ftk CLI11::CLI11 ftk_warnings)
if(FTK_INSTALL)
  install(TARGETS ftk_merge RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
endif()

target_link_libraries(ftk_design PRIVATE Threads::Threads)
target_link_libraries(ftk_map PRIVATE Threads::Threads)
if(TARGET ftk::nlopt)
  # The NLopt shapes as objects of their own, which design_bench (tests/bench) links too.
  ftk_shape_sources(_ftk_nlopt_srcs ftk_design_nlopt "ftk/design/nlopt/run.hpp"
    FTK_DETAIL_NLOPT_INSTANCES)
  add_library(ftk_design_nlopt_shapes OBJECT ${_ftk_nlopt_srcs})
  target_link_libraries(ftk_design_nlopt_shapes PRIVATE ftk::ftk ftk::nlopt ftk_warnings)
  if(TARGET ftk::precompiled)
    target_link_libraries(ftk_design_nlopt_shapes PRIVATE ftk::precompiled)
  endif()
  target_compile_definitions(ftk_design_nlopt_shapes PRIVATE FTK_PRECOMPILED_NLOPT=1)
  target_link_libraries(ftk_design PRIVATE ftk_design_nlopt_shapes ftk::nlopt)
  target_compile_definitions(ftk_design PRIVATE FTK_HAVE_NLOPT=1 FTK_PRECOMPILED_NLOPT=1)
endif()
