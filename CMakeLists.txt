# hpn: a compiler and planner for hierarchical task and motion planning.
# One CMake library per folder; dependencies point one way:
#   ir <- frontend <- planner <- stdlib <- cli   (geometry beside, used by stdlib)
cmake_minimum_required(VERSION 3.20)
project(hpn VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(HPN_WERROR "Treat warnings as errors" OFF)
option(HPN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HPN_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(HPN_BENCH "Build the benchmarks" ON)
option(HPN_PYTHON "Build the Python module when pybind11 and Python's headers are found" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

add_compile_options(-Wall -Wextra -Wshadow)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12 reports false positives on std::string concatenation at -O2+ (GCC bug 105329).
  add_compile_options(-Wno-restrict -Wno-stringop-overflow -Wno-array-bounds)
endif()
if(HPN_WERROR)
  add_compile_options(-Werror)
endif()
if(HPN_SANITIZE)
  # GCC's flow analysis misreports uninitialised values under ASan (seen in CGAL and libstdc++).
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
                      -Wno-maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fcl 0.7 REQUIRED)
find_package(ompl 1.5 REQUIRED)
find_package(CGAL 5.5 REQUIRED)
find_package(Boost REQUIRED COMPONENTS filesystem)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)

# The Python module (python/, docs/extending.md): Debian's interpreter, whose
# packages (python3-shapely) the examples use. Every library is then built
# position-independent, to link into the module. Under the sanitizers (GCC)
# the module loads into Debian's uninstrumented interpreter with the
# sanitizers' runtimes preloaded (HPN_PYTHON_PRELOAD, used by the tests).
set(HPN_HAVE_PYTHON OFF)
set(HPN_PYTHON_PRELOAD "")
if(HPN_PYTHON AND HPN_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE _asan
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libubsan.so OUTPUT_VARIABLE _ubsan
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(EXISTS "${_asan}" AND EXISTS "${_ubsan}")
    set(HPN_PYTHON_PRELOAD "${_asan} ${_ubsan}")
  endif()
endif()
if(HPN_PYTHON AND (NOT HPN_SANITIZE OR HPN_PYTHON_PRELOAD))
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(Python 3.9 COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG QUIET)
  if(Python_FOUND AND pybind11_FOUND)
    set(HPN_HAVE_PYTHON ON)
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  else()
    message(STATUS "pybind11-dev or python3-dev not found: the Python module is not built")
  endif()
endif()

# OMPL ships variables, not a target: wrap them.
add_library(hpn_ompl INTERFACE IMPORTED)
target_include_directories(hpn_ompl INTERFACE ${OMPL_INCLUDE_DIRS})
target_link_libraries(hpn_ompl INTERFACE ${OMPL_LIBRARIES} Boost::filesystem)

# The stdlib preludes are found in the source tree when run from a build folder.
set(HPN_SOURCE_STDLIB "${CMAKE_CURRENT_SOURCE_DIR}/stdlib/prelude")

include_directories(${CMAKE_CURRENT_SOURCE_DIR})

include(CTest)
include(GoogleTest)

add_subdirectory(ir)
add_subdirectory(frontend)
add_subdirectory(planner)
add_subdirectory(geometry)
add_subdirectory(stdlib)
add_subdirectory(driver)
add_subdirectory(lsp)
add_subdirectory(learn)
add_subdirectory(cli)
add_subdirectory(examples/plugin)
if(HPN_HAVE_PYTHON)
  add_subdirectory(python)
endif()

if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(HPN_BENCH)
  add_subdirectory(bench)
endif()

install(TARGETS hpn RUNTIME DESTINATION bin)
install(DIRECTORY stdlib/prelude/ DESTINATION share/hpn/stdlib)
