# Consumes ftk as a subproject: add_subdirectory(<ftk source dir>). Built as C++20 to check that
# ftk compiles under it too.
cmake_minimum_required(VERSION 3.25)
project(ftk_consumer_add_subdirectory LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

add_subdirectory("${FTK_SOURCE_DIR}" ftk)
# As a subproject ftk builds, tests and installs nothing of its own.
foreach(t ftk_analyze dh_csv_test)
  if(TARGET ${t})
    message(FATAL_ERROR "ftk as a subproject defines target ${t}")
  endif()
endforeach()

add_executable(consumer ../consumer.cpp)
target_link_libraries(consumer PRIVATE ftk::ftk)
