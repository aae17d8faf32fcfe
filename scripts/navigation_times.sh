#!/bin/sh
# Mission time against the robots' shortest paths, per spec: how long the
# prefix and the first cycle take in `ltl2cbf simulate`, as declared and on the
# Robotarium (GRITSbots at 0.033 s), next to the sum of each problem's
# shortest path (bodies clear of what they avoid, other robots ignored) at the
# robots' speed limits. Usage: scripts/navigation_times.sh [BUILD_DIR]
set -eu
build=$(cd "${1:-build}" && pwd)
cd "$(dirname "$0")/../specs"
printf '%-28s %-12s %10s %10s %7s\n' spec dynamics mission_s shortest_s ratio
for spec in *.ltl; do
  for mode in declared robotarium; do
    flag=""; [ "$mode" = robotarium ] && flag=--robotarium
    line=$("$build/ltl2cbf" simulate $flag "$spec" 2>/dev/null | grep '^navigation:' || true)
    [ -n "$line" ] || continue
    echo "$line" | sed -E "s/.*took ([0-9.]+) s; .* take ([0-9.]+) s \(([0-9.]+)x\)/\1 \2 \3/" |
      awk -v s="${spec%.ltl}" -v m="$mode" '{ printf "%-28s %-12s %10.2f %10.2f %6.2fx\n", s, m, $1, $2, $3 }'
  done
done
