// The run.done manifest, and verify_run: a folder is trusted only when every
// file its run.done lists is there with the recorded size and hash.
#include "dcabot/record/run_done.hpp"

#include <fmt/format.h>

#include <fstream>

#include <algorithm>

#include "dcabot/analysis/coverage.hpp"
#include "dcabot/analysis/fpfn.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/common/hash.hpp"
#include "dcabot/record/own_files.hpp"
#include "dcabot/record/run_coverage.hpp"
#include "dcabot/record/run_done_file.hpp"
#include "dcabot/stream/camera_jpeg.hpp"
#include "dcabot/stream/part_file.hpp"
#include "dcabot/stream/stream_sensors.hpp"

namespace dcabot::experiment {
namespace fs = std::filesystem;

namespace {

constexpr const char* kAlwaysWritten[] = {"config.yaml",       "signals.csv", "trajectory.csv",
                                          "presentations.csv", "mcav.csv",    "stream.bin",
                                          "fpfn.csv"};

constexpr const char* kFleetWritten[] = {"config.yaml",     "fleet_fpfn.csv",     "own_fpfn.csv",
                                         "merged_fpfn.csv", "fleet_coverage.csv", "contacts.csv",
                                         "radio.csv"};

std::string check_entries(const fs::path& dir, const schema::Entries<FileDigest>& entries,
                          bool ground_truth, const std::optional<DoneFleet>& fleet) {
  auto listed = [&](const std::string& name) {
    return std::any_of(entries.begin(), entries.end(),
                       [&](const auto& e) { return e.first == name; });
  };
  if (fleet) {  // the fleet's files and every robot's folder (its files are listed too)
    for (const char* name : kFleetWritten)
      if (!listed(name)) return fmt::format("{}: run.done does not list {}", kRunDoneFile, name);
    for (std::uint64_t i = 0; i < fleet->head.robots; ++i)
      if (const std::string robot = fmt::format("robot{}/{}", i, kRunDoneFile); !listed(robot))
        return fmt::format("{}: run.done does not list {}", kRunDoneFile, robot);
  }
  for (const char* name : kAlwaysWritten)
    if (!fleet && !listed(name))
      return fmt::format("{}: run.done does not list {}", kRunDoneFile, name);
  if (!fleet && ground_truth && !listed("fpfn_truepose.csv"))
    return fmt::format("{}: run.done does not list fpfn_truepose.csv", kRunDoneFile);
  for (const auto& [name, digest] : entries) {
    std::error_code ec;
    if (!fs::is_regular_file(dir / name, ec)) return name + ": missing";
    const FileDigest found = digest_file(dir / name);
    if (found.bytes != digest.bytes)
      return fmt::format("{}: {} bytes, run.done says {}", name, found.bytes, digest.bytes);
    if (found.fnv1a64 != digest.fnv1a64)
      return fmt::format(
          "{}: its contents differ from what run.done recorded (hash {:016x}, "
          "recorded {:016x})",
          name, found.fnv1a64, digest.fnv1a64);
  }
  return {};
}

}  // namespace

FileDigest digest_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  FileDigest d;
  d.fnv1a64 = kFnv1a64Offset;
  std::string chunk(1 << 16, '\0');
  while (in) {
    in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    const auto n = static_cast<std::size_t>(in.gcount());
    d.fnv1a64 = fnv1a64(std::string_view(chunk.data(), n), d.fnv1a64);
    d.bytes += n;
  }
  if (in.bad()) throw std::runtime_error("cannot read " + file.string());
  return d;
}

void write_run_marker(const fs::path& dir, const char* marker, const std::string& comment,
                      RunDone done, const std::vector<std::string>& files) {
  done.files.clear();
  for (const std::string& name : files) done.files.emplace_back(name, digest_file(dir / name));
  write_file_atomic(dir / marker, comment + run_done_text(done));
}

void clear_run_folder(const fs::path& dir) {
  for (const std::string& name : run_file_names()) {
    fs::remove(dir / name);
    fs::remove(part_path(dir / name));
    fs::remove(dir / (name + ".tmp"));
  }
  std::error_code ec;
  std::vector<fs::path> robots;  // a fleet's robot folders: run folders themselves
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (is_robot_folder(entry.path().filename().string()) &&
        fs::is_directory(entry.symlink_status(ec)))
      robots.push_back(entry.path());
  for (const fs::path& robot : robots) {
    clear_run_folder(robot);
    fs::remove(robot, ec);  // only when empty: nothing but the run's was there
  }
}

void write_error(const fs::path& dir, const std::string& what, const Recording& recorded,
                 std::uint64_t planned_cycles) {
  std::string text = what + "\n";
  if (recorded.cycles > 0)
    text += fmt::format(
        "recorded {} of {} cycles (up to t = {} s); the files keep what was recorded and there is "
        "no run.done: `dcabot replay {} --partial` scores that part\n",
        recorded.cycles, planned_cycles, format_fixed(recorded.last_t_s, 3), dir.string());
  try {
    write_file_atomic(dir / kErrorFile, text);
  } catch (const std::exception&) {  // the error itself still goes to the caller
  }
}

namespace {

/// run.done's first lines: what it is.
std::string marker_comment(bool partial) {
  if (partial)
    return "# a PARTIAL run (dcabot replay --partial): the part of an interrupted run that was\n"
           "# recorded; every other file here was written before this one and is listed below\n";
  return "# a complete run: every other file in this folder was written before this one, and is\n"
         "# listed under files: with its size and FNV-1a 64 (dcabot checks them before trusting "
         "it)\n";
}

/// The files of the run, in the order run.done lists them.
std::vector<std::string> run_files(const fs::path& dir, const Recording& recording,
                                   bool ground_truth, bool sensors) {
  std::vector<std::string> files{"config.yaml"};
  for (const char* f : kRecordedFiles) files.emplace_back(f);
  if (recording.localisation) files.emplace_back(kLocalisationFile);
  files.emplace_back("fpfn.csv");
  if (ground_truth) files.emplace_back("fpfn_truepose.csv");
  if (fs::exists(dir / "events.csv")) files.emplace_back("events.csv");  // scenario events
  if (sensors) {
    files.emplace_back(kSensorsFile);
    if (fs::exists(dir / kCameraFile)) files.emplace_back(kCameraFile);
  }
  if (fs::exists(dir / kJpegFile)) {  // --record-camera; a default run's run.done is as before
    files.emplace_back(kJpegFile);
    files.emplace_back(kJpegIndexFile);
  }
  return files;
}

}  // namespace

RunSummary mark_run(const fs::path& dir, const analysis::TheoreticalModel& theory,
                    const config::Config& config, const Recording& recording, int collisions,
                    const RunSeeds& seeds, bool ground_truth, bool sensors,
                    const std::optional<PartialRun>& partial) {
  RunSummary summary;
  summary.cycles = recording.cycles;
  summary.presentations = recording.presentations;
  summary.antigen_types = recording.antigen_types;
  summary.collisions = collisions;
  if (recording.score) {
    summary.final_fp_rate = recording.score->fp_rate;
    summary.final_fn_rate = recording.score->fn_rate;
  }
  RunDone done;
  if (partial) done.partial = DonePartial{true, partial->planned_cycles, recording.last_t_s};
  done.cycles = summary.cycles;
  done.presentations = summary.presentations;
  done.antigen_types = summary.antigen_types;
  done.collisions = summary.collisions;
  done.ground_truth = ground_truth;
  done.final_fp_rate = summary.final_fp_rate;
  done.final_fn_rate = summary.final_fn_rate;
  done.seeds = {seeds.world, seeds.behaviour, seeds.dca};
  done.coverage = done_coverage({ground_truth ? recording.area : std::nullopt,
                                 analysis::antigen_coverage(recording.presented_types, theory)});
  if (recording.localisation)  // only then: a dead-reckoning run's run.done is as before
    done.localisation = DoneLocalisation{
        seeds.localisation, done_localisation(config::method_name(config.robot.localisation.method),
                                              *recording.localisation)};
  done.device = recording.device;
  write_run_marker(dir, partial ? kRunPartialFile : kRunDoneFile,
                   marker_comment(partial.has_value()), std::move(done),
                   run_files(dir, recording, ground_truth, sensors));
  return summary;
}

RunCheck verify_run(const fs::path& dir) {
  const fs::path done = dir / kRunDoneFile;
  std::error_code ec;
  if (!fs::is_regular_file(done, ec)) return {fmt::format("{}: missing", kRunDoneFile)};
  std::string text;
  try {
    text = read_file(done);
  } catch (const std::exception& e) {
    return {e.what()};
  }
  try {
    const RunDone marker = parse_run_done(text, kRunDoneFile);
    return {check_entries(dir, marker.files, marker.ground_truth, marker.fleet)};
  } catch (const NoManifest& e) {
    return {e.what()};
  } catch (const InputError& e) {
    return {e.what(), true};
  } catch (const std::exception& e) {
    return {e.what()};
  }
}

bool run_complete(const fs::path& dir, const std::string& config_yaml) {
  if (!verify_run(dir)) return false;
  try {
    return read_file(dir / "config.yaml") == config_yaml;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace dcabot::experiment
