#pragma once
// localisation.csv and the error figures run.done gives: how far the believed
// pose (robot.localisation) and the dead-reckoned one are from the truth.
// Written only when a localiser other than dead reckoning runs and the frames
// carry ground truth (a dead-reckoning run's files stay as they were).
#include <cstdint>
#include <filesystem>
#include <string>

#include "dcabot/config/scenario.hpp"
#include "dcabot/record/run_done_file.hpp"
#include "dcabot/robot/controller.hpp"
#include "dcabot/stream/part_file.hpp"

namespace dcabot::experiment {

inline constexpr const char* kLocalisationFile = "localisation.csv";
inline constexpr const char* kLocalisationHeader =
    "t_s,error_m,heading_error_deg,rmse_m,dr_error_m,dr_heading_error_deg";

/// Errors of one pose against the truth over every cycle of a run.
struct PoseErrors {
  std::uint64_t cycles{0};
  double position_rmse_m{0};
  double position_max_m{0};
  double heading_rmse_deg{0};
  double final_position_m{0};
  double final_heading_deg{0};  ///< signed, (-180, 180]
};

/// The believed pose's errors and the dead-reckoned pose's, side by side.
struct LocalisationErrors {
  PoseErrors estimate;
  PoseErrors dead_reckoning;
};

/// Signed heading difference a - b, degrees, wrapped into (-180, 180].
double heading_error_deg(double a_deg, double b_deg);

/// Accumulates squared errors per cycle (exact sums of doubles, in cycle order).
class PoseErrorSum {
 public:
  void add(double position_m, double heading_deg);
  PoseErrors result() const;
  double rmse_m() const;

 private:
  std::uint64_t n_{0};
  double sum_sq_m_{0}, sum_sq_deg_{0}, max_m_{0}, last_m_{0}, last_deg_{0};
};

class LocalisationLog {
 public:
  /// Opens dir/localisation.csv as NAME.part with its header.
  explicit LocalisationLog(const std::filesystem::path& dir);
  /// One cycle: the truth and the record's believed and dead-reckoned poses;
  /// a row at the first cycle of each whole second.
  void cycle(const config::Pose2& truth, const robot::CycleRecord& record);
  void flush() { file_.flush(); }
  void commit() { file_.commit(); }
  LocalisationErrors errors() const { return {estimate_.result(), dead_reckoning_.result()}; }

 private:
  PartFile file_;
  PoseErrorSum estimate_, dead_reckoning_;
  double next_row_s_{1.0};
  std::string row_;
};

/// run.done's localisation_method and errors (run_done_file.hpp).
DoneLocalisationErrors done_localisation(const char* method, const LocalisationErrors& errors);
/// Their lines ("localisation_method: mcl", "localisation: {...}", "dead_reckoning: {...}").
std::string localisation_done_lines(const char* method, const LocalisationErrors& errors);

}  // namespace dcabot::experiment
