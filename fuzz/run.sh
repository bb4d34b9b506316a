#!/bin/sh
# Build the ARCOS/LMS200 decoder and YAML loader fuzz targets with clang's
# libFuzzer and run each for a bounded time. Usage: fuzz/run.sh [seconds per target, default 20]
# The sources compile one per core, and the fuzzers run side by side (a
# crash, leak or timeout in any of them fails the script).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
seconds=${1:-20}
out=${FUZZ_BUILD_DIR:-$root/build-fuzz}
jobs=${DCABOT_JOBS:-$(nproc)}
mkdir -p "$out/obj"
src="$root/robot/devices/p3dx/src"
config="$root/config/src"
flags="-std=c++20 -O1 -g1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined"
includes="-I$root/robot/devices/p3dx/include -I$root/config/include -I$config \
-I$root/common/include -I$root/dca/include"

# Every translation unit once, in parallel: the decoders share three, the
# loader is config/ and the DCA's schema. -c objects carry the fuzzer's
# instrumentation; libFuzzer's main is linked in below.
{
  for f in "$src/arcos_codec.cpp" "$src/arcos_messages.cpp" "$src/lms200.cpp" \
    "$here/client_decoder_fuzz.cpp" "$here/server_decoder_fuzz.cpp" \
    "$here/config_loader_fuzz.cpp" "$config"/*.cpp "$root/dca/src/params.cpp"; do
    echo "$f"
  done
} | xargs -P "$jobs" -I{} sh -c 'f="$1"; o="$2/obj/$(echo "$f" | tr / _).o"
  clang++ $3 $4 -DDCABOT_DATA_DIR="\"$5\"" -c "$f" -o "$o"' _ {} "$out" "$flags" \
  "$includes" "$root"
obj() { echo "$out/obj/$(echo "$1" | tr / _).o"; }
codec="$(obj "$src/arcos_codec.cpp") $(obj "$src/arcos_messages.cpp") $(obj "$src/lms200.cpp")"
for target in client_decoder server_decoder; do
  clang++ $flags "$(obj "$here/${target}_fuzz.cpp")" $codec -o "$out/${target}_fuzz"
done
loader=""
for f in "$config"/*.cpp "$root/dca/src/params.cpp"; do loader="$loader $(obj "$f")"; done
clang++ $flags "$(obj "$here/config_loader_fuzz.cpp")" $loader -lyaml-cpp -lfmt \
  -o "$out/config_loader_fuzz"

# Seeds: the worked examples of ARCOS.md (SYNC0/PULSE, ENABLE 1, VEL -100),
# so both decoders start from well-framed packets. Octal escapes: POSIX printf.
for target in client_decoder server_decoder; do
  mkdir -p "$out/corpus_$target"
  printf '\372\373\003\000\000\000' >"$out/corpus_$target/seed_sync0"
  printf '\372\373\006\004\073\001\000\005\073' >"$out/corpus_$target/seed_enable1"
  printf '\372\373\006\013\033\144\000\157\033' >"$out/corpus_$target/seed_vel_minus100"
done
# The loader: the shipped files and the hostile-input corpus (tests/hostile/cases).
mkdir -p "$out/corpus_config_loader"
find "$root/experiments.yaml" "$root/scenarios" "$root/tests/hostile/cases" -name '*.yaml' \
  -size -8k -exec cp {} "$out/corpus_config_loader/" \;

# target max_len: each fuzzer in the background, then every status checked.
fuzz() {
  echo "fuzz: $1 for ${seconds}s"
  "$out/$1_fuzz" -max_total_time="$seconds" -max_len="$2" -print_final_stats=1 \
    -artifact_prefix="$out/" "$out/corpus_$1" 2>"$out/$1.log"
}
fuzz client_decoder 1024 &
client=$!
fuzz server_decoder 1024 &
server=$!
fuzz config_loader 8192 &
loader_pid=$!
failed=0
for t in client_decoder:$client server_decoder:$server config_loader:$loader_pid; do
  name=${t%%:*}
  if wait "${t##*:}"; then
    grep -E "stat::number_of_executed_units|Done" "$out/$name.log" | head -2 | sed "s/^/$name: /"
  else
    echo "fuzz: $name FAILED"
    tail -40 "$out/$name.log"
    failed=1
  fi
done
exit "$failed"
