#!/usr/bin/env bash
# The DDS figures of docs/ros2.md, side by side in one run, all on 127.0.0.1
# (CYCLONEDDS_URI: loopback interface only, multicast off, 127.0.0.1 the one
# peer; DDS domains 220-228), every process bounded in time:
#   bash tests/bench/dds_bench.sh BUILD_DIR
# 1. ddsperf's own ping-pong round trip (its KS topic, 200 Hz, 10 s);
# 2. pose-to-command round trip through `ltl2cbf run --step-on-poses`
#    (tests/bench/dds_roundtrip), the paper's 2 GRITSbots and 20 robots;
# 3. 20 and 100 robots at 30 Hz on the real clock (`ltl2cbf run` and
#    `ltl2cbf fleet`, 20 s; 100 robots five times): CPU per step, jitter p99,
#    missed deadlines.
set -euo pipefail
B=$(cd "$1" && pwd)
here=$(cd "$(dirname "$0")" && pwd)
specs=$here/../../specs
export CYCLONEDDS_URI='<CycloneDDS><Domain id="any"><General><Interfaces><NetworkInterface address="127.0.0.1"/></Interfaces><AllowMulticast>false</AllowMulticast></General><Discovery><ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>100</MaxAutoParticipantIndex><Peers><Peer address="127.0.0.1"/></Peers></Discovery></Domain></CycloneDDS>'
out=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null || true; rm -rf "$out"' EXIT

echo "== ddsperf ping-pong round trip (topic KS, 200 Hz, 10 s)"
timeout 20 ddsperf -i 220 -D 12 pong > /dev/null &
timeout 20 ddsperf -i 220 -D 10 ping 200Hz > "$out/ddsperf.txt"
wait
# ddsperf prints each second's round-trip statistics: their medians.
grep -E " 50% " "$out/ddsperf.txt" | python3 -c '
import re, statistics, sys
rows = [l for l in sys.stdin]
p50 = [float(re.search(r" 50% ([0-9.]+)us", l).group(1)) for l in rows]
p99 = [float(re.search(r" 99% ([0-9.]+)us", l).group(1)) for l in rows]
print("ddsperf round trip, %d one-second windows: p50 %.0f us, p99 %.0f us (medians over the windows)"
      % (len(rows), statistics.median(p50), statistics.median(p99)))'


echo "== pose-to-command round trip through ltl2cbf run --step-on-poses"
domain=221
for case in "$specs/paper.ltl --robotarium" "$here/team20.ltl"; do
  set -- $case
  timeout 60 "$B/ltl2cbf" run "$@" --loopback --domain $domain --step-on-poses --duration 40 > "$out/run.txt" &
  run=$!
  timeout 60 "$B/tests/bench/dds_roundtrip" "$1" $domain 2000 ${2:-}
  kill -INT $run; wait $run || true
  domain=$((domain + 1))
done

echo "== 30 Hz on the real clock, 20 s (ltl2cbf run + ltl2cbf fleet); 100 robots five times"
for spec in "$here/team20.ltl" "$specs/swarm100.ltl" "$specs/swarm100.ltl" "$specs/swarm100.ltl" \
            "$specs/swarm100.ltl" "$specs/swarm100.ltl"; do
  timeout 60 "$B/ltl2cbf" fleet "$spec" --loopback --domain $domain --duration 24 > /dev/null &
  fleet=$!
  timeout 60 "$B/ltl2cbf" run "$spec" --loopback --domain $domain --duration 20 > "$out/run.txt"
  wait $fleet || true
  echo "$(basename "$spec"):"
  sed 's/^/  /' "$out/run.txt"
  domain=$((domain + 1))
done
