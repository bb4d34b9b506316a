#pragma once
// The radio between a fleet's robots (patrol.radio): range, loss and latency,
// and the count of every message per recipient.
//
// A message's fate is decided when it is sent, once per recipient:
//   - out of range: sender and recipient farther apart than range_m (their
//     positions at sending time): nothing arrives, and no loss draw is made;
//   - otherwise one draw u = uniform01() from the radio's own generator, made
//     whatever `loss` is (0 and 1 included): lost iff u < loss. So loss 0 loses
//     nothing and loss 1 everything, and runs at two loss values use the same
//     draws (a copy lost at loss p is lost at every loss above p);
//   - otherwise delivered: it arrives at the first cycle whose time is
//     >= sent + latency_s - 1e-9, and never in the cycle it was sent.
// Every copy is counted as sent, and as exactly one of lost, out_of_range and
// delivered (so delivered includes copies still in flight when a run ends).
//
// Size model (bytes per copy, counted for every copy sent, whatever its fate):
//   a presentation: 24 (antigen type 8, time 8, k as a float 4, cell and context 4);
//   an MCAV table: 16 header (sender 4, sequence 4, time 8) + 20 per antigen
//   type (type 8, presentations 4, mature 4, k_sum as a float 4).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "dcabot/common/rng.hpp"
#include "dcabot/config/patrol_spec.hpp"

namespace dcabot::patrol {

inline constexpr std::size_t kPresentationBytes = 24;
inline constexpr std::size_t kMcavHeaderBytes = 16;
inline constexpr std::size_t kMcavEntryBytes = 20;

/// Slack on times compared (cycle times are sums of a period that is not exact in binary).
inline constexpr double kTimeSlack_s = 1e-9;

/// A robot's true position in the pen frame.
struct Position {
  double x_m{0};
  double y_m{0};
};

/// Counts per message copy (one per recipient).
struct RadioCounts {
  std::uint64_t sent{0};
  std::uint64_t lost{0};          ///< lost to the loss draw
  std::uint64_t out_of_range{0};  ///< recipient farther than range_m at sending time
  std::uint64_t delivered{0};     ///< will arrive (or has) after latency_s
  std::uint64_t bytes{0};         ///< of every copy sent (size model above)
  RadioCounts& operator+=(const RadioCounts& other);
  bool operator==(const RadioCounts&) const = default;
};

/// One row of radio.csv: the copies sent in (second - 1, second] (row 1 also
/// holds those sent at t <= 0).
struct RadioRow {
  std::uint64_t second{0};
  RadioCounts counts;
  bool operator==(const RadioRow&) const = default;
};

/// What became of one copy.
enum class Fate { delivered, lost, out_of_range };

class Radio {
 public:
  /// `seed`: the run's derive_seed(run seed, "radio").
  Radio(const config::RadioSpec& spec, std::uint64_t seed);

  /// Decides and counts one copy of `bytes` bytes sent at t_s from `from` to `to`.
  Fate send(double t_s, const Position& from, const Position& to, std::size_t bytes);
  /// The time from which a copy sent at sent_s may be delivered (latency applied).
  double due_s(double sent_s) const { return sent_s + spec_.latency_s - kTimeSlack_s; }
  /// Extends the per-second rows to cover a cycle at t_s (rows of zeros where nothing was sent).
  void cover(double t_s);

  const RadioCounts& totals() const { return totals_; }
  /// One row per whole second of run time so far, from second 1; the last may be partial.
  const std::vector<RadioRow>& rows() const { return rows_; }

 private:
  RadioRow& row_at(double t_s);

  config::RadioSpec spec_;
  Rng rng_;
  RadioCounts totals_;
  std::vector<RadioRow> rows_;
};

/// radio.csv: `t_s,sent,lost,out_of_range,delivered,bytes`, a line per row.
std::string radio_csv_header();
std::string radio_csv_line(const RadioRow& row);
std::string radio_csv(const std::vector<RadioRow>& rows);
/// Writes radio_csv(rows) to `path` whole or not at all (write_file_atomic).
void write_radio_csv(const std::filesystem::path& path, const std::vector<RadioRow>& rows);

}  // namespace dcabot::patrol
