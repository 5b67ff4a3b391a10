#!/usr/bin/env python3
"""Checks that occam_kernels/occam/controller_2dof.occ is the occam the C++ transliteration
stands for (occam_kernels/controllers/controller_2dof.{hpp,cpp}, trig once, parameters VAL):

    python3 tools/check-controller-occam.py      (exit 0 and "ok", or 1 and what differs)

1. Each VAL REAL32 literal, rounded exactly (decimal to nearest REAL32, ties to even) and also
   through a double (as a front end using strtod would), is the REAL32 the C++ gets: static_cast<float> of the default in robot/robot_parameters.hpp, with
   m2, d2, j2 (e13)-(e15) and h22 (e7) computed in double from those defaults as the C++ does.
2. The REAL32 variables are declared in the order of the Variable enum (operations.hpp), which
   is Controller2Dof's member order.
3. The assignments between the timer reads are, level by level, the units of level_operations
   (operations.cpp, the `Once` tables) in order, each the expression Controller2Dof::evaluate
   writes with trig once, the same text once spelled as occam: q1_old is q1.old, cos_of(x) is
   COS (x), sin_of(x) is SIN (x), and the C++ unary minus -m2 * l1, (-m2) * l1 by C++
   precedence, is written (-m2) * l1.
The file's text is read, not compiled: the C++ and the occam are two spellings of one program.
"""
import re
import struct
import sys
from fractions import Fraction
from pathlib import Path

root = Path(__file__).resolve().parent.parent
occam_file = root / "occam_kernels/occam/controller_2dof.occ"
problems = []


def read(path):
    return (root / path).read_text()


def spliced(path):
    """The file with each #INCLUDE replaced by the included file's lines at its indentation,
    as the occam front end reads it (the state and levels are shared with the benchmark)."""
    out = []
    for line in path.read_text().splitlines():
        m = re.match(r'^(\s*)#INCLUDE "([^"]+)"', line)
        if m and m.group(2).startswith("controller_2dof_"):
            out += [m.group(1) + l if l.strip() else l for l in spliced(path.parent / m.group(2)).splitlines()]
        else:
            out.append(line)
    return "\n".join(out) + "\n"


# --- 1. the constants -------------------------------------------------------------------------
def defaults():
    text = read("occam_kernels/robot/robot_parameters.hpp")
    values = {}
    for line in text.splitlines():
        line = line.strip()
        if line.startswith("double ") and "(" not in line:
            for name, value in re.findall(r"(\w+)\s*=\s*([-0-9.eE+]+)", line):
                values[name] = float(value)
    period = re.search(r"double period_s\s*=\s*([-0-9.eE+]+);", read("occam_kernels/controllers/controller_2dof.hpp"))
    v = values
    m2 = v["M"] + v["mL2"]                                   # RobotParameters::m2
    d2 = (v["mL2"] * v["dL2"] + v["M"] * v["l2"]) / m2       # RobotParameters::d2
    a, b = v["l2"] - d2, d2 - v["dL2"]                       # RobotParameters::j2
    j2 = v["jL2"] + v["I"] + v["M"] * a * a + v["mL2"] * b * b
    return {
        "DT": float(period.group(1)), "m1": v["m1"], "l1": v["l1"], "d1": v["d1"], "j1": v["j1"],
        "m2": m2, "d2": d2, "j2": j2, "g": v["g"], "kp1": v["kp1"], "kp2": v["kp2"],
        "kv1": v["kv1"], "kv2": v["kv2"],
        "h22": m2 * d2 * d2 + j2,                            # Controller2Dof's h22, (e7)
        "two": 2.0,
    }


def real32_bits(x):
    return struct.unpack("<I", struct.pack("<f", x))[0]


def real32_of_bits(b):
    return struct.unpack("<f", struct.pack("<I", b))[0]


def nearest_real32(decimal):
    """The REAL32 nearest the exact decimal (ties to even), as bits: positive finite only."""
    exact = Fraction(decimal)
    guess = real32_bits(float(exact))  # within one unit of the answer
    candidates = [b for b in (guess - 1, guess, guess + 1) if 0 <= b < 0x7F800000]
    return min(candidates, key=lambda b: (abs(Fraction(real32_of_bits(b)) - exact), b & 1))


def check_constants(occam):
    vals = dict(re.findall(r"VAL REAL32 (\w+) IS ([0-9.E+-]+)\(REAL32\):", occam))
    want = defaults()
    if list(vals) != list(want):
        problems.append(f"VAL REAL32 names/order {list(vals)}, expected {list(want)}")
    for name, value in want.items():
        if name not in vals:
            continue
        got = nearest_real32(vals[name])
        expected = real32_bits(value)  # static_cast<float>(double): nearest, ties to even
        if got != expected:
            problems.append(f"VAL {name} IS {vals[name]} is REAL32 #{got:08X}, the C++ has #{expected:08X} ({value!r})")
        elif real32_bits(float(vals[name])) != expected:
            # a front end that reads the decimal as a double first must get it too
            problems.append(f"VAL {name} IS {vals[name]} rounds to another REAL32 through a double")


# --- 2. the variables -------------------------------------------------------------------------
def check_variables(occam):
    enum = re.search(r"enum class Variable[^{]*\{([^}]*)\}", read("occam_kernels/controllers/operations.hpp")).group(1)
    want = [n.replace("_old", ".old") for n in re.findall(r"\w+", enum)]
    got = []
    for names in re.findall(r"^\s*REAL32 ([\w., ]+):", occam, re.M):
        got += [n.strip() for n in names.split(",")]
    if got != want:
        problems.append(f"REAL32 variables {got}, expected {want}")


# --- 3. the levels ----------------------------------------------------------------------------
def cpp_units():
    """Operation name -> its assignments (trig once), spelled as occam, spaces removed."""
    units, current = {}, None
    for line in read("occam_kernels/controllers/controller_2dof.cpp").splitlines():
        if re.match(r"\s*}\s*$", line):  # the end of evaluate's switch
            current = None
            continue
        m = re.match(r"\s*case Operation::(\w+):\s*(.*)", line)
        if m:
            current = m.group(1)
            units[current] = []
            line = m.group(2)
        if current is None or "else" in line:
            continue
        m = re.match(r"\s*(?:if \(once\)\s*)?(\w+) = (.*);", line.replace("break;", "").strip())
        if m:
            units[current].append((m.group(1), m.group(2)))
    out = {}
    for op, assignments in units.items():
        spelled = []
        for lhs, rhs in assignments:
            rhs = rhs.replace("_old", ".old").replace("cos_of(", "COS (").replace("sin_of(", "SIN (")
            rhs = re.sub(r"\(-(\w+) \*", r"((-\1) *", rhs)
            spelled.append((lhs, re.sub(r"\s+", "", rhs)))
        out[op] = spelled
    return out


def cpp_levels():
    text = read("occam_kernels/controllers/operations.cpp")
    levels = []
    for table in ("kLevel1Once", "kLevel2Once", "kLevel3", "kLevel4"):
        body = re.search(table + r"\[\] = \{(.*?)\n\};", text, re.S).group(1)
        levels.append(re.findall(r"unit\(O::(\w+),", body))
    return levels


def occam_levels(occam):
    """The assignments between clock ? t0 and clock ? t4, split at the timer reads."""
    levels, current = [], None
    for line in occam.splitlines():
        line = line.split("--")[0].rstrip()
        m = re.match(r"\s*clock \? t(\d)$", line)
        if m:
            if current is not None:
                levels.append(current)
            current = [] if m.group(1) != "4" else None
            continue
        m = re.match(r"\s*([\w.]+) := (.*)$", line)
        if current is not None and m:
            current.append((m.group(1), re.sub(r"\s+", "", m.group(2))))
    return levels


def check_levels(occam):
    units = cpp_units()
    want = [[a for op in level for a in units[op]] for level in cpp_levels()]
    got = occam_levels(occam)
    if len(got) != 4:
        problems.append(f"{len(got)} timed levels, expected 4 (clock ? t0 .. clock ? t4)")
    for n, (g, w) in enumerate(zip(got, want), start=1):
        if g != w:
            for i in range(max(len(g), len(w))):
                gi = g[i] if i < len(g) else None
                wi = w[i] if i < len(w) else None
                if gi != wi:
                    problems.append(f"level {n}, assignment {i + 1}: occam {gi}, C++ {wi}")
                    break


def main():
    occam = spliced(occam_file)
    check_constants(occam)
    check_variables(occam)
    check_levels(occam)
    for p in problems:
        print(f"{occam_file.relative_to(root)}: {p}")
    if problems:
        return 1
    print("ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
