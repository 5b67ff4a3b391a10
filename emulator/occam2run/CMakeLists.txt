# Running occam 2 programs on the emulated T800 (docs/occam.md, "Running"): the layout pass and
# the interpreter, charging through the kernel SDK and the maths library of the kernels.
add_library(t800emu_occam2run STATIC runtime.cpp layout.cpp predefined_run.cpp intrinsics.cpp expression.cpp execution.cpp
                                     interpreter.cpp console.cpp console_run.cpp occam_program.cpp)
target_link_libraries(t800emu_occam2run PUBLIC t800emu_occam2 t800emu_kernels Boost::headers)
