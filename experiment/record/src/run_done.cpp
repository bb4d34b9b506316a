// The run.done manifest, and verify_run: a folder is trusted only when every
// file its run.done lists is there with the recorded size and hash.
#include "dcabot/record/run_done.hpp"

#include <fmt/format.h>

#include <charconv>
#include <fstream>
#include <sstream>

#include <algorithm>

#include "dcabot/analysis/coverage.hpp"
#include "dcabot/analysis/fpfn.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/common/hash.hpp"
#include "dcabot/record/own_files.hpp"
#include "dcabot/record/run_coverage.hpp"
#include "dcabot/stream/camera_jpeg.hpp"
#include "dcabot/stream/part_file.hpp"
#include "dcabot/stream/stream_sensors.hpp"

namespace dcabot::experiment {
namespace fs = std::filesystem;

namespace {

constexpr const char* kAlwaysWritten[] = {"config.yaml",       "signals.csv", "trajectory.csv",
                                          "presentations.csv", "mcav.csv",    "stream.bin",
                                          "fpfn.csv"};

struct ManifestEntry {
  std::string name;
  FileDigest digest;
};

/// "  NAME: {bytes: N, fnv1a64: HEX}" -> entry; nothing for another line.
std::optional<ManifestEntry> parse_entry(std::string_view line) {
  if (line.substr(0, 2) != "  ") return std::nullopt;
  line.remove_prefix(2);
  const auto colon = line.find(": {bytes: ");
  const auto hash = line.find(", fnv1a64: ");
  if (colon == std::string_view::npos || hash == std::string_view::npos || line.back() != '}')
    return std::nullopt;
  ManifestEntry e;
  e.name = std::string(line.substr(0, colon));
  const std::string_view bytes = line.substr(colon + 10, hash - colon - 10);
  const std::string_view hex = line.substr(hash + 11, line.size() - hash - 12);
  const auto [p1, ec1] = std::from_chars(bytes.data(), bytes.data() + bytes.size(), e.digest.bytes);
  const auto [p2, ec2] = std::from_chars(hex.data(), hex.data() + hex.size(), e.digest.fnv1a64, 16);
  if (ec1 != std::errc() || p1 != bytes.data() + bytes.size() || ec2 != std::errc() ||
      p2 != hex.data() + hex.size() || e.name.empty() || e.name.find('/') != std::string::npos ||
      e.name == "." || e.name == "..")
    return std::nullopt;
  return e;
}

std::string check_entries(const fs::path& dir, const std::vector<ManifestEntry>& entries,
                          bool ground_truth) {
  auto listed = [&](const std::string& name) {
    return std::any_of(entries.begin(), entries.end(),
                       [&](const ManifestEntry& e) { return e.name == name; });
  };
  for (const char* name : kAlwaysWritten)
    if (!listed(name)) return fmt::format("{}: run.done does not list {}", kRunDoneFile, name);
  if (ground_truth && !listed("fpfn_truepose.csv"))
    return fmt::format("{}: run.done does not list fpfn_truepose.csv", kRunDoneFile);
  for (const ManifestEntry& e : entries) {
    std::error_code ec;
    if (!fs::is_regular_file(dir / e.name, ec)) return e.name + ": missing";
    const FileDigest found = digest_file(dir / e.name);
    if (found.bytes != e.digest.bytes)
      return fmt::format("{}: {} bytes, run.done says {}", e.name, found.bytes, e.digest.bytes);
    if (found.fnv1a64 != e.digest.fnv1a64)
      return fmt::format(
          "{}: its contents differ from what run.done recorded (hash {:016x}, "
          "recorded {:016x})",
          e.name, found.fnv1a64, e.digest.fnv1a64);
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

namespace {

/// The lines of run.done between its comment and the manifest: counts, final rates and seeds.
std::string run_done_head(const RunSummary& s, const RunSeeds& seeds, bool ground_truth) {
  return fmt::format(
      "cycles: {}\npresentations: {}\nantigen_types: {}\ncollisions: {}\nground_truth: {}\n"
      "final_fp_rate: {}\nfinal_fn_rate: {}\n"
      "seeds: {{world: {}, behaviour: {}, dca: {}}}\n",
      s.cycles, s.presentations, s.antigen_types, s.collisions, ground_truth ? "true" : "false",
      analysis::rate_text(s.final_fp_rate, 6), analysis::rate_text(s.final_fn_rate, 6), seeds.world,
      seeds.behaviour, seeds.dca);
}

}  // namespace

void write_run_marker(const fs::path& dir, const char* marker, const std::string& head,
                      const std::vector<std::string>& files) {
  std::string text = head + "files:\n";
  for (const std::string& name : files) {
    const FileDigest d = digest_file(dir / name);
    text += fmt::format("  {}: {{bytes: {}, fnv1a64: {:016x}}}\n", name, d.bytes, d.fnv1a64);
  }
  write_file_atomic(dir / marker, text);
}

void clear_run_folder(const fs::path& dir) {
  for (const std::string& name : run_file_names()) {
    fs::remove(dir / name);
    fs::remove(part_path(dir / name));
    fs::remove(dir / (name + ".tmp"));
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
  std::string head;
  if (partial) {
    head = fmt::format(
        "# a PARTIAL run (dcabot replay --partial): the part of an interrupted run that was\n"
        "# recorded; every other file here was written before this one and is listed below\n"
        "partial: true\nplanned_cycles: {}\nrecorded_s: {}\n",
        partial->planned_cycles, format_fixed(recording.last_t_s, 3));
  } else {
    head =
        "# a complete run: every other file in this folder was written before this one, and is\n"
        "# listed under files: with its size and FNV-1a 64 (dcabot checks them before trusting "
        "it)\n";
  }
  head += run_done_head(summary, seeds, ground_truth);
  head += coverage_lines({ground_truth ? recording.area : std::nullopt,
                          analysis::antigen_coverage(recording.presented_types, theory)});
  if (recording.localisation)  // only then: a dead-reckoning run's run.done is as before
    head += fmt::format("seed_localisation: {}\n", seeds.localisation) +
            localisation_done_lines(config::method_name(config.robot.localisation.method),
                                    *recording.localisation);
  write_run_marker(dir, partial ? kRunPartialFile : kRunDoneFile, head + recording.device, files);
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
  std::istringstream lines(text);
  std::string line;
  bool in_files = false, ground_truth = false;
  std::vector<ManifestEntry> entries;
  while (std::getline(lines, line)) {
    if (line == "ground_truth: true") ground_truth = true;
    if (line == "files:") {
      in_files = true;
    } else if (in_files) {
      auto entry = parse_entry(line);
      if (!entry) return {fmt::format("{}: not a manifest line: '{}'", kRunDoneFile, line)};
      entries.push_back(std::move(*entry));
    }
  }
  if (!in_files || entries.empty())
    return {fmt::format("{}: no manifest (empty, or written by an older dcabot)", kRunDoneFile)};
  try {
    return {check_entries(dir, entries, ground_truth)};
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
