-- shared by sort_pump.occ
VAL INT cells IS 10:
PROTOCOL SORT
  CASE
    value; INT
    flush
:
