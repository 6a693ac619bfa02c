# A project outside the campelo tree that uses an installed campelo: configured by
# tests/install_test.sh with CMAKE_PREFIX_PATH set to the install prefix.
cmake_minimum_required(VERSION 3.22)
project(campelo_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(campelo 0.1 CONFIG REQUIRED)
add_executable(consumer ${CMAKE_CURRENT_SOURCE_DIR}/../api_example.cpp)
target_link_libraries(consumer PRIVATE campelo::campelo)
add_executable(image_io_consumer ${CMAKE_CURRENT_SOURCE_DIR}/image_io_consumer.cpp)
target_link_libraries(image_io_consumer PRIVATE campelo::campelo)
