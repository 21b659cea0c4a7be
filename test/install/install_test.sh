#!/usr/bin/env bash
# The installed package, end to end (docs/install.md): install BUILD into a temporary prefix,
# move the prefix, then
#   - the layout: one public header, libsinew.so, bin/sinew, share/sinew, the CMake package;
#   - neither bin/sinew nor libsinew.so exports an OpenMP symbol (GOMP_*, omp_*);
#   - bin/sinew needs only the C library at start (libstdc++ and fmt are linked in);
#   - a consumer (consumer/) finds it with find_package(sinew), builds, runs, prints a tension;
#   - the moved bin/sinew runs a model that imports the stdlib, explains E0201, prints every
#     `sinew help` guide, all from its own share/sinew;
#   - SINEW_PATH (a ':' list) replaces the stdlib and the explain pages;
#   - without share/sinew the moved binary finds no stdlib (it never reads the source tree).
# Usage: install_test.sh BUILD_DIR TEST_DIR CMAKE GENERATOR CXX [LAUNCHER]
set -euo pipefail
build=$1 here=$2 cmake=$3 generator=$4 cxx=$5 launcher=${6:-}

tmp=$(mktemp -d "${TMPDIR:-/tmp}/sinew-install.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
expect() {  # expect TEXT FILE: FILE contains the line-fragment TEXT
  grep -qF -- "$1" "$2" || { echo "--- $2:" >&2; cat "$2" >&2; fail "no \`$1\` in $2"; }
}

"$cmake" --install "$build" --prefix "$tmp/prefix" >"$tmp/install.log" ||
  { cat "$tmp/install.log" >&2; fail "cmake --install"; }
mv "$tmp/prefix" "$tmp/moved"  # everything below uses the moved copy
p=$tmp/moved
unset SINEW_PATH

# The layout.
headers=$(cd "$p/include" && find . -type f | sort)
[[ $headers == "./sinew/sinew.hpp" ]] || fail "installed headers: $headers"
for f in bin/sinew bin/sinew-studio lib/libsinew.so share/sinew/stdlib/materials.sinew \
  share/sinew/diagnostics/E0201.md lib/cmake/sinew/sinewConfig.cmake \
  lib/cmake/sinew/sinewConfigVersion.cmake lib/cmake/sinew/sinewTargets.cmake \
  share/man/man1/sinew.1 share/bash-completion/completions/sinew \
  share/zsh/site-functions/_sinew share/fish/vendor_completions.d/sinew.fish; do
  [[ -e $p/$f ]] || fail "not installed: $f"
done
for f in "$p/bin/sinew" "$p/bin/sinew-studio" "$p/lib/libsinew.so"; do
  if nm -D --defined-only "$f" | grep -E ' (GOMP_|omp_)'; then fail "$f exports OpenMP symbols"; fi
done

needed=$(readelf -d "$p/bin/sinew" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p' | sort | tr '\n' ' ')
[[ $needed == "ld-linux-x86-64.so.2 libc.so.6 libm.so.6 " || $(uname -m) != x86_64 ]] ||
  fail "bin/sinew loads at start: $needed"

# A consumer of the CMake package, built against the moved prefix.
"$cmake" -S "$here/consumer" -B "$tmp/consumer" -G "$generator" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_COMPILER="$cxx" ${launcher:+-DCMAKE_CXX_COMPILER_LAUNCHER="$launcher"} \
  -DCMAKE_PREFIX_PATH="$p" >"$tmp/consumer.log" 2>&1 &&
  "$cmake" --build "$tmp/consumer" >>"$tmp/consumer.log" 2>&1 ||
  { cat "$tmp/consumer.log" >&2; fail "the consumer did not build"; }
(cd "$tmp" && "$tmp/consumer/consumer") >"$tmp/consumer.out" 2>&1 ||
  { cat "$tmp/consumer.out" >&2; fail "the consumer failed"; }
expect "sinew 0." "$tmp/consumer.out"
expect "AC 6.229 N" "$tmp/consumer.out"  # the tutorial's V-cable, its moduli from the stdlib

# The moved binary, run from an unrelated folder, with its own share/sinew.
cp "$here/v_import.sinew" "$tmp/v.sinew"
cd "$tmp"
"$p/bin/sinew" run v.sinew >run.out 2>&1 || { cat run.out >&2; fail "sinew run"; }
expect "6.229" run.out
"$p/bin/sinew" explain E0201 >explain.out 2>&1 || fail "sinew explain E0201"
expect "$(head -n 1 "$p/share/sinew/diagnostics/E0201.md")" explain.out
"$p/bin/sinew" help >help.out
topics=$(sed -n 's/^Guides: .*TOPIC one of //p' help.out | tr -d ',')
[[ -n $topics ]] || fail "no topics in \`sinew help\`"
for t in $topics; do
  "$p/bin/sinew" help "$t" >topic.out 2>&1 || fail "sinew help $t (not installed?)"
  expect "$(head -n 1 "$p/share/sinew/guides/$t.md")" topic.out
done

# SINEW_PATH: the first listed folder holding stdlib/ (diagnostics/) is the stdlib (pages).
mkdir -p alt/stdlib alt/diagnostics empty
sed 's/^let string_E = 1 GPa/let string_E = 2 GPa/' "$p/share/sinew/stdlib/materials.sinew" \
  >alt/stdlib/materials.sinew
echo "the page from SINEW_PATH" >alt/diagnostics/E0201.md
SINEW_PATH=$tmp/empty:$tmp/alt "$p/bin/sinew" run v.sinew >alt.out 2>&1 || fail "SINEW_PATH run"
grep -q "6.229" alt.out && fail "SINEW_PATH: still the installed stdlib (E = 1 GPa)"
expect "AC " alt.out
SINEW_PATH=$tmp/alt "$p/bin/sinew" explain E0201 >alt_explain.out 2>&1
expect "the page from SINEW_PATH" alt_explain.out

# `sinew studio` runs the moved sinew-studio beside it: it serves (prints its URL) until stopped.
"$p/bin/sinew" studio --no-open --port 0 v.sinew >studio.out 2>&1 &
studio_pid=$!
for _ in $(seq 100); do grep -q "sinew studio: http://127.0.0.1:" studio.out && break; sleep 0.1; done
kill -TERM "$studio_pid" 2>/dev/null
wait "$studio_pid" || true
expect "sinew studio: http://127.0.0.1:" studio.out
expect "sinew studio: stopped" studio.out

# Without share/sinew: no stdlib at all (not the source tree's), and the error says why.
mv "$p/share/sinew" "$tmp/share-away"
if "$p/bin/sinew" run v.sinew >none.out 2>&1; then fail "ran without a stdlib"; fi
expect "E0350" none.out
expect "no stdlib folder was found" none.out
echo "install: ok ($p)"
