# A project of a catchopt user: links the installed library through
# find_package(catchopt) and nothing else (python/tests/install_test.sh).
cmake_minimum_required(VERSION 3.25)
project(catchopt_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(catchopt 0.1 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE catchopt::catchopt)
