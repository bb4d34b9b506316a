#include "dcabot/dca/replay.hpp"

#include "dcabot/common/files.hpp"

namespace dcabot::dca {

ReplayResult replay(const Params& params, std::uint64_t seed, const std::vector<StreamRow>& rows,
                    const PresentationSink& sink) {
  Dca dca(params, seed);
  ReplayResult result;
  std::vector<Presentation> cycle;  // this cycle's presentations
  auto hand_on = [&] {
    for (const Presentation& p : cycle) result.mcav.add(p);
    result.presented += cycle.size();
    sink(cycle);
    cycle.clear();
  };
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const StreamRow& row = rows[i];
    if (row.antigen.has_value()) {
      const AntigenInput input{*row.antigen, row.copies, i};
      dca.cycle(row.t_s, row.signals, &input, cycle);
      result.copies += static_cast<std::uint64_t>(row.copies);
    } else {
      dca.cycle(row.t_s, row.signals, nullptr, cycle);
    }
    hand_on();
  }
  dca.finish(rows.empty() ? 0.0 : rows.back().t_s, cycle);
  hand_on();
  result.cycles = rows.size();
  return result;
}

ReplayResult replay(const Params& params, std::uint64_t seed, const std::vector<StreamRow>& rows) {
  std::vector<Presentation> all;
  ReplayResult result = replay(params, seed, rows, [&](const std::vector<Presentation>& cycle) {
    all.insert(all.end(), cycle.begin(), cycle.end());
  });
  result.presentations = std::move(all);
  return result;
}

std::string presentation_line(const Presentation& p) {
  return format_double(p.t_s) + ',' + std::to_string(p.cell) + ',' + std::to_string(p.antigen) +
         ',' + std::to_string(p.context) + '\n';
}

std::string presentations_csv(const std::vector<Presentation>& presentations) {
  std::string out(kPresentationsHeader);
  for (const Presentation& p : presentations) out += presentation_line(p);
  return out;
}

std::string mcav_csv(const McavTable& table, bool k_alpha) {
  std::string out = k_alpha ? "antigen,presentations,mature,mcav,k_alpha\n"
                            : "antigen,presentations,mature,mcav\n";
  for (const auto& [antigen, entry] : table.entries()) {
    out += std::to_string(antigen) + ',' + std::to_string(entry.presentations) + ',' +
           std::to_string(entry.mature) + ',' + format_double(entry.mcav());
    out += k_alpha ? ',' + format_double(entry.k_alpha()) + '\n' : std::string("\n");
  }
  return out;
}

std::uint64_t count_anomalous(const McavTable& table, double threshold) {
  std::uint64_t count = 0;
  for (const auto& [antigen, entry] : table.entries()) {
    if (table.anomalous(antigen, threshold)) ++count;
  }
  return count;
}

}  // namespace dcabot::dca
