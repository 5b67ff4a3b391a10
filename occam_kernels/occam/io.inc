-- io.inc: the byte-stream output and input routines the shipped programs share.
-- t800emu has no library PROCs (docs/occam.md): a program's keyboard, screen and error are
-- CHAN OF BYTE, and these routines, written in occam 2 here, stand in for the INMOS
-- library's write.string, write.int and write.hex. Include with  #INCLUDE "io.inc"

-- The bytes of s, in order.
PROC out.string (VAL []BYTE s, CHAN OF BYTE out)
  SEQ i = 0 FOR SIZE s
    out ! s[i]
:

-- A newline.
PROC out.nl (CHAN OF BYTE out)
  out ! '*n'
:

-- n in decimal, with '-' if negative. The digits are taken from the value made non-positive,
-- because every positive INT has a negative but MOSTNEG INT has no positive: with occam 2's
-- rules (/ truncates towards zero, x \ y has the sign of x) a rest <= 0 gives the digit
-- -(rest \ 10) in 0..9, so MOSTNEG INT prints as -2147483648 with no special case.
PROC out.int (VAL INT n, CHAN OF BYTE out)
  [10]BYTE digits:  -- least significant first; an INT has at most 10 decimal digits
  INT count, rest:
  SEQ
    IF
      n < 0
        SEQ
          out ! '-'
          rest := n
      TRUE
        rest := -n
    count := 0
    WHILE (rest < 0) OR (count = 0)
      SEQ
        digits[count] := BYTE ((INT '0') - (rest \ 10))
        rest := rest / 10
        count := count + 1
    SEQ i = 1 FOR count
      out ! digits[count - i]
:

-- n as '#' and 8 hexadecimal digits, upper case, most significant first (its bit pattern:
-- #FFFFFFFF for -1). >> is a logical shift, so the sign bit needs no special case.
PROC out.hex (VAL INT n, CHAN OF BYTE out)
  VAL []BYTE hex.digit IS "0123456789ABCDEF":
  SEQ
    out ! '#'
    SEQ i = 0 FOR 8
      out ! hex.digit[(n >> (28 - (4 * i))) /\ #F]
:

-- Reads one hexadecimal number written '#' then 1 to 8 hex digits (upper or lower case),
-- skipping spaces, tabs and newlines before it; the byte after the digits ends it and is
-- consumed (a space or newline in the sample files). The bits are assembled by shift and OR,
-- so #80000000 to #FFFFFFFF give the negative INTs with those bit patterns (a REAL32's sign
-- bit), without overflow. ok is FALSE if no number was read, and then n is the byte that
-- stopped it: 255 at the end of input (what t800emu run's keyboard gives after the end of
-- stdin), else the offending byte: not '#' where a number should start, not a digit after
-- '#', or a ninth digit.
PROC in.hex (INT n, BOOL ok, CHAN OF BYTE in)
  VAL BYTE end.of.input IS 255:
  BYTE b:
  INT digits:
  BOOL scanning:
  SEQ
    n, digits := 0, 0
    in ? b
    WHILE (b = ' ') OR ((b = '*n') OR ((b = '*c') OR (b = '*t')))
      in ? b
    IF
      b = '#'
        SEQ
          ok, scanning := TRUE, TRUE
          WHILE scanning
            SEQ
              in ? b
              IF
                (b >= '0') AND (b <= '9')
                  n, digits := (n << 4) \/ ((INT b) - (INT '0')), digits + 1
                (b >= 'A') AND (b <= 'F')
                  n, digits := (n << 4) \/ (((INT b) - (INT 'A')) + 10), digits + 1
                (b >= 'a') AND (b <= 'f')
                  n, digits := (n << 4) \/ (((INT b) - (INT 'a')) + 10), digits + 1
                TRUE
                  scanning := FALSE
              IF
                digits > 8
                  ok, scanning := FALSE, FALSE
                TRUE
                  SKIP
          IF
            digits = 0
              ok := FALSE
            TRUE
              SKIP
      b = end.of.input
        ok := FALSE
      TRUE
        ok := FALSE  -- not the start of a number
    IF
      NOT ok
        n := INT b
      TRUE
        SKIP
:
