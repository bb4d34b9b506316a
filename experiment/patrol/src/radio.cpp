#include "dcabot/patrol/radio.hpp"

#include <cmath>

#include "dcabot/common/files.hpp"

namespace dcabot::patrol {
namespace {

/// The radio.csv second holding a copy sent at t_s: (s - 1, s] -> s, and t <= 0 -> 1.
std::uint64_t second_of(double t_s) {
  const double s = std::ceil(t_s - kTimeSlack_s);
  return s < 1.0 ? 1 : static_cast<std::uint64_t>(s);
}

}  // namespace

RadioCounts& RadioCounts::operator+=(const RadioCounts& other) {
  sent += other.sent;
  lost += other.lost;
  out_of_range += other.out_of_range;
  delivered += other.delivered;
  bytes += other.bytes;
  return *this;
}

Radio::Radio(const config::RadioSpec& spec, std::uint64_t seed) : spec_(spec), rng_(seed) {}

Fate Radio::send(double t_s, const Position& from, const Position& to, std::size_t bytes) {
  const double dx_m = to.x_m - from.x_m;
  const double dy_m = to.y_m - from.y_m;
  // Squares, not hypot: plain IEEE arithmetic, the same on every libm.
  Fate fate = Fate::delivered;
  if (dx_m * dx_m + dy_m * dy_m > spec_.range_m * spec_.range_m)
    fate = Fate::out_of_range;
  else if (rng_.uniform01() < spec_.loss)
    fate = Fate::lost;
  RadioCounts copy;
  copy.sent = 1;
  copy.bytes = bytes;
  copy.delivered = fate == Fate::delivered ? 1 : 0;
  copy.lost = fate == Fate::lost ? 1 : 0;
  copy.out_of_range = fate == Fate::out_of_range ? 1 : 0;
  totals_ += copy;
  row_at(t_s).counts += copy;
  return fate;
}

void Radio::cover(double t_s) { row_at(t_s); }

RadioRow& Radio::row_at(double t_s) {
  const std::uint64_t second = second_of(t_s);
  while (rows_.size() < second) rows_.push_back({rows_.size() + 1, {}});
  return rows_[second - 1];
}

std::string radio_csv_header() { return "t_s,sent,lost,out_of_range,delivered,bytes\n"; }

std::string radio_csv_line(const RadioRow& row) {
  const RadioCounts& c = row.counts;
  std::string line = std::to_string(row.second);
  for (std::uint64_t value : {c.sent, c.lost, c.out_of_range, c.delivered, c.bytes})
    line += ',' + std::to_string(value);
  return line + '\n';
}

std::string radio_csv(const std::vector<RadioRow>& rows) {
  std::string text = radio_csv_header();
  for (const RadioRow& row : rows) text += radio_csv_line(row);
  return text;
}

void write_radio_csv(const std::filesystem::path& path, const std::vector<RadioRow>& rows) {
  write_file_atomic(path, radio_csv(rows));
}

}  // namespace dcabot::patrol
