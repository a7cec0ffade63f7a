# Consumes an installed ftk: find_package(ftk CONFIG) with CMAKE_PREFIX_PATH at the install.
cmake_minimum_required(VERSION 3.25)
project(ftk_consumer_find_package LANGUAGES CXX)

# FTK_COMPONENTS: components to require (e.g. "urdf;nlopt"; "nosuch" must fail). It arrives
# through ctest --build-options with its semicolons escaped.
string(REPLACE "\\;" ";" FTK_COMPONENTS "${FTK_COMPONENTS}")
find_package(ftk 0.1 CONFIG REQUIRED COMPONENTS ${FTK_COMPONENTS})
message(STATUS "ftk ${ftk_VERSION} from ${ftk_DIR}; urdf: ${ftk_urdf_FOUND}, nlopt: ${ftk_nlopt_FOUND}")

add_executable(consumer ../consumer.cpp)
target_link_libraries(consumer PRIVATE ftk::ftk)
# This consumer is a C++20 program (ftk itself asks for C++17, the other consumers' default):
# the headers must compile in both.
target_compile_features(consumer PRIVATE cxx_std_20)
if(ftk_urdf_FOUND)
  target_compile_definitions(consumer PRIVATE FTK_CONSUMER_URDF)
endif()
foreach(comp IN LISTS FTK_COMPONENTS)
  # Linking checks that the component's target and its dependencies resolve.
  target_link_libraries(consumer PRIVATE ftk::${comp})
endforeach()
