#!/usr/bin/env bash
# The one command: faultline, the k crate and Pinocchio's C++ timed side by side on the
# Panda URDF, same machine, same run, and the table of ratios. See README.md here.
#
#   benches/peers/run.sh [options of faultline-peers: --samples N --sample-ms T ...]
#
# 1. a Python venv (benches/peers/.venv, or $FAULTLINE_PEERS_VENV) with the `pin` wheel and
#    the header-only pieces its C++ headers need (cmeel-eigen, cmeel-urdfdom-headers);
# 2. g++ $PEERS_CXXFLAGS (default -O3 -DNDEBUG) compiles pinocchio/bench.cpp against the
#    wheel's headers and libraries into benches/peers/.build/pinocchio-bench (rebuilt when
#    the source or the flags change);
# 3. pinocchio/crba_diag.py rewrites reference/panda_crba_diag.json (Pinocchio's Python API);
# 4. cargo run --release -p faultline-peers: times faultline and k in-process, runs the
#    Pinocchio binary on the same configurations, checks the numbers agree, prints the table
#    and the JSON report (also written to $CARGO_TARGET_DIR/peers.json).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
venv="${FAULTLINE_PEERS_VENV:-$here/.venv}"
build="$here/.build"
python="${PYTHON:-python3}"
pin_version=4.1.0
cxxflags="${PEERS_CXXFLAGS:--O3 -DNDEBUG}"

step() { printf '\n== %s (%s s)\n' "$1" "$SECONDS" >&2; }

step "venv $venv"
if [ ! -x "$venv/bin/python" ]; then
    "$python" -m venv "$venv"
fi
if ! "$venv/bin/python" -c "import pinocchio, sys; sys.exit(pinocchio.__version__ != '$pin_version')" 2>/dev/null \
    || [ ! -d "$("$venv/bin/python" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')/cmeel.prefix/include/eigen3" ] \
    || [ ! -d "$("$venv/bin/python" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')/cmeel.prefix/include/urdfdom_headers" ]; then
    # pin brings libpinocchio, eigenpy, coal, cmeel-boost, cmeel-urdfdom ...; Eigen and the
    # urdfdom headers are build-time only, so they come separately.
    "$venv/bin/pip" install --quiet "pin==$pin_version" "cmeel-eigen==3.4.1" "cmeel-urdfdom-headers==3.0.0"
fi
prefix="$("$venv/bin/python" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')/cmeel.prefix"

step "g++ $cxxflags pinocchio/bench.cpp"
mkdir -p "$build"
bin="$build/pinocchio-bench"
gxx_version="$(g++ -dumpfullversion)"
flags_line="g++ $gxx_version $cxxflags -std=c++17, header-only algorithms; pin $pin_version wheel, Eigen 3.4.1"
if [ ! -x "$bin" ] || [ "$here/pinocchio/bench.cpp" -nt "$bin" ] \
    || [ "$(cat "$build/flags.txt" 2>/dev/null)" != "$flags_line" ]; then
    # The compile definitions are those pinocchioTargets.cmake gives pinocchio_headers and
    # pinocchio_parsers, without PINOCCHIO_ENABLE_TEMPLATE_INSTANTIATION: the algorithms are
    # compiled here with these flags, not taken precompiled from libpinocchio_default.
    # shellcheck disable=SC2086
    g++ -std=c++17 $cxxflags \
        -DBOOST_MPL_LIMIT_LIST_SIZE=30 -DBOOST_MPL_LIMIT_VECTOR_SIZE=30 \
        -DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS -DBOOST_FUSION_INVOKE_MAX_ARITY=12 \
        -DPINOCCHIO_WITH_URDFDOM -DPINOCCHIO_URDFDOM_HEADERS_MAJOR_VERSION=3 \
        -DPINOCCHIO_URDFDOM_HEADERS_MINOR_VERSION=0 -DPINOCCHIO_URDFDOM_HEADERS_PATCH_VERSION=0 \
        -I"$prefix/include" -I"$prefix/include/eigen3" -I"$prefix/include/urdfdom_headers" \
        "$here/pinocchio/bench.cpp" -o "$bin.tmp" \
        -L"$prefix/lib" -Wl,-rpath,"$prefix/lib" \
        -lpinocchio_parsers -lpinocchio_default -lboost_filesystem -lurdfdom_model
    mv "$bin.tmp" "$bin"
    printf '%s\n' "$flags_line" > "$build/flags.txt"
fi

step "crba reference (Pinocchio's Python API)"
(cd "$repo" && "$venv/bin/python" "$here/pinocchio/crba_diag.py")

step "cargo run --release -p faultline-peers"
target="${CARGO_TARGET_DIR:-$repo/target}"
cd "$repo"
cargo run --quiet --release -p faultline-peers -- --pinocchio "$bin" --json "$target/peers.json" "$@"
step "done"
