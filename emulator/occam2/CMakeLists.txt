# The occam 2 front end (docs/occam.md): lexer, parser, AST and checker. It knows no other
# layer: the costing and running passes build on its AST.
add_library(t800emu_occam2 STATIC source.cpp diagnostics.cpp lexer.cpp parser.cpp types.cpp predefined.cpp checker.cpp
                                  front_end.cpp)
target_link_libraries(t800emu_occam2 PUBLIC t800emu_options fmt::fmt)
