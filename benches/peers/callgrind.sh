#!/usr/bin/env bash
# Instructions per call of faultline's hot-path cases on the Panda (docs/performance.md):
# each case under callgrind at 10⁴ and 2·10⁴ calls, the difference divided by 10⁴ (the
# loading cancels). Needs valgrind (Debian: apt-get install valgrind).
#
#   benches/peers/callgrind.sh [CASE ...]     (default: every case of faultline-calls)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
cd "$here/../.."
cargo build --quiet --release -p faultline-peers --bin faultline-calls
bin="${CARGO_TARGET_DIR:-target}/release/faultline-calls"
cases=("$@")
[ ${#cases[@]} -gt 0 ] || cases=(fk fk_jacobian delta_values delta_values_at delta_gradients free_swinging_tick)
count() { valgrind --tool=callgrind --callgrind-out-file=/dev/null "$bin" "$1" "$2" 2>&1 | sed -n 's/.*refs: *//p' | tr -d ,; }
printf '%-20s %s\n' case "instructions per call (git $(git rev-parse --short HEAD))"
for c in "${cases[@]}"; do
    a=$(count "$c" 10000)
    b=$(count "$c" 20000)
    printf '%-20s %d\n' "$c" $(((b - a) / 10000))
done
