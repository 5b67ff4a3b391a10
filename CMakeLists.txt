cmake_minimum_required(VERSION 3.25)
project(t800emu VERSION 0.1.0 LANGUAGES CXX)

# Build settings live on an INTERFACE target so every layer gets the same ones.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(T800EMU_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(T800EMU_FUZZ "Build the libFuzzer harnesses (needs clang)" OFF)
option(T800EMU_TESTS "Build the tests" ON)

add_library(t800emu_options INTERFACE)
# Warnings are ours, not a user's: only while building this tree. Headers are included from the
# tree's root ("emulator/sim/time.hpp"), installed under include/t800emu.
target_compile_options(t800emu_options INTERFACE $<BUILD_INTERFACE:-Wall -Wextra -Wpedantic>)
target_compile_features(t800emu_options INTERFACE cxx_std_20)
target_include_directories(t800emu_options INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                                     $<INSTALL_INTERFACE:include/t800emu>)
target_compile_definitions(t800emu_options INTERFACE T800EMU_VERSION="${PROJECT_VERSION}")
if(T800EMU_SANITIZE)
  target_compile_options(t800emu_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(t800emu_options INTERFACE -fsanitize=address,undefined)
endif()
if(T800EMU_FUZZ)
  # Coverage for libFuzzer in every library; the harnesses add -fsanitize=fuzzer (tests/fuzz).
  # clang 14 fails on coroutines with coverage and -fsanitize=function together ("Cannot
  # represent a difference across sections"), so that one UBSan check is left out.
  set(T800EMU_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize=function
                         -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_compile_options(t800emu_options INTERFACE ${T800EMU_FUZZ_FLAGS})
  target_link_options(t800emu_options INTERFACE -fsanitize=address,undefined)
endif()

find_package(fmt REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(nlohmann_json 3 REQUIRED)

add_subdirectory(emulator)
add_subdirectory(occam_kernels)
add_subdirectory(emulator/occam2run)  # above the kernels: it calls their maths library
add_subdirectory(tools)
include(cmake/package.cmake)  # cmake --install; find_package(t800emu CONFIG) (docs/kernels.md)

if(T800EMU_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(T800EMU_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
