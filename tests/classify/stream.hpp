#pragma once
// A hand-made stream with a known answer: three antigen types, 100 cycles each,
// seen in turn. Type 1: pink and nothing the laser sees (the short cylinder:
// anomalous). Type 2: pink and close to the laser (the tall one: normal).
// Type 3: nothing pink, a wall on sonar and laser (normal).
#include <map>
#include <vector>

#include "dcabot/classify/classifier.hpp"
#include "dcabot/dca/mcav.hpp"

namespace dcabot::classify::test {

inline std::vector<CycleInput> known_stream() {
  std::vector<CycleInput> out;
  const dca::Signals kinds[] = {{90, 60, 0}, {90, 60, 90}, {0, 40, 70}};
  for (int k = 0; k < 300; ++k) {
    const int type = (k / 20) % 3;  // 20 cycles of a type, then the next
    out.push_back({0.1 * k, kinds[type], static_cast<dca::AntigenType>(type + 1), 10,
                   static_cast<std::uint64_t>(k)});
  }
  return out;
}

/// Runs `c` over the stream; returns the MCAV of every type.
inline std::map<dca::AntigenType, double> mcavs(Classifier& c, const std::vector<CycleInput>& in) {
  dca::McavTable table;
  std::vector<dca::Presentation> out;
  for (const CycleInput& cycle : in) c.cycle(cycle, out);
  c.finish(in.back().t_s, out);
  for (const auto& p : out) table.add(p);
  std::map<dca::AntigenType, double> result;
  for (const auto& [type, entry] : table.entries()) result[type] = entry.mcav();
  return result;
}

}  // namespace dcabot::classify::test
