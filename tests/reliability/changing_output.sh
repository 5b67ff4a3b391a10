#!/bin/sh
# A stand-in for t800emu whose report differs from run to run (its process id), to show that
# same_output_twice.sh catches a difference.
echo "report of process $$"
