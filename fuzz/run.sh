#!/bin/sh
# Build the fuzz targets with clang's libFuzzer and run each for a bounded
# time: the ARCOS/LMS200 decoders, the YAML loader, and the files dcabot reads
# back (an MLP model, a model of normal, a fuzzy rule base, a recorded stream
# and its header, run.done).
# Usage: fuzz/run.sh [seconds per target, default 20]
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
-I$root/common/include -I$root/dca/include -I$root/classify/include -I/usr/include/opencv4 \
-I$root/experiment/stream/include -I$root/experiment/stream/src -I$root/robot/include -I$root/robot/io/include \
-I$root/robot/motion/include -I$root/experiment/record/include"
classify="$root/classify/src"
stream="$root/experiment/stream/src"

# Every translation unit once, in parallel: the decoders share three, the
# loader is config/ and the DCA's schema. -c objects carry the fuzzer's
# instrumentation; libFuzzer's main is linked in below.
{
  for f in "$src/arcos_codec.cpp" "$src/arcos_messages.cpp" "$src/lms200.cpp" \
    "$here/client_decoder_fuzz.cpp" "$here/server_decoder_fuzz.cpp" \
    "$here/config_loader_fuzz.cpp" "$config"/*.cpp "$root/dca/src/params.cpp" \
    "$here/mlp_model_fuzz.cpp" "$classify/mlp.cpp" "$classify/mlp_file.cpp" "$classify/mlp_text.cpp" \
    "$here/normal_model_fuzz.cpp" "$classify/normal_model.cpp" \
    "$here/fuzzy_rules_fuzz.cpp" "$classify/fuzzy.cpp" \
    "$here/stream_header_fuzz.cpp" "$stream/cycle_stream.cpp" "$stream/blocks.cpp" \
    "$stream/part_file.cpp" "$root/robot/src/cycle_record.cpp" "$root/robot/src/schedule.cpp" \
    "$here/run_done_fuzz.cpp" "$root/experiment/record/src/run_done_file.cpp"; do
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
clang++ $flags "$(obj "$here/mlp_model_fuzz.cpp")" "$(obj "$classify/mlp.cpp")" \
  "$(obj "$classify/mlp_file.cpp")" "$(obj "$classify/mlp_text.cpp")" -lopencv_ml -lopencv_core \
  -lyaml-cpp -o "$out/mlp_model_fuzz"
clang++ $flags "$(obj "$here/normal_model_fuzz.cpp")" "$(obj "$classify/normal_model.cpp")" \
  "$(obj "$classify/mlp_file.cpp")" "$(obj "$classify/mlp_text.cpp")" -lopencv_ml -lopencv_core \
  -lyaml-cpp -o "$out/normal_model_fuzz"
clang++ $flags "$(obj "$here/fuzzy_rules_fuzz.cpp")" "$(obj "$classify/fuzzy.cpp")" -lfuzzylite \
  -o "$out/fuzzy_rules_fuzz"
clang++ $flags "$(obj "$here/stream_header_fuzz.cpp")" "$(obj "$stream/cycle_stream.cpp")" \
  "$(obj "$stream/blocks.cpp")" "$(obj "$stream/part_file.cpp")" \
  "$(obj "$root/robot/src/cycle_record.cpp")" "$(obj "$root/robot/src/schedule.cpp")" $loader \
  -lyaml-cpp -lfmt \
  -o "$out/stream_header_fuzz"
clang++ $flags "$(obj "$here/run_done_fuzz.cpp")" \
  "$(obj "$root/experiment/record/src/run_done_file.cpp")" -o "$out/run_done_fuzz"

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

# The files read back: a hand-made model and the shipped rule base; a stream
# header (first byte 1: the harness frames it) with no records, and with one.
mkdir -p "$out/corpus_mlp_model" "$out/corpus_fuzzy_rules" "$out/corpus_stream_header" \
  "$out/corpus_normal_model"
cp "$here/seeds/"model*.yml "$out/corpus_mlp_model/"  # with the inputs OpenCV looped on
cp "$here/seeds/"normal_model.yml "$here/seeds/"model_*loop*.yml "$out/corpus_normal_model/"
cp "$root/classify/rules/"*.fll "$out/corpus_fuzzy_rules/"
fields="t_s:f64:s pamp:f64:1 danger:f64:1 safe:f64:1 area_px:f64:px v_mps:f64:m/s \
omega_radps:f64:rad/s dr_x_m:f64:m dr_y_m:f64:m dr_heading_deg:f64:deg true_x_m:f64:m \
true_y_m:f64:m true_heading_deg:f64:deg antigen:u64:id copies:i32:1 behaviour:i32:id reserved:u64:-"
header="source: sim\nscenario: oates2007\nconfig_hash: fnv1a64:0123456789abcdef\nsensors_hash: \n\
experiment_seed: 2007\nmedian: 30\nrun: 0\nseed_world: 1\nseed_behaviour: 2\nseed_dca: 3\n\
period_s: 0.1\nground_truth: true\nrecord_bytes: 128\nfields: $fields\n"
printf "\001$header\000" >"$out/corpus_stream_header/seed_empty"
# one record: t_s 0.1 (0x3fb999999999999a little-endian), the rest 0, copies 2
{ printf "\001$header\000"; printf '\232\231\231\231\231\231\271\077'
  head -c 104 /dev/zero; printf '\002\000\000\000'; head -c 12 /dev/zero; } \
  >"$out/corpus_stream_header/seed_record"
# run.done: a complete run's, as tests/experiment/record/run_done_file_test.cpp has it.
mkdir -p "$out/corpus_run_done"
printf '%s\n' "# a complete run" "cycles: 600" "presentations: 14115" "antigen_types: 74" \
  "collisions: 0" "ground_truth: true" "final_fp_rate: 0.171429" "final_fn_rate: undefined" \
  "seeds: {world: 6424521521763162507, behaviour: 9435049544169420723, dca: 1}" \
  "coverage_area: {visited_cells: 4574, free_cells: 9936, cell_m: 0.03, fraction: 0.460346}" \
  "coverage_types: {presented: 74, outside: 0, model: 1200, anomalous_presented: 4, anomalous: 84}" \
  "files:" "  config.yaml: {bytes: 4833, fnv1a64: 64043b6615dc4bd2}" >"$out/corpus_run_done/seed_run"

# target max_len: each fuzzer in the background, then every status checked.
fuzz() {
  echo "fuzz: $1 for ${seconds}s"
  # A fixed seed, so CI replays the same search; an input that takes 30 s is a hang.
  "$out/$1_fuzz" -seed=2007 -timeout=30 -max_total_time="$seconds" -max_len="$2" -print_final_stats=1 \
    -artifact_prefix="$out/" "$out/corpus_$1" 2>"$out/$1.log"
}
fuzz client_decoder 1024 &
client=$!
fuzz server_decoder 1024 &
server=$!
fuzz config_loader 8192 &
loader_pid=$!
fuzz mlp_model 8192 &
mlp=$!
fuzz normal_model 8192 &
normal=$!
fuzz fuzzy_rules 8192 &
fuzzy=$!
fuzz stream_header 8192 &
stream_pid=$!
fuzz run_done 8192 &
done_pid=$!
failed=0
for t in client_decoder:$client server_decoder:$server config_loader:$loader_pid \
  mlp_model:$mlp normal_model:$normal fuzzy_rules:$fuzzy stream_header:$stream_pid \
  run_done:$done_pid; do
  name=${t%%:*}
  if wait "${t##*:}"; then
    grep -E "stat::number_of_executed_units|^Done [0-9]+ runs" "$out/$name.log" | head -2 | sed "s/^/$name: /"
  else
    echo "fuzz: $name FAILED"
    tail -40 "$out/$name.log"
    failed=1
  fi
done
exit "$failed"
