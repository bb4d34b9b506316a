#!/bin/sh
# Build the ARCOS/LMS200 decoder and YAML loader fuzz targets with clang's
# libFuzzer and run each for a bounded time. Usage: fuzz/run.sh [seconds per target, default 20]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
seconds=${1:-20}
out=${FUZZ_BUILD_DIR:-$root/build-fuzz}
mkdir -p "$out"
src="$root/robot/devices/p3dx/src"
inc="-I$root/robot/devices/p3dx/include"
flags="-std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined"
# Seeds: the worked examples of ARCOS.md (SYNC0/PULSE, ENABLE 1, VEL -100),
# so both decoders start from well-framed packets. Octal escapes: POSIX printf.
seed_corpus() {
  printf '\372\373\003\000\000\000' >"$1/seed_sync0"
  printf '\372\373\006\004\073\001\000\005\073' >"$1/seed_enable1"
  printf '\372\373\006\013\033\144\000\157\033' >"$1/seed_vel_minus100"
}
# A crash, leak or timeout makes libFuzzer exit non-zero: so does this script.
for target in client_decoder server_decoder; do
  clang++ $flags $inc "$here/${target}_fuzz.cpp" "$src/arcos_codec.cpp" \
    "$src/arcos_messages.cpp" "$src/lms200.cpp" -o "$out/${target}_fuzz"
  mkdir -p "$out/corpus_$target"
  seed_corpus "$out/corpus_$target"
  echo "fuzz: $target for ${seconds}s"
  "$out/${target}_fuzz" -max_total_time="$seconds" -max_len=1024 -print_final_stats=1 -artifact_prefix="$out/" \
    "$out/corpus_$target" 2>"$out/$target.log" || { tail -40 "$out/$target.log"; exit 1; }
  grep -E "stat::number_of_executed_units|Done" "$out/$target.log" | head -2
done

# The YAML loader: config/ and the DCA's schema, with yaml-cpp and fmt; seeded
# with the shipped files and the hostile-input corpus (tests/hostile/cases).
config="$root/config/src"
clang++ $flags -I"$root/config/include" -I"$config" -I"$root/common/include" \
  -I"$root/dca/include" -DDCABOT_DATA_DIR="\"$root\"" "$here/config_loader_fuzz.cpp" \
  "$config"/*.cpp "$root/dca/src/params.cpp" -lyaml-cpp -lfmt -o "$out/config_loader_fuzz"
mkdir -p "$out/corpus_config_loader"
find "$root/experiments.yaml" "$root/scenarios" "$root/tests/hostile/cases" -name '*.yaml' \
  -size -8k -exec cp {} "$out/corpus_config_loader/" \;
echo "fuzz: config_loader for ${seconds}s"
"$out/config_loader_fuzz" -max_total_time="$seconds" -max_len=8192 -print_final_stats=1 \
  -artifact_prefix="$out/" "$out/corpus_config_loader" 2>"$out/config_loader.log" ||
  { tail -40 "$out/config_loader.log"; exit 1; }
grep -E "stat::number_of_executed_units|Done" "$out/config_loader.log" | head -2
