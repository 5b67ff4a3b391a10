# The host link: its wire protocol (frame.*) and its TCP connection (connection.*, Boost.Asio).
# No dependency on the emulator's other layers, so a plant or a fuzzer links it alone.
find_package(Threads REQUIRED)
add_library(t800emu_host STATIC frame.cpp connection.cpp pacing.cpp remote_plant.cpp plant_client.cpp)
target_link_libraries(t800emu_host PUBLIC t800emu_options fmt::fmt PRIVATE Boost::headers Threads::Threads)
