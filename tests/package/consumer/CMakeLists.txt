# A project outside the tree that builds against an installed Vigil
# (README, "Building against an installed Vigil").
cmake_minimum_required(VERSION 3.25)
project(vigil_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(vigil 0.1 REQUIRED)
if(TARGET vigil::prebuilt)
  add_executable(vigil-consumer main.cpp)
  target_link_libraries(vigil-consumer PRIVATE vigil::prebuilt)
else()
  # Bare metal: no prebuilt kernels (the unit compiles its own), and no
  # image without start-up code and a linker script: compiled only.
  add_library(vigil-consumer OBJECT main.cpp)
endif()
target_compile_options(vigil-consumer PRIVATE -Wall -Wextra -Werror)
target_link_libraries(vigil-consumer PRIVATE vigil::planner vigil::firmware vigil::hal_fake
                                             vigil::freestanding)
