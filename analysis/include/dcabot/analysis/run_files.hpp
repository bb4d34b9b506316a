#pragma once
// The per-run files the runner writes and analysis reads: presentations.csv
// and trajectory.csv. Readers reject malformed files with an InputError that
// names the file and line. The recorder writes them a row at a time.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace dcabot::analysis {

inline constexpr std::string_view kPresentationsHeader = "t_s,cell,antigen,context,true_antigen";
inline constexpr std::string_view kTrajectoryHeader =
    "t_s,true_x_m,true_y_m,true_heading_deg,dr_x_m,dr_y_m,dr_heading_deg";
/// The header of a run whose localiser is not dead reckoning: its believed pose added.
inline constexpr std::string_view kTrajectoryEstimateHeader =
    "t_s,true_x_m,true_y_m,true_heading_deg,dr_x_m,dr_y_m,dr_heading_deg,est_x_m,est_y_m,"
    "est_heading_deg";

/// One presented antigen copy, in presentation order.
struct PresentationRecord {
  double t_s{0};                  ///< time of the cycle in which the cell migrated, s
  int cell{0};                    ///< presenting cell's index; -1 for a non-DCA classifier
  std::uint64_t antigen{0};       ///< the robot's (dead-reckoned) antigen
  int context{0};                 ///< 1 mature, 0 semi-mature
  std::uint64_t true_antigen{0};  ///< antigen of the true pose when the copy entered
};

/// A believed pose (robot.localisation), pen frame.
struct EstimatedPose {
  double x_m{0}, y_m{0}, heading_deg{0};
};

/// True and dead-reckoned pose at one time, and the localiser's when it is not dead reckoning.
struct TrajectoryRecord {
  double t_s{0};
  double true_x_m{0}, true_y_m{0}, true_heading_deg{0};
  double dr_x_m{0}, dr_y_m{0}, dr_heading_deg{0};
  std::optional<EstimatedPose> estimate{};  ///< the est_* columns
};

/// Rows in file order; t_s must not decrease, context must be 0 or 1.
std::vector<PresentationRecord> parse_presentations(std::string_view text, const std::string& name);
std::vector<PresentationRecord> read_presentations(const std::filesystem::path& file);
/// The same checks, one row at a time (memory of one line, whatever the file's length).
void for_each_presentation(const std::filesystem::path& file,
                           const std::function<void(const PresentationRecord&)>& each);
/// One row of presentations.csv, with its newline.
void append_presentation_row(std::string& out, const PresentationRecord& record);
/// The header line and every row.
std::string presentation_records_csv(std::span<const PresentationRecord> records);

/// Rows in file order; t_s must not decrease. Either header (with or without est_*).
std::vector<TrajectoryRecord> parse_trajectory(std::string_view text, const std::string& name);
std::vector<TrajectoryRecord> read_trajectory(const std::filesystem::path& file);
/// One row of trajectory.csv, with its newline (and est_* when the record has an estimate).
void append_trajectory_row(std::string& out, const TrajectoryRecord& record);
std::string trajectory_csv(std::span<const TrajectoryRecord> records);

}  // namespace dcabot::analysis
