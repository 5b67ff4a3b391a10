add_library(t800emu_occam STATIC process.cpp channel.cpp timer.cpp alt.cpp par.cpp environment.cpp)
target_link_libraries(t800emu_occam PUBLIC t800emu_sim Boost::headers)
