#!/usr/bin/env bash
# Instructions per call in the downstream crate (cargo's default release profile),
# counted by callgrind: for every model and kind, (count(N) - count(empty, N)) / N.
# Usage: benches/downstream/count.sh [N]   (N defaults to 5000)
set -euo pipefail
cd "$(dirname "$0")"
n=${1:-5000}
cargo build --quiet --release --example count
bin=target/release/examples/count
ir() { # kind model -> total instructions
  local out
  out=$(mktemp)
  valgrind --tool=callgrind --callgrind-out-file="$out" "$bin" "$1" "$2" "$n" >/dev/null 2>&1
  awk '/^summary:/ {print $2}' "$out"
  rm -f "$out"
}
printf '%-12s %-14s %10s\n' model kind instr/call
for m in $("$bin" list models); do
  base=$(ir empty "$m")
  for k in evaluate step spin_step grid_evaluate grid_inputs grid_all; do
    c=$(ir "$k" "$m")
    awk -v c="$c" -v b="$base" -v n="$n" -v m="$m" -v k="$k" \
      'BEGIN { printf "%-12s %-14s %10.1f\n", m, k, (c - b) / n }'
  done
done
