cmake_minimum_required(VERSION 3.25)
project(afmpc_consumer LANGUAGES CXX)
# A downstream project: uses the installed afmpc package, nothing from the source tree.
find_package(afmpc 0.1 CONFIG REQUIRED)
add_executable(afmpc_consumer main.cpp)
target_link_libraries(afmpc_consumer PRIVATE afmpc::afmpc)
