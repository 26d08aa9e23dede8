cmake_minimum_required(VERSION 3.25)
project(afmpc_consumer LANGUAGES CXX)
# A downstream project: uses the installed afmpc package, nothing from the source tree.
# AFMPC_CONSUMER_CORE_ONLY=ON asks for the core component alone (a flight controller's build):
# the package then looks for Eigen only, and the program links afmpc::core.
option(AFMPC_CONSUMER_CORE_ONLY "Use only the afmpc core component (Eigen only)" OFF)
if(AFMPC_CONSUMER_CORE_ONLY)
  find_package(afmpc 0.1 CONFIG REQUIRED COMPONENTS core)
  add_executable(afmpc_consumer_core core_main.cpp)
  target_link_libraries(afmpc_consumer_core PRIVATE afmpc::core)
else()
  find_package(afmpc 0.1 CONFIG REQUIRED)
  add_executable(afmpc_consumer main.cpp)
  target_link_libraries(afmpc_consumer PRIVATE afmpc::afmpc)
endif()
