#include "recorder.hpp"

#include <fmt/format.h>

#include <set>
#include <stdexcept>

#include "dcabot/analysis/fpfn.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/common/units.hpp"
#include "dcabot/robot_io/antigen.hpp"

namespace dcabot::experiment {
namespace fs = std::filesystem;

ReportClock::ReportClock(double period_s) : period_s_(period_s) {
  if (!(period_s > 0)) throw std::invalid_argument("report period must be > 0");
}

bool ReportClock::tick(double t_s) {
  if (!next_s_) next_s_ = t_s + period_s_;
  const bool due = t_s >= *next_s_;
  while (t_s >= *next_s_) *next_s_ += period_s_;
  return due;
}

Recorder::Recorder(const config::Config& config, bool ground_truth)
    : config_(config), ground_truth_(ground_truth), report_clock_(config.analysis.report_period_s) {
  signals_ = std::string(kSignalsHeader) + "\n";
  mcav_ = std::string(kMcavHeader) + "\n";
}

void Recorder::cycle(const robot::CycleRecord& r, const std::optional<config::Pose2>& true_pose) {
  const config::Pose2 truth = true_pose ? *true_pose : config::Pose2{r.x_m, r.y_m, r.heading_deg};
  const std::uint64_t true_antigen =
      robot::antigen_id(config_.robot.antigen, truth.x_m, truth.y_m, truth.heading_deg);
  if (true_antigen_by_cycle_.size() <= r.cycle) true_antigen_by_cycle_.resize(r.cycle + 1);
  true_antigen_by_cycle_[r.cycle] = true_antigen;
  trajectory_.push_back(
      {r.t_s, truth.x_m, truth.y_m, wrap_deg_360(truth.heading_deg), r.x_m, r.y_m, r.heading_deg});
  signals_ +=
      fmt::format("{},{},{},{},{},{},{},{},{},{}\n", format_fixed(r.t_s, 3),
                  format_fixed(r.pamp, 4), format_fixed(r.danger, 4), format_fixed(r.safe, 4),
                  format_fixed(r.v_mps, 4), format_fixed(r.omega_radps, 4), r.copies, r.antigen,
                  true_antigen, robot::behaviour_name(r.behaviour));
  add_presentations(r.presentations);
  stream_.push_back({r.t_s, r.pamp, r.danger, r.safe, r.area_px, r.v_mps, r.omega_radps, r.x_m,
                     r.y_m, r.heading_deg, truth.x_m, truth.y_m, truth.heading_deg, r.antigen,
                     r.copies, static_cast<std::int32_t>(r.behaviour), 0});
  if (report_clock_.tick(r.t_s)) mcav_snapshot(r.t_s);
}

void Recorder::add_presentations(const std::vector<dca::Presentation>& presentations) {
  for (const auto& p : presentations) {
    const std::uint64_t true_antigen =
        p.origin < true_antigen_by_cycle_.size() ? true_antigen_by_cycle_[p.origin] : p.antigen;
    presentations_.push_back({p.t_s, p.cell, p.antigen, p.context, true_antigen});
    mcav_table_.add(p);
  }
}

void Recorder::mcav_snapshot(double t_s) {
  const std::string t = format_fixed(t_s, 3);
  for (const auto& [antigen, entry] : mcav_table_.entries())
    mcav_ += fmt::format("{},{},{},{}\n", t, antigen, format_fixed(entry.mcav(), 6),
                         entry.presentations);
}

void Recorder::final_presentations(const std::vector<dca::Presentation>& presentations) {
  add_presentations(presentations);
}

RunSummary Recorder::write(const fs::path& dir, const analysis::TruthTable& truth,
                           const std::string& config_yaml, const StreamHeader& header) const {
  const auto& a = config_.analysis;
  const double duration_s = config_.experiment.duration_s;
  write_file_atomic(dir / "config.yaml", config_yaml);
  write_file_atomic(dir / "signals.csv", signals_);
  write_file_atomic(dir / "trajectory.csv", analysis::trajectory_csv(trajectory_));
  write_file_atomic(dir / "presentations.csv", analysis::presentations_csv(presentations_));
  write_file_atomic(dir / "mcav.csv", mcav_);
  write_file_atomic(dir / kStreamFile, encode_stream({header, stream_}));
  const auto rows = analysis::compute_fpfn(presentations_, analysis::AntigenSource::robot, truth,
                                           a.mcav_threshold, a.report_period_s, duration_s);
  write_file_atomic(dir / "fpfn.csv", analysis::fpfn_csv(rows));
  if (ground_truth_) {
    const auto true_rows =
        analysis::compute_fpfn(presentations_, analysis::AntigenSource::true_pose, truth,
                               a.mcav_threshold, a.report_period_s, duration_s);
    write_file_atomic(dir / "fpfn_truepose.csv", analysis::fpfn_csv(true_rows));
  }
  RunSummary summary;
  summary.presentations = presentations_.size();
  std::set<std::uint64_t> types;
  for (const auto& p : presentations_) types.insert(p.antigen);
  summary.antigen_types = types.size();
  if (!rows.empty()) {
    summary.final_fp_rate = rows.back().fp_rate.value_or(-1);
    summary.final_fn_rate = rows.back().fn_rate.value_or(-1);
  }
  return summary;
}

std::string Recorder::done_text(const RunSummary& s, const RunSeeds& seeds) const {
  auto rate = [](double r) { return r < 0 ? std::string("~") : format_fixed(r, 6); };
  return fmt::format(
      "# a complete run: every other file in this folder was written before this one\n"
      "cycles: {}\npresentations: {}\nantigen_types: {}\ncollisions: {}\nground_truth: {}\n"
      "final_fp_rate: {}\nfinal_fn_rate: {}\n"
      "seeds: {{world: {}, behaviour: {}, dca: {}}}\n",
      s.cycles, s.presentations, s.antigen_types, s.collisions, ground_truth_ ? "true" : "false",
      rate(s.final_fp_rate), rate(s.final_fn_rate), seeds.world, seeds.behaviour, seeds.dca);
}

StreamHeader stream_header(const config::Config& c, const RunKey& key, const RunSeeds& seeds,
                           bool ground_truth) {
  StreamHeader h;
  h.source = c.device == config::DeviceKind::sim ? "sim" : "p3dx";
  h.scenario = c.scenario.name;
  h.config_hash = stream_config_hash(c, ReplayLevel::stream);
  h.experiment_seed = c.experiment.seed;
  h.key = key;
  h.seeds = seeds;
  h.period_s = 1.0 / c.robot.controller.rate_hz;
  h.ground_truth = ground_truth;
  return h;
}

RunSummary finish_run(Recorder& recorder, const std::vector<dca::Presentation>& final,
                      const fs::path& dir, const analysis::TruthTable& truth,
                      const std::string& config_yaml, const StreamHeader& header,
                      std::uint64_t cycles) {
  recorder.final_presentations(final);
  RunSummary summary = recorder.write(dir, truth, config_yaml, header);
  summary.cycles = cycles;
  summary.collisions = header.collisions;
  write_file_atomic(dir / kRunDoneFile, recorder.done_text(summary, header.seeds));
  return summary;
}

}  // namespace dcabot::experiment
