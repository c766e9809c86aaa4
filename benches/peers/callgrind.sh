#!/usr/bin/env bash
# Instructions per call of faultline's hot-path cases on the Panda (docs/performance.md):
# each case under callgrind at N and 2N calls (N = 10⁴), the difference divided by N (the
# loading cancels). Needs valgrind (Debian: apt-get install valgrind).
#
#   benches/peers/callgrind.sh [CASE ...]     (default: every Panda case of faultline-calls)
#   CALLS=200 benches/peers/callgrind.sh delta_gradients_100     (the 100-joint chain)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
cd "$here/../.."
cargo build --quiet --release -p faultline-peers --bin faultline-calls
bin="${CARGO_TARGET_DIR:-target}/release/faultline-calls"
cases=("$@")
calls="${CALLS:-10000}"
[ ${#cases[@]} -gt 0 ] || cases=(fk fk_jacobian delta_values delta_values_at delta_gradients free_swinging_tick)
count() { valgrind --tool=callgrind --callgrind-out-file=/dev/null "$bin" "$1" "$2" 2>&1 | sed -n 's/.*refs: *//p' | tr -d ,; }
printf '%-20s %s\n' case "instructions per call (git $(git rev-parse --short HEAD))"
for c in "${cases[@]}"; do
    a=$(count "$c" "$calls")
    b=$(count "$c" $((2 * calls)))
    printf '%-20s %d\n' "$c" $(((b - a) / calls))
done
