#include "dcabot/record/recorder.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dcabot/analysis/geometry.hpp"
#include "dcabot/analysis/run_files.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/common/units.hpp"
#include "dcabot/robot_io/antigen.hpp"

namespace dcabot::experiment {
namespace fs = std::filesystem;

namespace {

bool segmented(const config::Config& c) { return c.analysis.window == config::Window::segment; }

/// The score's report period: a segment's length, or analysis.report_period_s.
double score_period_s(const config::Config& c) {
  return segmented(c) ? c.analysis.segment_s : c.analysis.report_period_s;
}

}  // namespace

bool deterministic_dca(const config::Config& c) {
  return c.classifier.kind == config::ClassifierKind::ddca ||
         (c.classifier.kind == config::ClassifierKind::dca &&
          c.dca.variant == dca::Variant::deterministic);
}

Recorder::Recorder(const config::Config& config, const fs::path& dir, const StreamHeader& header,
                   const analysis::TheoreticalModel& theory, const analysis::TruthEpochs* epochs,
                   const std::vector<analysis::EventTruth>* events)
    : config_(config),
      dir_(dir),
      signals_(dir / "signals.csv"),
      trajectory_(dir / "trajectory.csv"),
      presentations_(dir / "presentations.csv"),
      mcav_(dir / "mcav.csv"),
      fpfn_(dir / "fpfn.csv"),
      stream_(dir / kStreamFile, header),
      estimate_(header.estimate),
      k_alpha_(deterministic_dca(config)),
      score_(theory, config.analysis.mcav_threshold, score_period_s(config),
             config.experiment.duration_s, [this](const analysis::FpfnRow& row) { report(row); },
             {.epochs = epochs, .segment = segmented(config), .events = events}) {
  if (estimate_ && header.ground_truth) localisation_.emplace(dir);
  if (header.ground_truth) {
    fpfn_true_.emplace(dir / "fpfn_truepose.csv");
    score_true_.emplace(
        theory, config.analysis.mcav_threshold, score_period_s(config),
        config.experiment.duration_s,
        [this](const analysis::FpfnRow& row) {
          row_.clear();
          analysis::append_fpfn_row(row_, row);
          fpfn_true_->append(row_);
        },
        analysis::ScoreOptions{.epochs = epochs, .segment = segmented(config), .events = nullptr});
    analysis::AreaCoverageOptions area;
    area.cell_m = config.analysis.truth_grid_mm / 1000.0;
    area_.emplace(analysis::make_world(config.scenario), config.robot.body, area);
  }
  signals_.append(std::string(kSignalsHeader) + "\n");
  trajectory_.append(
      std::string(estimate_ ? analysis::kTrajectoryEstimateHeader : analysis::kTrajectoryHeader) +
      "\n");
  presentations_.append(std::string(analysis::kPresentationsHeader) + "\n");
  mcav_.append(std::string(k_alpha_ ? kMcavKAlphaHeader : kMcavHeader) + "\n");
  for (PartFile* f : {&fpfn_, fpfn_true_ ? &*fpfn_true_ : nullptr})
    if (f) f->append(std::string(analysis::kFpfnHeader) + "\n");
}

Recorder::~Recorder() {
  if (!closed_) abandon();
}

void Recorder::cycle(const robot::SensorFrame& frame, const robot::CycleRecord& r) {
  const config::Pose2 true_pose =
      frame.true_pose.value_or(config::Pose2{r.x_m, r.y_m, r.heading_deg});
  const std::uint64_t true_antigen =
      robot::antigen_id(config_.robot.antigen, true_pose.x_m, true_pose.y_m, true_pose.heading_deg);
  // The report times before this cycle are complete.
  score_.advance(r.t_s);
  if (score_true_) score_true_->advance(r.t_s);
  // This cycle's copies enter the tissue before its cells migrate (Dca::cycle).
  if (r.copies > 0) in_tissue_[r.cycle] = {true_antigen, static_cast<std::uint64_t>(r.copies)};
  row_.clear();
  analysis::TrajectoryRecord pose{
      r.t_s, true_pose.x_m, true_pose.y_m, wrap_deg_360(true_pose.heading_deg),
      r.x_m, r.y_m,         r.heading_deg};
  if (estimate_) pose.estimate = {r.est_x_m, r.est_y_m, r.est_heading_deg};
  analysis::append_trajectory_row(row_, pose);
  trajectory_.append(row_);
  // The pose as trajectory.csv holds it (its doubles round-trip): the same area merge computed.
  if (area_ && frame.true_pose) area_->add(pose.true_x_m, pose.true_y_m, pose.true_heading_deg);
  if (localisation_) localisation_->cycle(true_pose, r);
  signals_.append(fmt::format("{},{},{},{},{},{},{},{},{},{}\n", format_fixed(r.t_s, 3),
                              format_fixed(r.pamp, 4), format_fixed(r.danger, 4),
                              format_fixed(r.safe, 4), format_fixed(r.v_mps, 4),
                              format_fixed(r.omega_radps, 4), r.copies, r.antigen, true_antigen,
                              robot::behaviour_name(r.behaviour)));
  add_presentations(r.presentations);
  stream_.add(stream_record(r, true_pose));
  ++recording_.cycles;
  recording_.last_t_s = r.t_s;
  if (r.t_s >= next_flush_s_) {  // at least once a second of the run's time
    flush();
    next_flush_s_ = std::floor(r.t_s) + 1.0;
  }
}

void Recorder::add_presentations(const std::vector<dca::Presentation>& presentations) {
  row_.clear();
  for (const auto& p : presentations) {
    std::uint64_t true_antigen = p.antigen;
    if (const auto it = in_tissue_.find(p.origin); it != in_tissue_.end()) {
      true_antigen = it->second.true_antigen;
      if (--it->second.copies == 0) in_tissue_.erase(it);  // its cycle's last copy left
    }
    analysis::append_presentation_row(row_, {p.t_s, p.cell, p.antigen, p.context, true_antigen});
    presentations_.append(row_);
    row_.clear();
    score_.add(p.t_s, p.antigen, p.context, p.k);
    if (score_true_) score_true_->add(p.t_s, true_antigen, p.context, p.k);
    changed_.push_back(p.antigen);
  }
  recording_.presentations += presentations.size();
}

void Recorder::report(const analysis::FpfnRow& fpfn) {
  row_.clear();
  analysis::append_fpfn_row(row_, fpfn);
  fpfn_.append(row_);
  recording_.score = fpfn;
  std::sort(changed_.begin(), changed_.end());
  changed_.erase(std::unique(changed_.begin(), changed_.end()), changed_.end());
  const std::string t = format_fixed(fpfn.t_s, 3);
  row_.clear();
  for (const std::uint64_t antigen : changed_) {
    const dca::McavEntry& entry = score_.window_mcav().entries().at(antigen);
    row_ += t;
    row_ += ',';
    row_ += std::to_string(antigen);
    row_ += ',';
    row_ += format_fixed(entry.mcav(), 6);
    row_ += ',';
    row_ += std::to_string(entry.presentations);
    if (k_alpha_) {
      row_ += ',';
      row_ += format_fixed(entry.k_alpha(), 6);
    }
    row_ += '\n';
  }
  mcav_.append(row_);
  changed_.clear();
}

void Recorder::final_presentations(const std::vector<dca::Presentation>& presentations) {
  add_presentations(presentations);
}

void Recorder::flush() {
  for (PartFile* f : {&signals_, &trajectory_, &presentations_, &mcav_, &fpfn_}) f->flush();
  if (fpfn_true_) fpfn_true_->flush();
  if (localisation_) localisation_->flush();
  stream_.flush();
}

Recording Recorder::finish(int collisions, bool partial) {
  closed_ = true;
  const double end_s = partial ? recording_.last_t_s : config_.experiment.duration_s;
  score_.finish(end_s);
  if (score_true_) score_true_->finish(end_s);
  for (PartFile* f : {&signals_, &trajectory_, &presentations_, &mcav_, &fpfn_}) f->commit();
  if (fpfn_true_) fpfn_true_->commit();
  if (!config_.scenario.events.empty())
    write_file_atomic(dir_ / "events.csv",
                      analysis::events_csv(config_.scenario, score_.latencies()));
  if (localisation_) {
    localisation_->commit();
    recording_.localisation = localisation_->errors();
  }
  stream_.finish(collisions);
  recording_.antigen_types = score_.mcav().entries().size();
  if (area_) recording_.area = area_->result();
  recording_.presented_types.clear();
  for (const auto& [antigen, entry] : score_.mcav().entries())
    recording_.presented_types.push_back(antigen);
  return recording_;
}

void Recorder::abandon() noexcept {
  closed_ = true;
  for (PartFile* f : {&signals_, &trajectory_, &presentations_, &mcav_}) {
    try {
      f->commit();
    } catch (...) {  // best effort: the run is failing already
    }
  }
  fpfn_.discard();
  if (fpfn_true_) fpfn_true_->discard();
  try {
    if (localisation_) localisation_->commit();
    stream_.abandon();
  } catch (...) {
  }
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
  h.estimate = c.robot.localisation.method != config::LocalisationMethod::dead_reckoning;
  return h;
}

std::uint64_t run_cycles(const config::Config& c) {
  const double period_s = 1.0 / c.robot.controller.rate_hz;
  return static_cast<std::uint64_t>(std::llround(c.experiment.duration_s / period_s));
}

}  // namespace dcabot::experiment
