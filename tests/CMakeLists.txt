find_package(GTest REQUIRED)
include(GoogleTest)

# Unit-test executables. Files that instantiate the same (task, joint count) code are compiled
# together, as one unity translation unit, so that what they share (tracers, locked-joint
# sweeps, IK of the same shapes) is instantiated once instead of once per file. Every other
# *_test.cpp of tests/, support/ (the shared helpers' own test) and the layer folders
# (kinematics/, measure/, design/, io/; urdf/ and design/nlopt/ when those optional targets
# exist) is an executable of its own; so are the files that must be: arc_set_test (libstdc++
# debug mode) and jacobian_svd_test (EIGEN_RUNTIME_NO_MALLOC), whose macros change the headers
# for the whole translation unit.
if(FTK_BUILD_UNIT_TESTS)
set(_ftk_test_groups
  core_tests "io/dh_csv_test,dispatch_test,kinematics/jacobian_derivatives_test,kinematics/forward_kinematics_test"
  measure_tests "kinematics/ik_test,kinematics/singularity_test,measure/manifold_tracer_test,measure/locked_joint_test,measure/eq7_test,measure/measure_agreement_test,measure/joint_limits_test,design/design_test")

function(ftk_add_test_executable name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;LIBS")
  add_executable(${name} ${arg_SOURCES})
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(${name} PRIVATE ftk::ftk GTest::gtest_main ftk_warnings ${arg_LIBS})
  target_compile_definitions(${name} PRIVATE
    FTK_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
    FTK_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  list(LENGTH arg_SOURCES _count)
  if(_count GREATER 1)
    set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 600)
endfunction()

set(_grouped "")
list(LENGTH _ftk_test_groups _n)
math(EXPR _last "${_n} - 1")
foreach(i RANGE 0 ${_last} 2)
  math(EXPR j "${i} + 1")
  list(GET _ftk_test_groups ${i} _name)
  list(GET _ftk_test_groups ${j} _members)
  string(REPLACE "," ";" _members "${_members}")
  set(_srcs "")
  foreach(m IN LISTS _members)
    list(APPEND _srcs "${CMAKE_CURRENT_SOURCE_DIR}/${m}.cpp")
  endforeach()
  list(APPEND _grouped ${_srcs})
  ftk_add_test_executable(${_name} SOURCES ${_srcs})
endforeach()

function(ftk_add_test_dir dir)
  file(GLOB _srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}*_test.cpp")
  foreach(src IN LISTS _srcs)
    if(src IN_LIST _grouped)
      continue()
    endif()
    # The URDF writer needs no urdfdom, but its test reads what it wrote back with urdfdom.
    if(src MATCHES "urdf_writer_test" AND NOT FTK_HAVE_URDF)
      continue()
    endif()
    get_filename_component(name "${src}" NAME_WE)
    ftk_add_test_executable(${name} SOURCES "${src}" LIBS ${ARGN})
  endforeach()
endfunction()

ftk_add_test_dir("")
ftk_add_test_dir("support/")
ftk_add_test_dir("kinematics/")
ftk_add_test_dir("measure/")
ftk_add_test_dir("design/")
ftk_add_test_dir("region/")
if(FTK_HAVE_URDF)
  ftk_add_test_dir("io/" ftk::urdf)
  ftk_add_test_dir("urdf/" ftk::urdf)
else()
  ftk_add_test_dir("io/")
endif()
if(FTK_HAVE_NLOPT)
  ftk_add_test_dir("design/nlopt/" ftk::nlopt)
endif()
# The tools' output writers (apps/output_format.hpp, which needs no CLI11), without a tool
# around them, so that the unit-test builds (ci-asan: no tools) run them too.
ftk_add_test_dir("apps/")
target_include_directories(output_format_test PRIVATE "${PROJECT_SOURCE_DIR}/apps")
endif()

# The format check: every tracked C++ file as the repository's .clang-format says. Only where
# clang-format is installed (CI: Debian's clang-format package).
find_program(FTK_CLANG_FORMAT NAMES clang-format)
if(FTK_CLANG_FORMAT)
  find_package(Git QUIET)
  add_test(NAME format
    COMMAND "${CMAKE_COMMAND}" "-DCLANG_FORMAT=${FTK_CLANG_FORMAT}"
      "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}" "-DGIT=${GIT_EXECUTABLE}"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/support/check_format.cmake")
endif()

# Packaging (install fixture, the three consumer projects) and the command-line tools.
option(FTK_BUILD_PACKAGING_TESTS "With FTK_BUILD_TESTS: the install and consumer-project tests" ON)
if(FTK_BUILD_PACKAGING_TESTS)
  include(cmake/consumers.cmake)
endif()
if(TARGET ftk_analyze)
  include(apps/cli_tests.cmake)
endif()
