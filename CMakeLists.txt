cmake_minimum_required(VERSION 3.25)
project(ubot VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# The step's SIMD lanes follow the instruction set (docs/performance.md):
# -march=native gives AVX-512 or AVX2 where the machine has them. Turn it off
# for a binary that must run on other CPUs.
option(UBOT_NATIVE "Compile for this machine's CPU (-march=native)" ON)
set(UBOT_LANES 0 CACHE STRING "Robots per SIMD block (0: one native register, at least 4)")
option(UBOT_LONG_TESTS "Register the long-running tests with ctest" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)

# Sanitized builds (tools/test.sh --sanitize, docs/reliability.md): e.g.
# "address,undefined" or "thread". Undefined behaviour stops the program.
set(UBOT_SANITIZE "" CACHE STRING "Sanitizers to build with (-fsanitize=...), empty for none")
if(UBOT_SANITIZE)
  add_compile_options(-fsanitize=${UBOT_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=${UBOT_SANITIZE})
endif()
# The fuzz harnesses of tests/fuzz linked with libFuzzer (clang only); every
# library is built with coverage, address and undefined-behaviour checks.
option(UBOT_FUZZ "Build tests/fuzz with libFuzzer (needs clang)" OFF)
if(UBOT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "UBOT_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -g)
  add_link_options(-fsanitize=address,undefined)
endif()
if(UBOT_NATIVE)
  add_compile_options(-march=native)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    # GCC 12's own avx512*intrin.h trip -W(maybe-)uninitialized once inlined
    # (its _mm512_undefined_* idiom); nothing in our code.
    add_compile_options(-Wno-uninitialized -Wno-maybe-uninitialized)
  endif()
endif()
if(NOT UBOT_LANES EQUAL 0)
  add_compile_definitions(UBOT_LANES=${UBOT_LANES})
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(fcl 0.7 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CCD REQUIRED IMPORTED_TARGET ccd)
# Controller expressions (ubot/controller_expression.hpp).
pkg_check_modules(MUPARSER REQUIRED IMPORTED_TARGET muparser)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)

# Optional: Bullet in double precision, the reference engine of the cross-check
# (docs/validation.md). Debian's libbullet-dev ships it as bullet-float64.
pkg_check_modules(BULLET QUIET IMPORTED_TARGET bullet-float64>=3)
if(BULLET_FOUND)
  set(UBOT_HAVE_BULLET ON)
  message(STATUS "Bullet ${BULLET_VERSION} (double precision) found: building the cross-check (ubot crosscheck)")
else()
  set(UBOT_HAVE_BULLET OFF)
  message(STATUS "Bullet NOT found (pkg-config bullet-float64; Debian: libbullet-dev): "
                 "the Bullet cross-check (ubot crosscheck, tests/peers) is not built")
endif()

# Optional: MuJoCo, a peer of `ubot bench --peers` and the loader of the MJCF
# export test (docs/performance.md). Debian: libmujoco-dev.
find_package(mujoco QUIET)
if(mujoco_FOUND)
  set(UBOT_HAVE_MUJOCO ON)
  message(STATUS "MuJoCo ${mujoco_VERSION} found: building the MuJoCo peer (ubot bench --peers) and test_export_mujoco")
  # Debian's package names /usr/include/libqhull_r/ without shipping it.
  get_target_property(mujoco_include mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
  list(FILTER mujoco_include EXCLUDE REGEX "libqhull_r")
  set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${mujoco_include}")
else()
  set(UBOT_HAVE_MUJOCO OFF)
  message(STATUS "MuJoCo NOT found (Debian: libmujoco-dev): the MuJoCo peer (ubot bench --peers) "
                 "and test_export_mujoco are not built")
endif()

# Optional: the Python module `ubot` (python/, docs/python.md), from Debian's
# pybind11-dev and python3-numpy. Debian's interpreter comes first, since its
# packages are the ones installed; -DPython3_EXECUTABLE=... chooses another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy QUIET)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(UBOT_SANITIZE OR UBOT_FUZZ)
  # A sanitized shared object cannot be loaded by an unsanitized interpreter.
  set(UBOT_HAVE_PYTHON OFF)
  message(STATUS "Sanitized or fuzzing build: the Python module is not built")
elseif(Python3_FOUND AND pybind11_FOUND)
  set(UBOT_HAVE_PYTHON ON)
  message(STATUS "Python ${Python3_VERSION}, NumPy ${Python3_NumPy_VERSION} and pybind11 ${pybind11_VERSION} found: "
                 "building the Python module (build/python)")
else()
  set(UBOT_HAVE_PYTHON OFF)
  message(STATUS "Python 3 with NumPy or pybind11 NOT found (Debian: python3-numpy, pybind11-dev): "
                 "the Python module is not built")
endif()

# Where the binaries look for the module description and the catalogue by
# default; the UBOT_DATA_DIR environment variable overrides it at run time.
set(UBOT_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/ubot/data")

add_subdirectory(engine)
add_subdirectory(ubot)
add_subdirectory(search)
add_subdirectory(tools)
add_subdirectory(bench)

enable_testing()
add_subdirectory(tests)
if(UBOT_HAVE_PYTHON)
  add_subdirectory(python)
endif()
