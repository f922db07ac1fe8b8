#!/bin/sh
# Builds the OMPL harness against Debian's libompl-dev and runs it beside `readylog bench
# continuous` on the same world file, planner by planner. Not run by `cargo test`.
#   bench/ompl/run.sh [WORLD.toml] [RUNS]
# Needs: apt-get install -y libompl-dev g++ pkg-config; a release build of readylog.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
world=${1:-$root/planner/data/worlds/bench50.toml}
runs=${2:-200}
target=${CARGO_TARGET_DIR:-$root/target}
out=$target/ompl-bench
mkdir -p "$target"
# Debian's ompl.pc names Boost .so files that only the -dev packages ship; libompl.so
# already links them, so -lompl is enough.
g++ -O2 -DNDEBUG -o "$out" "$here/bench.cpp" $(pkg-config --cflags ompl) -std=c++17 -lompl
(cd "$root" && cargo build --release --quiet --bin readylog)
for algo in rrtconnect rrt lazyprm prm; do
    "$out" "$world" "$algo" "$runs" 1
    "$target/release/readylog" bench continuous "$world" --algo "$algo" --runs "$runs"
    echo
done
# RRT* runs a full second per run: fewer runs.
star=$(( runs < 10 ? runs : 10 ))
"$out" "$world" rrtstar "$star" 1
"$target/release/readylog" bench continuous "$world" --algo rrtstar --runs "$star"
