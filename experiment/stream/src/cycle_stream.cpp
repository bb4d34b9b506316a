// stream.bin (version 2): a checked text header, then fixed-size
// little-endian records in checked blocks (experiment/stream/STREAM-FORMAT.md).
#include "dcabot/stream/cycle_stream.hpp"

#include <fmt/format.h>

#include <cmath>
#include <optional>

#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/common/hash.hpp"
#include "dcabot/common/schema_lines.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/robot/behaviours.hpp"
#include "dcabot/stream/blocks.hpp"
#include "dcabot/stream/part_file.hpp"
#include "stream_binary.hpp"
#include "stream_header.hpp"

namespace dcabot::experiment {

std::size_t stream_record_bytes(const StreamHeader& h) {
  return h.estimate ? kStreamEstimateRecordBytes : kStreamRecordBytes;
}

StreamRecord stream_record(const robot::CycleRecord& r, const config::Pose2& true_pose) {
  return {r.t_s,
          r.pamp,
          r.danger,
          r.safe,
          r.area_px,
          r.v_mps,
          r.omega_radps,
          r.x_m,
          r.y_m,
          r.heading_deg,
          true_pose.x_m,
          true_pose.y_m,
          true_pose.heading_deg,
          r.antigen,
          r.copies,
          static_cast<std::int32_t>(r.behaviour),
          0,
          r.est_x_m,
          r.est_y_m,
          r.est_heading_deg};
}

robot::CycleRecord stream_cycle(const StreamRecord& s, std::uint64_t cycle,
                                const config::RobotSpec& robot) {
  robot::CycleRecord r = robot::cycle_record(
      robot, {.cycle = cycle,
              .t_s = s.t_s,
              .area_px = s.area_px,
              .danger = s.danger,
              .safe = s.safe,
              .v_mps = s.v_mps,
              .omega_radps = s.omega_radps,
              .dead_reckoned = {s.dr_x_m, s.dr_y_m, s.dr_heading_deg},
              .believed = {s.est_x_m, s.est_y_m, s.est_heading_deg},
              .normal_error = 0,
              .recorded_pamp = robot.pamp.source == config::PampSource::normal_model
                                   ? std::optional(s.pamp)
                                   : std::nullopt});
  r.behaviour = static_cast<robot::BehaviourId>(s.behaviour);
  return r;
}

namespace {

constexpr std::string_view kMagic{"DCASTRM\n", 8};

/// Name, type and unit of each record field, in file order (the header's `fields:`).
constexpr const char* kFields =
    "t_s:f64:s pamp:f64:1 danger:f64:1 safe:f64:1 area_px:f64:px v_mps:f64:m/s "
    "omega_radps:f64:rad/s dr_x_m:f64:m dr_y_m:f64:m dr_heading_deg:f64:deg true_x_m:f64:m "
    "true_y_m:f64:m true_heading_deg:f64:deg antigen:u64:id copies:i32:1 behaviour:i32:id "
    "reserved:u64:-";
constexpr const char* kEstimateFields = " est_x_m:f64:m est_y_m:f64:m est_heading_deg:f64:deg";

}  // namespace

std::string stream_fields_text(const StreamHeader& h) {
  return std::string(kFields) + (h.estimate ? kEstimateFields : "");
}

namespace {

std::string header_text(StreamHeader h) {
  schema::LineWriter out;
  visit(out, h);
  return out.text;
}

StreamHeader parse_header(const HeaderFields& f) {
  StreamHeader h;
  schema::LineReader in(f);
  visit(in, h);
  return h;
}

void put_record(std::string& out, const StreamRecord& r, bool estimate) {
  for (double v : {r.t_s, r.pamp, r.danger, r.safe, r.area_px, r.v_mps, r.omega_radps, r.dr_x_m,
                   r.dr_y_m, r.dr_heading_deg, r.true_x_m, r.true_y_m, r.true_heading_deg})
    binary::put_f64(out, v);
  binary::put_u64(out, r.antigen);
  binary::put_i32(out, r.copies);
  binary::put_i32(out, r.behaviour);
  binary::put_u64(out, r.reserved);
  if (estimate)
    for (double v : {r.est_x_m, r.est_y_m, r.est_heading_deg}) binary::put_f64(out, v);
}

StreamRecord get_record(binary::Reader& in, bool estimate) {
  StreamRecord r;
  for (double* v :
       {&r.t_s, &r.pamp, &r.danger, &r.safe, &r.area_px, &r.v_mps, &r.omega_radps, &r.dr_x_m,
        &r.dr_y_m, &r.dr_heading_deg, &r.true_x_m, &r.true_y_m, &r.true_heading_deg})
    *v = in.f64();
  r.antigen = in.u64();
  r.copies = in.i32();
  r.behaviour = in.i32();
  r.reserved = in.u64();
  if (estimate) {
    r.est_x_m = in.f64();
    r.est_y_m = in.f64();
    r.est_heading_deg = in.f64();
  } else {
    r.est_x_m = r.dr_x_m;
    r.est_y_m = r.dr_y_m;
    r.est_heading_deg = r.dr_heading_deg;
  }
  return r;
}

/// What is wrong with a record's values, or nothing. Bounds are physical
/// (generous): a damaged or forged record must not reach the DCA.
std::optional<std::string> record_problem(const StreamRecord& r, double previous_t_s) {
  struct Field {
    const char* name;
    double value, lo, hi;
  };
  const Field fields[] = {{"t_s", r.t_s, 0, 1e7},
                          {"pamp", r.pamp, 0, 100},
                          {"danger", r.danger, 0, 100},
                          {"safe", r.safe, 0, 100},
                          {"area_px", r.area_px, 0, 1e8},
                          {"v_mps", r.v_mps, -10, 10},
                          {"omega_radps", r.omega_radps, -100, 100},
                          {"dr_x_m", r.dr_x_m, -1e4, 1e4},
                          {"dr_y_m", r.dr_y_m, -1e4, 1e4},
                          {"dr_heading_deg", r.dr_heading_deg, 0, 360},
                          {"true_x_m", r.true_x_m, -1e4, 1e4},
                          {"true_y_m", r.true_y_m, -1e4, 1e4},
                          {"true_heading_deg", r.true_heading_deg, -1e9, 1e9},
                          {"est_x_m", r.est_x_m, -1e4, 1e4},
                          {"est_y_m", r.est_y_m, -1e4, 1e4},
                          {"est_heading_deg", r.est_heading_deg, 0, 360}};
  for (const Field& f : fields)
    if (!(f.value >= f.lo && f.value <= f.hi))  // NaN fails both
      return fmt::format("{} = {}: expected {}..{}", f.name, f.value, f.lo, f.hi);
  if (r.dr_heading_deg == 360) return std::string("dr_heading_deg = 360: expected [0, 360)");
  if (r.est_heading_deg == 360) return std::string("est_heading_deg = 360: expected [0, 360)");
  if (r.t_s < previous_t_s)
    return fmt::format("t_s = {} is before the previous record's {}", r.t_s, previous_t_s);
  if (r.copies < 2 || r.copies > 102)
    return fmt::format("copies = {}: equation 2 gives 2..102", r.copies);
  if (r.behaviour < 0 || r.behaviour > static_cast<int>(robot::kLastBehaviour))
    return fmt::format("behaviour = {}: not a known behaviour (0..{})", r.behaviour,
                       static_cast<int>(robot::kLastBehaviour));
  if (r.reserved != 0) return std::string("reserved field is not zero");
  return std::nullopt;
}

}  // namespace

struct CycleStreamWriter::Impl {
  Impl(const std::filesystem::path& file, const StreamHeader& header)
      : part(file),
        blocks(part, kMagic, kStreamVersion, header_text(header)),
        estimate(header.estimate) {}
  PartFile part;
  BlockWriter blocks;
  bool estimate;
  std::string record;
};

CycleStreamWriter::CycleStreamWriter(const std::filesystem::path& file, const StreamHeader& header)
    : impl_(std::make_unique<Impl>(file, header)) {}
CycleStreamWriter::~CycleStreamWriter() = default;

void CycleStreamWriter::add(const StreamRecord& r) {
  impl_->record.clear();
  put_record(impl_->record, r, impl_->estimate);
  impl_->blocks.add(impl_->record);
}

void CycleStreamWriter::flush() { impl_->blocks.flush(); }

void CycleStreamWriter::finish(int collisions) {
  impl_->blocks.finish(fmt::format("collisions: {}\n", collisions));
  impl_->part.commit();
}

void CycleStreamWriter::abandon() {
  impl_->blocks.flush();
  impl_->part.commit();
}

struct CycleStreamReader::Impl {
  Impl(const std::filesystem::path& file, bool partial)
      : blocks(file, kMagic, kStreamVersion, partial),
        header(parse_header(HeaderFields(blocks.header_text(), file.string()))),
        bytes(stream_record_bytes(header)) {}

  bool next(StreamRecord& out) {
    while (index >= block.count) {
      if (!blocks.next(block)) {
        if (blocks.complete()) read_trailer();
        return false;
      }
      if (block.payload.size() != std::size_t{block.count} * bytes)
        blocks.fail(block.offset,
                    fmt::format("block size is not its record count x {} bytes", bytes));
      index = 0;
    }
    const std::uint64_t offset = block.offset + 16 + index * bytes;
    binary::Reader in(std::string_view(block.payload).substr(index * bytes, bytes), blocks.name());
    out = get_record(in, header.estimate);
    if (const auto problem = record_problem(out, previous_t_s))
      blocks.fail(offset, fmt::format("record {}: {}", block.first_index + index, *problem));
    previous_t_s = out.t_s;
    ++index;
    ++read;
    return true;
  }

  void read_trailer() {
    const HeaderFields trailer(blocks.trailer(), blocks.name());
    header.collisions = trailer.index("collisions");
  }

  BlockReader blocks;
  StreamHeader header;
  std::size_t bytes;  ///< per record
  Block block;
  std::uint64_t index{0};
  std::uint64_t read{0};
  double previous_t_s{0};
};

CycleStreamReader::CycleStreamReader(const std::filesystem::path& file, bool partial)
    : impl_(std::make_unique<Impl>(file, partial)) {}
CycleStreamReader::~CycleStreamReader() = default;
const StreamHeader& CycleStreamReader::header() const { return impl_->header; }
bool CycleStreamReader::next(StreamRecord& record) { return impl_->next(record); }
bool CycleStreamReader::complete() const { return impl_->blocks.complete(); }
std::uint64_t CycleStreamReader::records_read() const { return impl_->read; }

CycleStream read_cycle_stream(const std::filesystem::path& file, bool partial) {
  CycleStreamReader reader(file, partial);
  CycleStream stream;
  StreamRecord r;
  while (reader.next(r)) stream.records.push_back(r);
  stream.header = reader.header();
  stream.complete = reader.complete();
  return stream;
}

void write_cycle_stream(const std::filesystem::path& file, const CycleStream& stream,
                        std::size_t block_records) {
  CycleStreamWriter writer(file, stream.header);
  for (std::size_t k = 0; k < stream.records.size(); ++k) {
    writer.add(stream.records[k]);
    if ((k + 1) % block_records == 0) writer.flush();
  }
  writer.finish(stream.header.collisions);
}

std::string stream_config_hash(const config::Config& config, ReplayLevel level) {
  // The schema's replay levels say which keys the level lets a replay vary.
  const auto varies =
      level == ReplayLevel::sensors ? schema::Replay::sensors : schema::Replay::stream;
  return fmt::format("fnv1a64:{:016x}", fnv1a64(config::replay_text(config, varies)));
}

}  // namespace dcabot::experiment
