# The Python package ftk: the nanobind extension ftk._ftk, built by scikit-build-core
# (`pip install ./python`). The library comes from the repository around this folder
# (add_subdirectory of ..), or, with FTK_PYTHON_FTK_DIR set, from an installed ftk that has the
# precompiled component (so that a CI that has just built and installed ftk does not compile
# the measure a second time):
#   pip install ./python --config-settings=cmake.define.FTK_PYTHON_FTK_DIR=/prefix/of/ftk
# Either way the extension links ftk::precompiled and compiles none of the measure's shapes.
cmake_minimum_required(VERSION 3.25)
project(ftk_python LANGUAGES CXX)

# C++17, the standard the library asks for (its headers compile in C++20 too).
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

option(FTK_PYTHON_WITH_URDF "Robot.from_urdf (needs urdfdom)" ON)
option(FTK_PYTHON_WITH_NLOPT
  "design(backend='nlopt:...') (needs NLopt; compiles the NLopt designer's shapes into the extension: minutes)"
  OFF)
set(FTK_PYTHON_FTK_DIR "" CACHE PATH
  "Prefix of an installed ftk with the precompiled component; empty: build ftk from ..")

find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(nanobind CONFIG REQUIRED)

if(FTK_PYTHON_FTK_DIR)
  find_package(ftk CONFIG REQUIRED COMPONENTS precompiled OPTIONAL_COMPONENTS urdf nlopt
    PATHS "${FTK_PYTHON_FTK_DIR}" NO_DEFAULT_PATH)
  message(STATUS "ftk_python: ftk ${ftk_VERSION} from ${ftk_DIR}")
else()
  # The library's tools, tests, benchmarks and install rules default to off in a subproject;
  # ftk::precompiled is built because the extension links it.
  set(FTK_WITH_URDF ${FTK_PYTHON_WITH_URDF})
  set(FTK_WITH_NLOPT ${FTK_PYTHON_WITH_NLOPT})
  add_subdirectory("${CMAKE_CURRENT_SOURCE_DIR}/.." "${CMAKE_CURRENT_BINARY_DIR}/ftk"
    EXCLUDE_FROM_ALL)
endif()
if(NOT TARGET ftk::precompiled)
  message(FATAL_ERROR "ftk_python: ftk::precompiled is missing (FTK_BUILD_PRECOMPILED=OFF?)")
endif()

nanobind_add_module(_ftk NB_STATIC src/ftk_python.cpp)
target_link_libraries(_ftk PRIVATE ftk::precompiled)
target_compile_options(_ftk PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
if(FTK_PYTHON_WITH_URDF AND TARGET ftk::urdf)
  target_link_libraries(_ftk PRIVATE ftk::urdf)
  target_compile_definitions(_ftk PRIVATE FTK_PYTHON_HAVE_URDF=1)
endif()
if(FTK_PYTHON_WITH_NLOPT)
  if(NOT TARGET ftk::nlopt)
    # An installed ftk built without its nlopt component: NLopt itself, picked by name as the
    # library does (cmake/ftkOptionalTargets.cmake: Debian ships nlopt and nlopt_cxx).
    set(CMAKE_FIND_PACKAGE_SORT_ORDER NAME)
    set(CMAKE_FIND_PACKAGE_SORT_DIRECTION ASC)
    find_package(NLopt QUIET)
    if(NOT TARGET NLopt::nlopt)
      message(FATAL_ERROR "ftk_python: FTK_PYTHON_WITH_NLOPT=ON but NLopt was not found")
    endif()
    add_library(ftk_python_nlopt INTERFACE)
    target_link_libraries(ftk_python_nlopt INTERFACE NLopt::nlopt)
    add_library(ftk::nlopt ALIAS ftk_python_nlopt)
  endif()
  target_link_libraries(_ftk PRIVATE ftk::nlopt)
  target_compile_definitions(_ftk PRIVATE FTK_PYTHON_HAVE_NLOPT=1)
endif()

install(TARGETS _ftk LIBRARY DESTINATION ftk)

# Type stubs of the extension, generated from the compiled module's signatures and docstrings.
nanobind_add_stub(_ftk_stub
  MODULE _ftk
  OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/_ftk.pyi"
  PYTHON_PATH "$<TARGET_FILE_DIR:_ftk>"
  DEPENDS _ftk)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/_ftk.pyi" DESTINATION ftk)
