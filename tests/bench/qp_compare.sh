#!/usr/bin/env bash
# Our QP solver and cvxopt (the Robotarium's solver, Debian's python3-cvxopt)
# on the same steps, in one run, as a table of medians (µs per solve) and ratios.
# Installs python3-cvxopt when it is missing (as root).
# Usage: bash tests/bench/qp_compare.sh [build]
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
py=/usr/bin/python3   # Debian's interpreter, where python3-cvxopt installs
if ! $py -c 'import cvxopt, numpy' 2>/dev/null; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO apt-get install -y -q python3-cvxopt python3-numpy >/dev/null
fi
csv=$("$build/tests/bench/qp_bench" --benchmark_format=csv --benchmark_min_time=0.2 2>/dev/null)
ours=$(echo "$csv" | awk -F, '/^"solve_sequence/ { gsub(/"/, "", $1); sub(/solve_sequence\//, "", $1); print $1, $3 }')
# Per-solve medians of the sparse solver and of the dense one on XL (the median_us counter).
medians=$(echo "$csv" | awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "\"median_us\"" || $i == "median_us") c = i }
                                /^"(sparse_sequence|dense_xl|solve_sequence)/ { gsub(/"/, "", $1); sub(/^[a-z_]+\//, "", $1); sub(/\/iterations:[0-9]+/, "", $1); print $1, $c }')
theirs=$($py tests/bench/qp_cvxopt.py)
echo "| file | ltl2cbf cold (us) | ltl2cbf warm (us) | cvxopt, Robotarium options (us) | cvxopt default (us) | cvxopt Robotarium / ltl2cbf warm |"
echo "|---|---|---|---|---|---|"
for f in S Sb M L; do
  cold=$(echo "$ours" | awk -v k="${f}_cold" '$1 == k { printf "%.3g", $2 }')
  warm=$(echo "$ours" | awk -v k="${f}_warm" '$1 == k { printf "%.3g", $2 }')
  rob=$(echo "$theirs" | awk -v k="cvxopt_robotarium/$f" '$1 == k { print $2 }')
  def=$(echo "$theirs" | awk -v k="cvxopt_default/$f" '$1 == k { print $2 }')
  ratio=$(awk -v a="$rob" -v b="$warm" 'BEGIN { printf "%.0f", a / b }')
  echo "| $f | $cold | $warm | $rob | $def | ${ratio}x |"
done
echo
echo "Dense (IdentityQp) and sparse (SparseQp, CHOLMOD) side by side, warm, median us per solve (same run):"
echo "| file | dense warm | sparse warm | dense / sparse | sparse max error vs xref | cvxopt (Robotarium options) |"
echo "|---|---|---|---|---|---|"
for f in S M L XL; do
  dense=$(echo "$medians" | awk -v k="${f}_warm" '$1 == k { printf "%.4g", $2 }')
  sparse=$(echo "$medians" | awk -v k="${f}_warm_sparse" '$1 == k { printf "%.4g", $2 }')
  err=$(echo "$csv" | awk -F, -v k="sparse_sequence/${f}_warm_sparse" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i ~ /max_error/) c = i }
        { x = $1; gsub(/"/, "", x) } x == k { print $c }')
  rob=$(echo "$theirs" | awk -v k="cvxopt_robotarium/$f" '$1 == k { print $2 }')
  ratio=$(awk -v a="$dense" -v b="$sparse" 'BEGIN { if (b > 0) printf "%.1f", a / b }')
  echo "| $f | $dense | $sparse | ${ratio}x | $err | ${rob:--} |"
done
echo "cvxopt's largest error against xref per file and mode:"
echo "$theirs" | awk '{ print "  " $1 ": " $3 }'
