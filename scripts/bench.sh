#!/usr/bin/env bash
# Every benchmark of the project, in one run (issues 5 and 14; results in BENCHMARKS.md):
# - the NumPy baseline (scripts/bench_numpy.py): first checked against `swing run`'s timeseries.csv, then
#   timed per sample, beside
# - valgrind's instruction count per sample of the summary path (examples/profile_sample; load-independent),
# - criterion on the core (the trigonometric kernels, one sample scalar and batched, whole swings, the
#   page's workload, a 10,000-swing sweep serial and parallel; the ball's impact and flight), on forward
#   dynamics (one right-hand side, simulations to impact) and on the swing binary (study all; the
#   sweep end to end; swing launch, the head-inertia-ball study and study bag, issue 19: ≤ 1 s),
# - (issue 25) the summary path with and without the run-time AVX2 + FMA dispatch, ns per sample
#   against the grid's size (10² to 10⁶) and the sweep against its points and threads,
# - the wasm module's per-sample cost under Node (web/pkg, rebuilt first if the sources changed),
# - the capture pipeline on the shared capture in headless Chromium (issue 10: ≤ 300 ms; skipped without the file),
# - the uncertainty Monte Carlo of `swing capture` (criterion's `uncertainty` group in the capture bench:
#   one draw, 200 draws sequential and over rayon; issue 18: ≤ 1 s native), and the whole capture
#   pipeline with the 3-D segment kinematics (issue 18: ≤ 20 ms native), wall and on-CPU time,
# - the page's slider step (recompute + redraw of 1,001 samples) in headless Chromium (scripts/bench-page.mjs).
# The load average is printed before and after: the machine is shared, and its timings drift with it.
# Without a filter the run ends by writing BENCHMARKS.md's table (scripts/bench_table.py) from its own results.
# Usage: scripts/bench.sh [criterion filter]     e.g. scripts/bench.sh sample
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/toolchain.sh
ensure_rustup_components

# One run, one table: with no filter, earlier results are cleared so that every row of the table
# BENCHMARKS.md gets (scripts/bench_table.py, at the end) was measured by this run.
if [ $# -eq 0 ]; then
    rm -rf target/criterion target/x86-64-v3/criterion target/bench
fi
mkdir -p target/bench
log() { tee -a "target/bench/$1.log"; }

{
    echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ //')"
    echo "date: $(date -u '+%Y-%m-%d %H:%M UTC')"
    echo "rustc: $(rustc --version)"
    echo "load average at the start: $(cut -d' ' -f1-3 /proc/loadavg)"
    # What swing-core's dispatch (src/dispatch.rs) detects: AVX2 and FMA both, or neither is used.
    if [ "$(uname -m)" = x86_64 ] && grep -qw avx2 /proc/cpuinfo && grep -qw fma /proc/cpuinfo; then
        echo "batched loops dispatch to: avx2+fma"
    else
        echo "batched loops dispatch to: baseline"
    fi
} | log machine

# The baseline. OPENBLAS_CORETYPE (set on some of these machines) is unset for it alone: a core type
# forced on OpenBLAS must not slow NumPy down (its element-wise kernels dispatch on the CPU by themselves).
command -v python3 >/dev/null || apt_install python3 python3-pip
python3 -c 'import numpy' 2>/dev/null || python3 -m pip install --quiet 'numpy>=2'
cargo build --quiet --release -p swing-cli
env -u OPENBLAS_CORETYPE python3 scripts/bench_numpy.py check target/release/swing | log numpy
env -u OPENBLAS_CORETYPE python3 scripts/bench_numpy.py bench 1001 100001 | log numpy

# Instructions per sample on the summary path, counted by valgrind (cachegrind, no cache model): unlike
# the timings, the count does not drift with the shared machine's load. The example runs 1,000 summaries
# of 1,001 samples, dispatched as `swing run` is (valgrind reports AVX2 and FMA when the CPU has them).
command -v valgrind >/dev/null || apt_install valgrind
cargo build --quiet --release -p swing-core --example profile_sample
valgrind --tool=cachegrind --cache-sim=no --cachegrind-out-file=target/bench/cachegrind.out \
    target/release/examples/profile_sample 2>&1 | log instructions

# Their stderr too: the capture bench prints the pipeline's and the Monte Carlo's on-CPU times there.
cargo bench -p swing-core --features capture,optimize \
    --bench core --bench forward --bench ball --bench capture --bench analysis --bench optimize -- "$@" \
    2>&1 | log criterion-core
cargo bench -p swing-cli --bench cli --bench launch -- "$@"


if [ "${SWING_SKIP_WEB:-0}" != 1 ]; then
    scripts/build-web.sh | log wasm-size
    command -v node >/dev/null || apt_install nodejs
    node scripts/bench-wasm.mjs | log wasm
    # Headless Chromium for the page's slider step and the capture pipeline in the browser
    # (playwright-core from tests/e2e, as its tests use).
    command -v chromium >/dev/null || apt_install chromium
    [ -d tests/e2e/node_modules ] || (cd tests/e2e && npm ci --no-audit --no-fund)
    node scripts/bench-page.mjs | log page
    # The capture pipeline on the shared capture (the script skips when it is absent).
    node scripts/bench-capture-web.mjs | log capture-web
fi
echo "load average at the end: $(cut -d' ' -f1-3 /proc/loadavg)" | log machine

if [ $# -eq 0 ]; then
    python3 scripts/bench_table.py BENCHMARKS.md
fi
