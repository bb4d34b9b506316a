#include "dcabot/analysis/run_files.hpp"

#include <fstream>
#include <limits>

#include "csv.hpp"
#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"

namespace dcabot::analysis {
namespace {

void check_time_order(const csv::Reader& reader, double t_s, double& last_t_s) {
  if (t_s < last_t_s) {
    reader.fail("t_s " + format_double(t_s) + " is before the previous row's " +
                format_double(last_t_s));
  }
  last_t_s = t_s;
}

std::string file_text(const std::filesystem::path& file) {
  if (!std::filesystem::is_regular_file(file)) throw InputError(file.string() + ": no such file");
  return read_file(file);
}

PresentationRecord presentation_of(const csv::Reader& reader, double& last_t_s) {
  PresentationRecord r;
  r.t_s = reader.number(0);
  check_time_order(reader, r.t_s, last_t_s);
  const std::int64_t cell = reader.signed_int(1);  // -1: a non-DCA classifier's (no cell)
  if (cell < -1 || cell > std::numeric_limits<int>::max())
    reader.fail("column 2: cell must be -1 or a cell index, got " + std::to_string(cell));
  r.cell = static_cast<int>(cell);
  r.antigen = reader.unsigned_int(2);
  const std::uint64_t context = reader.unsigned_int(3);
  if (context > 1) reader.fail("column 4: context must be 0 or 1, got " + std::to_string(context));
  r.context = static_cast<int>(context);
  r.true_antigen = reader.unsigned_int(4);
  return r;
}

}  // namespace

std::vector<PresentationRecord> parse_presentations(std::string_view text,
                                                    const std::string& name) {
  csv::Reader reader(text, name, kPresentationsHeader);
  std::vector<PresentationRecord> out;
  double last_t_s = -1e300;
  while (reader.next()) out.push_back(presentation_of(reader, last_t_s));
  return out;
}

std::vector<PresentationRecord> read_presentations(const std::filesystem::path& file) {
  return parse_presentations(file_text(file), file.string());
}

void for_each_presentation(const std::filesystem::path& file,
                           const std::function<void(const PresentationRecord&)>& each) {
  if (!std::filesystem::is_regular_file(file)) throw InputError(file.string() + ": no such file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot read");
  csv::Reader reader(in, file.string(), kPresentationsHeader);
  double last_t_s = -1e300;
  while (reader.next()) each(presentation_of(reader, last_t_s));
}

void append_presentation_row(std::string& out, const PresentationRecord& r) {
  out += format_double(r.t_s);
  out += ',';
  out += std::to_string(r.cell);
  out += ',';
  out += std::to_string(r.antigen);
  out += ',';
  out += std::to_string(r.context);
  out += ',';
  out += std::to_string(r.true_antigen);
  out += '\n';
}

std::string presentation_records_csv(std::span<const PresentationRecord> records) {
  std::string out(kPresentationsHeader);
  out += '\n';
  for (const auto& r : records) append_presentation_row(out, r);
  return out;
}

std::vector<TrajectoryRecord> parse_trajectory(std::string_view text, const std::string& name) {
  const bool estimate =
      text.substr(0, kTrajectoryEstimateHeader.size()) == kTrajectoryEstimateHeader &&
      text.size() > kTrajectoryEstimateHeader.size() &&
      (text[kTrajectoryEstimateHeader.size()] == '\n' ||
       text[kTrajectoryEstimateHeader.size()] == '\r');
  csv::Reader reader(text, name, estimate ? kTrajectoryEstimateHeader : kTrajectoryHeader);
  std::vector<TrajectoryRecord> out;
  double last_t_s = -1e300;
  while (reader.next()) {
    TrajectoryRecord r;
    r.t_s = reader.number(0);
    check_time_order(reader, r.t_s, last_t_s);
    r.true_x_m = reader.number(1);
    r.true_y_m = reader.number(2);
    r.true_heading_deg = reader.number(3);
    r.dr_x_m = reader.number(4);
    r.dr_y_m = reader.number(5);
    r.dr_heading_deg = reader.number(6);
    if (estimate) r.estimate = EstimatedPose{reader.number(7), reader.number(8), reader.number(9)};
    out.push_back(r);
  }
  return out;
}

std::vector<TrajectoryRecord> read_trajectory(const std::filesystem::path& file) {
  return parse_trajectory(file_text(file), file.string());
}

void append_trajectory_row(std::string& out, const TrajectoryRecord& r) {
  bool first = true;
  for (double v :
       {r.t_s, r.true_x_m, r.true_y_m, r.true_heading_deg, r.dr_x_m, r.dr_y_m, r.dr_heading_deg}) {
    if (!first) out += ',';
    out += format_double(v);
    first = false;
  }
  if (r.estimate)
    for (double v : {r.estimate->x_m, r.estimate->y_m, r.estimate->heading_deg}) {
      out += ',';
      out += format_double(v);
    }
  out += '\n';
}

std::string trajectory_csv(std::span<const TrajectoryRecord> records) {
  const bool estimate = !records.empty() && records.front().estimate.has_value();
  std::string out(estimate ? kTrajectoryEstimateHeader : kTrajectoryHeader);
  out += '\n';
  for (const auto& r : records) append_trajectory_row(out, r);
  return out;
}

}  // namespace dcabot::analysis
