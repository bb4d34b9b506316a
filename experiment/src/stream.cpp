// stream.bin: versioned magic, a text header of key: value lines, then
// fixed-size little-endian records (experiment/STREAM-FORMAT.md).
#include "dcabot/experiment/stream.hpp"

#include <fmt/format.h>

#include <charconv>
#include <map>

#include "dcabot/common/files.hpp"
#include "dcabot/common/hash.hpp"
#include "dcabot/config/load.hpp"
#include "stream_binary.hpp"
#include "stream_header.hpp"

namespace dcabot::experiment {

namespace {

constexpr std::string_view kMagic{"DCASTRM\n", 8};

/// Name, type and unit of each record field, in file order (the header's `fields:`).
constexpr const char* kFields =
    "t_s:f64:s pamp:f64:1 danger:f64:1 safe:f64:1 area_px:f64:px v_mps:f64:m/s "
    "omega_radps:f64:rad/s dr_x_m:f64:m dr_y_m:f64:m dr_heading_deg:f64:deg true_x_m:f64:m "
    "true_y_m:f64:m true_heading_deg:f64:deg antigen:u64:id copies:i32:1 behaviour:i32:id "
    "reserved:u64:-";

std::string header_text(const StreamHeader& h) {
  return fmt::format(
      "source: {}\nscenario: {}\nconfig_hash: {}\nsensors_hash: {}\nexperiment_seed: {}\n"
      "median: {}\nrun: {}\nseed_world: {}\nseed_behaviour: {}\nseed_dca: {}\nperiod_s: {}\n"
      "ground_truth: {}\ncollisions: {}\nfields: {}\n",
      h.source, h.scenario, h.config_hash, h.sensors_hash, h.experiment_seed, h.key.median,
      h.key.run, h.seeds.world, h.seeds.behaviour, h.seeds.dca, format_double(h.period_s),
      h.ground_truth ? "true" : "false", h.collisions, kFields);
}

StreamHeader parse_header(const HeaderFields& f) {
  StreamHeader h;
  h.source = f.text("source");
  h.scenario = f.text("scenario");
  h.config_hash = f.text("config_hash");
  h.sensors_hash = f.text("sensors_hash");
  h.experiment_seed = f.u64("experiment_seed");
  h.key.median = static_cast<int>(f.u64("median"));
  h.key.run = static_cast<int>(f.u64("run"));
  h.seeds = {f.u64("seed_world"), f.u64("seed_behaviour"), f.u64("seed_dca")};
  h.period_s = f.f64("period_s");
  h.ground_truth = f.text("ground_truth") == "true";
  h.collisions = static_cast<int>(f.u64("collisions"));
  if (f.text("fields") != kFields) f.fail("fields: not the version 1 record layout");
  return h;
}

void put_record(std::string& out, const StreamRecord& r) {
  for (double v : {r.t_s, r.pamp, r.danger, r.safe, r.area_px, r.v_mps, r.omega_radps, r.dr_x_m,
                   r.dr_y_m, r.dr_heading_deg, r.true_x_m, r.true_y_m, r.true_heading_deg})
    binary::put_f64(out, v);
  binary::put_u64(out, r.antigen);
  binary::put_i32(out, r.copies);
  binary::put_i32(out, r.behaviour);
  binary::put_u64(out, r.reserved);
}

StreamRecord get_record(binary::Reader& in) {
  StreamRecord r;
  for (double* v :
       {&r.t_s, &r.pamp, &r.danger, &r.safe, &r.area_px, &r.v_mps, &r.omega_radps, &r.dr_x_m,
        &r.dr_y_m, &r.dr_heading_deg, &r.true_x_m, &r.true_y_m, &r.true_heading_deg})
    *v = in.f64();
  r.antigen = in.u64();
  r.copies = in.i32();
  r.behaviour = in.i32();
  r.reserved = in.u64();
  return r;
}

}  // namespace

std::string encode_stream(const Stream& stream) {
  const std::string header = header_text(stream.header);
  std::string out(kMagic);
  binary::put_u32(out, kStreamVersion);
  binary::put_u32(out, static_cast<std::uint32_t>(header.size()));
  out += header;
  binary::put_u32(out, static_cast<std::uint32_t>(kStreamRecordBytes));
  binary::put_u64(out, stream.records.size());
  out.reserve(out.size() + stream.records.size() * kStreamRecordBytes);
  for (const StreamRecord& r : stream.records) put_record(out, r);
  return out;
}

Stream decode_stream(std::string_view bytes, const std::string& name) {
  binary::Reader in(bytes, name);
  if (in.bytes(kMagic.size()) != kMagic) in.fail("not a dcabot stream (bad magic)");
  if (const auto version = in.u32(); version != kStreamVersion)
    in.fail(
        fmt::format("stream version {} (this dcabot reads version {})", version, kStreamVersion));
  Stream stream;
  const std::uint32_t header_bytes = in.u32();
  stream.header = parse_header(HeaderFields(in.bytes(header_bytes), name));
  if (in.u32() != kStreamRecordBytes) in.fail("record size is not 128 bytes");
  const std::uint64_t count = in.u64();
  if (in.remaining() != count * kStreamRecordBytes)
    in.fail(fmt::format("{} records announced, {} bytes follow", count, in.remaining()));
  stream.records.reserve(count);
  for (std::uint64_t i = 0; i < count; ++i) stream.records.push_back(get_record(in));
  return stream;
}

Stream read_stream(const std::filesystem::path& file) {
  if (!std::filesystem::is_regular_file(file))
    throw InputError(file.string() + ": no such stream (was the run made by an older dcabot?)");
  return decode_stream(read_file(file), file.string());
}

std::string stream_config_hash(const config::Config& config, ReplayLevel level) {
  config::Config c = config;
  c.dca = {};
  c.analysis = {};
  c.sweep = {};
  c.experiment.medians = {};
  c.experiment.runs_per_median = 0;
  c.experiment.output = {};
  c.robot.antigen = {};
  c.robot.vision.pamp_scale = config::VisionSpec{}.pamp_scale;
  if (level == ReplayLevel::sensors) {
    c.robot.vision = {};
    c.robot.signals = {};
  }
  return fmt::format("fnv1a64:{:016x}", fnv1a64(config::to_yaml(c)));
}

}  // namespace dcabot::experiment
