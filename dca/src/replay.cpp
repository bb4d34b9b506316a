#include "dcabot/dca/replay.hpp"

#include "dcabot/common/files.hpp"

namespace dcabot::dca {

ReplayResult replay(const Params& params, std::uint64_t seed, const std::vector<StreamRow>& rows) {
  Dca dca(params, seed);
  ReplayResult result;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const StreamRow& row = rows[i];
    if (row.antigen.has_value()) {
      const AntigenInput input{*row.antigen, row.copies, i};
      dca.cycle(row.t_s, row.signals, &input, result.presentations);
      result.copies += static_cast<std::uint64_t>(row.copies);
    } else {
      dca.cycle(row.t_s, row.signals, nullptr, result.presentations);
    }
  }
  dca.finish(rows.empty() ? 0.0 : rows.back().t_s, result.presentations);
  result.cycles = rows.size();
  for (const Presentation& p : result.presentations) result.mcav.add(p);
  return result;
}

std::string presentations_csv(const std::vector<Presentation>& presentations) {
  std::string out = "t_s,cell,antigen,context\n";
  for (const Presentation& p : presentations) {
    out += format_double(p.t_s) + ',' + std::to_string(p.cell) + ',' + std::to_string(p.antigen) +
           ',' + std::to_string(p.context) + '\n';
  }
  return out;
}

std::string mcav_csv(const McavTable& table) {
  std::string out = "antigen,presentations,mature,mcav\n";
  for (const auto& [antigen, entry] : table.entries()) {
    out += std::to_string(antigen) + ',' + std::to_string(entry.presentations) + ',' +
           std::to_string(entry.mature) + ',' + format_double(entry.mcav()) + '\n';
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
