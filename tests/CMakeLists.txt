find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per test file tests/*_test.cpp (and tests/urdf/*_test.cpp, tests/nlopt/*_test.cpp
# when those optional targets exist).
function(ftk_add_test_dir dir)
  file(GLOB _srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}*_test.cpp")
  foreach(src IN LISTS _srcs)
    get_filename_component(name "${src}" NAME_WE)
    add_executable(${name} "${src}")
    target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
    target_link_libraries(${name} PRIVATE ftk::ftk GTest::gtest_main ftk_warnings ${ARGN})
    target_compile_definitions(${name} PRIVATE
      FTK_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
      FTK_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 600)
  endforeach()
endfunction()

ftk_add_test_dir("")
if(FTK_HAVE_URDF)
  ftk_add_test_dir("urdf/" ftk::urdf)
endif()
if(FTK_HAVE_NLOPT)
  ftk_add_test_dir("nlopt/" ftk::nlopt)
endif()

# Packaging (install fixture, the three consumer projects) and the command-line tools.
include(cmake/consumers.cmake)
if(TARGET ftk_analyze)
  include(apps/cli_tests.cmake)
endif()
