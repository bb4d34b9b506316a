#include "dcabot/record/localisation_log.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "dcabot/common/files.hpp"

namespace dcabot::experiment {

double heading_error_deg(double a_deg, double b_deg) {
  double d = std::remainder(a_deg - b_deg, 360.0);
  if (d <= -180.0) d += 360.0;
  return d;
}

void PoseErrorSum::add(double position_m, double heading_deg) {
  ++n_;
  sum_sq_m_ += position_m * position_m;
  sum_sq_deg_ += heading_deg * heading_deg;
  max_m_ = std::max(max_m_, position_m);
  last_m_ = position_m;
  last_deg_ = heading_deg;
}

double PoseErrorSum::rmse_m() const {
  return n_ == 0 ? 0.0 : std::sqrt(sum_sq_m_ / static_cast<double>(n_));
}

PoseErrors PoseErrorSum::result() const {
  PoseErrors e;
  e.cycles = n_;
  if (n_ == 0) return e;
  e.position_rmse_m = rmse_m();
  e.position_max_m = max_m_;
  e.heading_rmse_deg = std::sqrt(sum_sq_deg_ / static_cast<double>(n_));
  e.final_position_m = last_m_;
  e.final_heading_deg = last_deg_;
  return e;
}

LocalisationLog::LocalisationLog(const std::filesystem::path& dir)
    : file_(dir / kLocalisationFile) {
  file_.append(std::string(kLocalisationHeader) + "\n");
}

void LocalisationLog::cycle(const config::Pose2& truth, const robot::CycleRecord& r) {
  const double error_m = std::hypot(r.est_x_m - truth.x_m, r.est_y_m - truth.y_m);
  const double heading_deg = heading_error_deg(r.est_heading_deg, truth.heading_deg);
  const double dr_error_m = std::hypot(r.x_m - truth.x_m, r.y_m - truth.y_m);
  const double dr_heading_deg = heading_error_deg(r.heading_deg, truth.heading_deg);
  estimate_.add(error_m, heading_deg);
  dead_reckoning_.add(dr_error_m, dr_heading_deg);
  if (r.t_s + 1e-9 < next_row_s_) return;
  while (r.t_s + 1e-9 >= next_row_s_) next_row_s_ += 1.0;
  row_ = fmt::format("{},{},{},{},{},{}\n", format_fixed(r.t_s, 3), format_fixed(error_m, 5),
                     format_fixed(heading_deg, 3), format_fixed(estimate_.rmse_m(), 5),
                     format_fixed(dr_error_m, 5), format_fixed(dr_heading_deg, 3));
  file_.append(row_);
}

namespace {
DonePoseErrors done_errors(const PoseErrors& e) {
  return {e.position_rmse_m, e.position_max_m, e.heading_rmse_deg, e.final_position_m,
          e.final_heading_deg};
}
}  // namespace

DoneLocalisationErrors done_localisation(const char* method, const LocalisationErrors& errors) {
  return {method, done_errors(errors.estimate), done_errors(errors.dead_reckoning)};
}

std::string localisation_done_lines(const char* method, const LocalisationErrors& errors) {
  DoneLocalisationErrors done = done_localisation(method, errors);
  schema::MapWriter out;
  visit(out, done);
  return out.text;
}

}  // namespace dcabot::experiment
