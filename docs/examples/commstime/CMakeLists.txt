# COMMSTIME (Welch) as a user's own program, built outside the t800emu tree against the
# installed package:
#   cmake --install build/release --prefix /tmp/t800emu
#   cmake -S docs/examples/commstime -B /tmp/commstime -DCMAKE_PREFIX_PATH=/tmp/t800emu
#   cmake --build /tmp/commstime && /tmp/commstime/commstime commstime.top
cmake_minimum_required(VERSION 3.25)
project(commstime LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(t800emu CONFIG REQUIRED)

add_executable(commstime main.cpp commstime.cpp)
target_link_libraries(commstime PRIVATE t800emu::emulator)
