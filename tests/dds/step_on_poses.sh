#!/bin/sh
# `ltl2cbf run --step-on-poses` makes one step, and sends commands, per round
# of poses: dds_roundtrip writes rounds, each waiting for every command back;
# the controller must report as many steps as rounds were answered. No timing asserted.
#   step_on_poses.sh LTL2CBF DDS_ROUNDTRIP SPEC DOMAIN OUT
set -u
tool=$1 roundtrip=$2 spec=$3 domain=$4 out=$5
timeout -s KILL 60 "$tool" run "$spec" --robotarium --loopback --domain "$domain" --step-on-poses --duration 50 > "$out" &
run=$!
timeout 60 "$roundtrip" "$spec" "$domain" 200 --robotarium > "$out.bench" || { kill -KILL $run; exit 1; }
cat "$out.bench"
answered=$(sed -n 's/^answered \([0-9]*\) of .*/\1/p' "$out.bench")
kill -INT $run
wait $run
cat "$out"
[ "$answered" -ge 200 ] || { echo "only $answered rounds answered"; exit 1; }
grep -q "^steps: $answered " "$out" || { echo "expected $answered steps, one per round of poses"; exit 1; }
