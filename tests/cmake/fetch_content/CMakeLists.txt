# Consumes ftk through FetchContent from a local source dir (no download: SOURCE_DIR given, and
# FETCHCONTENT_FULLY_DISCONNECTED so that nothing is fetched).
cmake_minimum_required(VERSION 3.25)
project(ftk_consumer_fetch_content LANGUAGES CXX)

include(FetchContent)
set(FETCHCONTENT_FULLY_DISCONNECTED ON)
FetchContent_Declare(ftk SOURCE_DIR "${FTK_SOURCE_DIR}")
FetchContent_MakeAvailable(ftk)

add_executable(consumer ../consumer.cpp)
target_link_libraries(consumer PRIVATE ftk::ftk)
