# Writes the bad-program corpus (tests/occam2/bad/*.occ) and its CMake cases
# (tests/occam2/bad_cases.cmake). Each entry: name, source, line, column, message (an extended
# regular expression), worked out by hand from the source. Run once by the author; the files
# it writes are committed: python3 tests/occam2/make_bad.py
import os, re
here = os.path.dirname(os.path.abspath(__file__))
P = "PROC main (CHAN OF BYTE keyboard, screen, error)\n"
cases = [
 # ---- lexical
 ("tab_indent", P + "\tSKIP\n:\n", 2, 1, "tab in indentation, expected spaces"),
 ("bad_char", P + "  INT x:\n  x := 1 $ 2\n:\n", 3, 10, "unexpected character '.'"),
 ("unclosed_string", P + "  VAL s IS \"abc:\n  SKIP\n:\n", 2, 12, "string not closed on its line, expected '\"'"),
 ("bad_escape", P + "  screen ! '*q'\n:\n", 2, 13, "unknown escape '.q', expected one of .*"),
 ("long_char", P + "  screen ! 'ab'\n:\n", 2, 12, "a character literal holds one character, expected such as 'a' or '.n'"),
 ("huge_integer", P + "  INT64 x:\n  x := 99999999999999999999\n:\n", 3, 8, "integer literal 99999999999999999999 does not fit in 64 bits"),
 ("hex_without_digits", P + "  INT x:\n  x := #\n:\n", 3, 8, "'#' without hexadecimal digits, expected a literal such as #FF"),
 ("non_ascii", P + "  INT x\xc3\xa9:\n  SKIP\n:\n", 2, 8, "non-ASCII character outside a comment"),
 # ---- syntax
 ("no_precedence", P + "  INT x:\n  x := 1 + 2 * 3\n:\n", 3, 14, "operator '.' after '.': occam has no operator precedence, expected parentheses around each operation"),
 ("missing_colon", "PROC p ()\n  SKIP\n", 1, 1, "PROC is not closed, expected ':' on a line at column 1"),
 ("seq_no_body", P + "  SEQ\n:\n", 2, 3, "SEQ has no process under it, expected a process indented to column 5"),
 ("bad_indent", P + "  SEQ\n     SKIP\n:\n", 3, 6, "line indented to column 6, expected column 5"),
 ("odd_indent_under_skip", P + "  SEQ\n    SKIP\n      SKIP\n:\n", 4, 7, "line indented to column 7, expected column 5"),
 ("missing_assign", P + "  INT x:\n  x 1\n:\n", 3, 5, "unexpected '1', expected ':=', '!', '.' or '.' after the name"),
 ("decl_without_process", P + "  SEQ\n    INT x:\n:\n", 3, 5, "declaration is not followed by a process, expected a process at column 5"),
 ("top_level_process", "SKIP\n", 1, 1, "'SKIP' at the top level, expected a declaration such as PROC, FUNCTION, PROTOCOL or VAL"),
 ("unclosed_paren", P + "  INT x:\n  x := (1 + 2\n:\n", 3, 8, "'\\(' is not closed, expected '\\)' before the line at column 1"),
 ("keyword_as_name", P + "  INT SEQ:\n  SKIP\n:\n", 2, 7, "'SEQ' is a reserved word, expected a name to declare"),
 ("open_array_declared", P + "  []INT a:\n  SKIP\n:\n", 2, 3, "an open array type '..' in a declaration, expected a size such as .10."),
 ("function_without_result", "INT FUNCTION f (VAL INT x)\n  VALOF\n    SKIP\n:\n", 2, 3, "VALOF has no RESULT, expected RESULT at column 5 after its process"),
 ("monadic_then_operator", P + "  INT x:\n  x := - x + 1\n:\n", 3, 12, "operator '.' after a monadic operator's operand: occam has no precedence, expected parentheses such as .*"),
 ("continuation_less_indented", P + "  INT x:\n  x := 1 +\n 2\n:\n", 4, 2, "continuation line is indented less than the line it continues, expected column 3 or more"),
 ("truncated_file", P + "  INT x:\n  x := 1 +", 3, 10, "the file ends after '.', expected the rest of the line"),
 ("second_else", P + "  INT x:\n  CASE x\n    ELSE\n      SKIP\n    ELSE\n      SKIP\n:\n", 6, 5, "a second ELSE in a CASE, expected one at most"),
 # ---- files
 ("include_missing", "#INCLUDE \"no_such_file.inc\"\n" + P + "  SKIP\n:\n", 1, 1, "#INCLUDE file .*no_such_file\\.inc: cannot open file: No such file or directory"),
 ("include_cycle", "#INCLUDE \"include_cycle.occ\"\n" + P + "  SKIP\n:\n", 1, 1, "#INCLUDE \"include_cycle\\.occ\" includes itself \\(an include cycle\\)"),
 ("unsupported_directive", "#USE \"course.lib\"\n" + P + "  SKIP\n:\n", 1, 1, "directive #USE is not supported, expected #INCLUDE"),
 # ---- undeclared
 ("undeclared_variable", P + "  x := 1\n:\n", 2, 3, "x is not declared, expected a variable, channel or constant declared before its use"),
 ("undeclared_proc", P + "  write.string (\"hi\", screen)\n:\n", 2, 3, "write\\.string is not declared, expected a PROC"),
 ("undeclared_protocol", P + "  CHAN OF PACKET c:\n  SKIP\n:\n", 2, 11, "PACKET is not declared, expected a PROTOCOL"),
 ("out_of_scope", P + "  SEQ\n    SEQ\n      INT x:\n      x := 1\n    x := 2\n:\n", 6, 5, "x is not declared, expected a variable, channel or constant declared before its use"),
 ("recursive_proc", "PROC p (VAL INT n)\n  IF\n    n > 0\n      p (n - 1)\n    TRUE\n      SKIP\n:\n", 4, 7, "p is not declared, expected a PROC"),
 ("undeclared_function", P + "  REAL32 x:\n  x := SINE (1.0(REAL32))\n:\n", 3, 8, "SINE is not declared, expected a FUNCTION"),
 # ---- type
 ("int_plus_real", P + "  INT i:\n  REAL32 r:\n  i := i + r\n:\n", 4, 10, "the operands of '\\+' are INT and REAL32, expected the same type \\(occam has no implicit conversions\\)"),
 ("assign_real_to_int", P + "  INT i:\n  REAL32 r:\n  i := r\n:\n", 4, 8, "the value assigned is REAL32, expected INT \\(occam has no implicit conversions\\)"),
 ("untyped_real", P + "  REAL32 r:\n  SEQ\n    r := 1.5(REAL32)\n    screen ! BYTE ROUND 2.5\n:\n", 5, 25, "real literal 2\\.5 has no type here, expected a typed literal such as 2\\.5\\(REAL32\\)"),
 ("byte_out_of_range", P + "  BYTE b:\n  b := 256\n:\n", 3, 8, "256 is out of range for BYTE, expected 0 \\.\\. 255"),
 ("conversion_needs_round", P + "  INT i:\n  REAL32 r:\n  SEQ\n    r := 2.0(REAL32)\n    i := INT r\n:\n", 6, 10, "conversion from REAL32 to INT may be inexact, expected ROUND or TRUNC \\(INT ROUND x\\)"),
 ("while_not_bool", P + "  INT i:\n  WHILE i\n    SKIP\n:\n", 3, 9, "the WHILE condition is INT, expected BOOL \\(occam has no implicit conversions\\)"),
 ("wrong_argument_count", "PROC p (VAL INT a, b)\n  SKIP\n:\n" + P + "  p (1)\n:\n", 5, 3, "p takes 2 argument\\(s\\), got 1, expected 2"),
 ("wrong_argument_type", "PROC p (VAL INT a)\n  SKIP\n:\n" + P + "  p (TRUE)\n:\n", 5, 6, "argument 1 of p is BOOL, expected INT \\(occam has no implicit conversions\\)"),
 ("protocol_wrong_type", P + "  CHAN OF INT c:\n  BYTE b:\n  c ! b\n:\n", 4, 7, "item 1 of protocol INT is BYTE, expected INT \\(occam has no implicit conversions\\)"),
 ("protocol_too_many_items", "PROTOCOL PAIR IS INT; REAL32:\n" + P + "  CHAN OF PAIR c:\n  c ! 1; 2.0(REAL32); 3\n:\n", 4, 7, "3 item\\(s\\) output to a channel of protocol PAIR, expected 2"),
 ("not_a_tag", "PROTOCOL CMD\n  CASE\n    go; INT\n    halt\n:\n" + P + "  CHAN OF CMD c:\n  c ! stop\n:\n", 8, 7, "the first item output to a channel of protocol CMD is not one of its tags, expected a tag such as go"),
 ("plain_input_of_tagged", "PROTOCOL CMD\n  CASE\n    go; INT\n    halt\n:\n" + P + "  CHAN OF CMD c:\n  INT x:\n  c ? x\n:\n", 9, 3, "a plain input from a channel of tagged protocol CMD, expected 'c \\? CASE'"),
 ("subscript_out_of_range", P + "  [4]INT a:\n  a[4] := 0\n:\n", 3, 5, "subscript 4 is out of range for \\[4\\]INT, expected 0 \\.\\. 3"),
 ("array_size_not_constant", P + "  INT n:\n  [n]INT a:\n  SKIP\n:\n", 3, 4, "the array size is not a constant, expected a constant expression"),
 ("duplicate_case_label", P + "  INT x:\n  CASE x\n    1\n      SKIP\n    1\n      SKIP\n:\n", 6, 5, "CASE label 1 appears twice \\(also at line 4\\), expected distinct labels"),
 ("multiple_results_in_expression", P + "  INT x:\n  x := LONGSUM (1, 2, 0)\n:\n", 3, 8, "LONGSUM gives 2 results, expected a single value here .*"),
 ("output_on_non_channel", P + "  INT x:\n  x ! 1\n:\n", 3, 3, "'!' on INT, expected a channel"),
 ("constant_overflow", "VAL INT big IS 2147483647 + 1:\n" + P + "  SKIP\n:\n", 1, 27, "constant overflow in '\\+'|constant 2147483648 overflows INT, expected -2147483648 \\.\\. 2147483647"),
 ("and_on_int", P + "  BOOL b:\n  b := 1 AND 2\n:\n", 3, 10, "the operands of 'AND' are .*|'AND' on INT, expected BOOL"),
 ("timer_read_into_real", P + "  TIMER t:\n  REAL32 r:\n  t ? r\n:\n", 4, 7, "the time read from a timer is REAL32, expected INT \\(occam has no implicit conversions\\)"),
 # ---- usage
 ("par_assign_twice", P + "  INT x:\n  PAR\n    x := 1\n    x := 2\n:\n", 5, 5, "x is assigned in two branches of a PAR \\(also at line 4\\), expected each variable assigned by one parallel process"),
 ("par_assign_and_read", P + "  INT x, y:\n  PAR\n    x := 1\n    y := x\n:\n", 5, 10, "x is assigned in one branch of a PAR and used in another \\(line 4\\), .*"),
 ("par_two_readers", P + "  CHAN OF INT c:\n  INT a, b:\n  PAR\n    c ? a\n    c ? b\n:\n", 6, 5, "channel c is used for input by two parallel processes \\(also at line 5\\), expected one reader"),
 ("par_two_writers_via_proc", "PROC send (CHAN OF INT out)\n  out ! 1\n:\n" + P + "  CHAN OF INT c:\n  PAR\n    send (c)\n    send (c)\n:\n", 8, 11, "channel c is used for output by two parallel processes \\(also at line 7\\), expected one writer"),
 ("par_same_element", P + "  [3]INT a:\n  PAR\n    a[1] := 1\n    a[1] := 2\n:\n", 5, 5, "a\\[1\\] is assigned in two branches of a PAR \\(also at line 4\\), .*"),
 ("replicated_par_shared", P + "  INT x:\n  PAR i = 0 FOR 4\n    x := i\n:\n", 4, 5, "x is assigned by every replica of the replicated PAR, expected an element subscripted by i"),
 ("assign_to_val", P + "  VAL INT n IS 3:\n  n := 4\n:\n", 3, 3, "n is a VAL \\(read only\\), expected a variable that may be assigned"),
 ("assign_to_val_formal", "PROC p (VAL INT n)\n  n := 1\n:\n", 2, 3, "n is a VAL \\(read only\\), expected a variable that may be assigned"),
 ("assign_to_replicator", P + "  SEQ i = 0 FOR 3\n    i := 0\n:\n", 3, 5, "i is a replicator index \\(a constant\\), expected a variable that may be assigned"),
 ("reference_argument_expression", "PROC inc (INT x)\n  x := x + 1\n:\n" + P + "  inc (3)\n:\n", 5, 8, "argument 1 of inc is an expression, expected a variable or channel \\(the parameter is not VAL\\)"),
 ("replicated_par_not_constant", P + "  INT n:\n  SEQ\n    n := 3\n    PAR i = 0 FOR n\n      SKIP\n:\n", 5, 19, "a replicated PAR's count is not a constant, expected a constant count"),
 # ---- unsupported
 ("chan_of_any", P + "  CHAN OF ANY c:\n  SKIP\n:\n", 2, 11, "CHAN OF ANY is not supported, expected a protocol such as INT or a PROTOCOL name"),
 ("place", P + "  PLACE screen AT 1:\n  SKIP\n:\n", 2, 3, "PLACE is not supported, expected a declaration without placement"),
 ("valof_in_expression", P + "  INT x:\n  x := (VALOF)\n:\n", 3, 9, "a VALOF in an expression is not supported, expected a FUNCTION call"),
]
cases.append(("function_side_effect", "INT g:\nINT FUNCTION f (VAL INT a)\n  VALOF\n    g := a\n    RESULT a\n:\n", 4, 5,
              "a FUNCTION assigns to g, declared outside it, expected assignments to its own variables only"))
names = set()
lines = ["# Generated by tests/occam2/make_bad.py: one case per file of tests/occam2/bad."]
for name, src, line, col, msg in cases:
    assert name not in names, name
    names.add(name)
    with open(os.path.join(here, "bad", name + ".occ"), "wb") as f:
        f.write(src.encode("latin-1") if "\xc3" in src else src.encode())
    # A '[' in a CMake argument breaks list splitting: brackets are matched by '.'.
    msg = msg.replace("\\[", ".").replace("\\]", ".")
    assert "[" not in msg and ";" not in msg, name
    cmake_msg = msg.replace("\\", "\\\\").replace('"', '\\"')
    lines.append(f'occam_bad({name} {line} {col} "{cmake_msg}")')
with open(os.path.join(here, "bad_cases.cmake"), "w") as f:
    f.write("\n".join(lines) + "\n")
print(len(cases), "cases")
