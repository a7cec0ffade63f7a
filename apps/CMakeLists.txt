find_package(CLI11 2.0 REQUIRED CONFIG)

# Where an installed tool looks for `baselines/NAME.csv` when no such local file exists.
set(_ftk_app_defs
  FTK_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  FTK_DATA_DIR_FROM_BIN="../${CMAKE_INSTALL_DATADIR}/ftk")

foreach(app ftk_analyze)
  add_executable(${app} ${app}.cpp)
  target_link_libraries(${app} PRIVATE ftk::ftk CLI11::CLI11 ftk_warnings)
  target_compile_definitions(${app} PRIVATE ${_ftk_app_defs})
  if(FTK_INSTALL)
    install(TARGETS ${app} RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
  endif()
endforeach()
