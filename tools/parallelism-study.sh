#!/usr/bin/env sh
# Where parallelism pays (docs/results.md): the tables of that section, regenerated from the
# release build. Each table says the command behind it; the PUMA 560 variants at other speed
# grades are the shipped topologies with the NODE (or CONNECT) SPEED changed.
#   tools/parallelism-study.sh [build/release/tools/t800emu]
set -eu
cd "$(dirname "$0")/.."
bin=${1:-build/release/tools/t800emu}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

echo "### Kernel cost at one state (t800emu eval)"
echo
echo "q at the robot's home pose, every qdot 0.5 rad/s, every qddot 1 rad/s^2; one T800-20, on-chip RAM."
echo
echo "| robot | kernel | REAL32 cycles | REAL32 us | REAL64 cycles | REAL64 us |"
echo "|---|---|---|---|---|---|"
row() {  # robot kernel q
  n=$(printf '%s' "$3" | awk -F, '{print NF}')
  v=$(awk -v n="$n" -v x="$4" 'BEGIN { s = x; for (i = 1; i < n; i++) s = s "," x; print s }')
  a=$(awk -v n="$n" 'BEGIN { s = "1"; for (i = 1; i < n; i++) s = s ",1"; print s }')
  r32=$("$bin" eval --robot "$1" --kernel "$2" --q "$3" --qd "$v" --qdd "$a" | tail -1)
  r64=$("$bin" eval --robot "$1" --kernel "$2" --q "$3" --qd "$v" --qdd "$a" --precision REAL64 | tail -1)
  echo "| $1 | $2 | $(echo "$r32" | awk '{print $1}') | $(echo "$r32" | awk '{print $3}') | $(echo "$r64" | awk '{print $1}') | $(echo "$r64" | awk '{print $3}') |"
}
row paper closed-form 0.3,0.6 0.5
row paper newton-euler 0.3,0.6 0.5
row twolink closed-form 0.3,0.6 0.5
row twolink newton-euler 0.3,0.6 0.5
row cicese closed-form 0.785398,1.047198 0.5
row cicese newton-euler 0.785398,1.047198 0.5
row slotine-li closed-form 0,0 0.5
row slotine-li newton-euler 0,0 0.5
row puma560 newton-euler 0,0.785398,3.141593,0,0.785398,0 0.5
echo

echo "### Precedence graphs (t800emu graph)"
echo
echo "| controller | robot | operations | levels | total work (cycles) | critical path (cycles) | average parallelism |"
echo "|---|---|---|---|---|---|---|"
graph_row() {  # label robot args...
  label=$1 robot=$2
  shift 2
  "$bin" graph "$@" > "$tmp/g"
  head=$(head -1 "$tmp/g")
  ops=$(echo "$head" | sed -n 's/.*(\([0-9]*\) operations, \([0-9]*\) levels.*/\1/p')
  levels=$(echo "$head" | sed -n 's/.*(\([0-9]*\) operations, \([0-9]*\) levels.*/\2/p')
  crit=$(sed -n 's/^critical path: \([0-9]*\) cycles.*/\1/p' "$tmp/g")
  work=$(sed -n 's/^total work: \([0-9]*\) cycles; average parallelism \([0-9.]*\)$/\1/p' "$tmp/g")
  par=$(sed -n 's/^total work: \([0-9]*\) cycles; average parallelism \([0-9.]*\)$/\2/p' "$tmp/g")
  echo "| $label | $robot | $ops | $levels | $work | $crit | $par |"
}
graph_row paper-2dof paper topologies/single.top
for r in paper twolink cicese slotine-li puma560; do
  graph_row computed-torque "$r" topologies/puma560-single.top --param robot=$r
done
for r in paper cicese; do
  graph_row "computed-torque, closed-form" "$r" topologies/puma560-single.top --param robot=$r --param kernel=closed-form
done
echo

echo "### Every controller on one T800-20 (t800emu run topologies/puma560-single.top --param controller=C --param robot=R --periods 2000; adaptive: the same file without its PARAM robot line)"
echo
echo "| controller | robot | worst latency (us) | deadline 1000 us | tracking: worst abs(q - q_d) (rad) |"
echo "|---|---|---|---|---|"
grep -v '^PARAM robot' topologies/puma560-single.top | sed 's/computed-torque/adaptive/' > "$tmp/adaptive.top"
for c in paper-2dof computed-torque pd-gravity sliding-mode pid adaptive; do
  for r in paper slotine-li puma560; do
    case "$c/$r" in
      paper-2dof/slotine-li | paper-2dof/puma560 | adaptive/puma560) continue ;;
      */slotine-li) [ "$c" = adaptive ] || continue ;;
    esac
    if [ "$c" = paper-2dof ]; then
      "$bin" run topologies/single.top --periods 2000 > "$tmp/r"
    elif [ "$c" = adaptive ]; then
      "$bin" run "$tmp/adaptive.top" --param robot=$r --periods 2000 > "$tmp/r"
    else
      "$bin" run topologies/puma560-single.top --param controller=$c --param robot=$r --periods 2000 > "$tmp/r"
    fi
    lat=$(sed -n 's/.*latency sample->torque worst \([0-9.]*\) us.*/\1/p' "$tmp/r")
    met=$(sed -n 's/^deadline [0-9]* us: met \([0-9]*\)\/\([0-9]*\).*/\1 of \2 met/p' "$tmp/r")
    err=$(sed -n 's/^tracking: worst |q - q_d| = \([0-9.]*\) rad$/\1/p' "$tmp/r")
    echo "| $c | $r | $lat | $met | $err |"
  done
done
echo

puma="topologies/puma560-single.top topologies/puma560-pipeline6.top topologies/puma560-farm3.top topologies/puma560-farm7.top topologies/puma560-tree15.top"
variant() {  # sed-expression suffix: the PUMA topologies rewritten into $tmp
  for t in $puma; do sed "$1" "$t" > "$tmp/$(basename "$t" .top)$2.top"; done
}
table() {  # title files...
  echo "### $1"
  echo
  shift
  echo '```'
  "$bin" compare "$@" --periods 200 --max-time 10 --param plant.timing=ideal | sed "s|$tmp/||g"
  echo '```'
  echo
}
table "PUMA 560, T800-20, links at 20 Mbit/s (t800emu compare $puma --periods 200 --max-time 10 --param plant.timing=ideal: the torques act at their sample's instant, so the farms' late torques cannot make the robot diverge and end the run)" $puma
variant 's/^\(.*NODE.*\)SPEED 20/\1SPEED 30/' -t800-30
table "PUMA 560, T800-30, links at 20 Mbit/s (the same files with every NODE at SPEED 30)" \
  "$tmp/puma560-single-t800-30.top" "$tmp/puma560-pipeline6-t800-30.top" "$tmp/puma560-farm3-t800-30.top" \
  "$tmp/puma560-farm7-t800-30.top" "$tmp/puma560-tree15-t800-30.top"
variant 's/^\(.*CONNECT.*\)SPEED 20/\1SPEED 10/' -links10
table "PUMA 560, T800-20, links at 10 Mbit/s (every CONNECT at SPEED 10)" \
  "$tmp/puma560-pipeline6-links10.top" "$tmp/puma560-farm3-links10.top" "$tmp/puma560-tree15-links10.top"
# The 2-DOF arm's general Newton-Euler on the paper's own networks (their PARAM trig is the
# closed form's: left out).
for t in single pipeline4 farm3 farm7; do
  grep -v '^PARAM trig' "topologies/$t.top" > "$tmp/$t-ne.top"
  printf 'PARAM controller = computed-torque\n' >> "$tmp/$t-ne.top"
done
table "The paper's arm under computed torque with the general Newton-Euler (the paper's topologies, PARAM controller = computed-torque)" \
  "$tmp/single-ne.top" "$tmp/pipeline4-ne.top" "$tmp/farm3-ne.top" "$tmp/farm7-ne.top"
