#include "dcabot/config/spec.hpp"

namespace dcabot::config {

// P3-DX sonar positions and headings (x forward, y left; ../ARCOS.md table).
std::vector<SonarTransducer> p3dx_sonar_ring() {
  constexpr double mm_per_m = 1000.0;
  const double table[16][3] = {
      {69, 136, 90},     {114, 119, 50},     {148, 78, 30},     {166, 27, 10},
      {166, -27, -10},   {148, -78, -30},    {114, -119, -50},  {69, -136, -90},
      {-157, -136, -90}, {-203, -119, -130}, {-237, -78, -150}, {-255, -27, -170},
      {-255, 27, 170},   {-237, 78, 150},    {-203, 119, 130},  {-157, 136, 90}};
  std::vector<SonarTransducer> ring;
  for (const auto& row : table) ring.push_back({row[0] / mm_per_m, row[1] / mm_per_m, row[2]});
  return ring;
}

}  // namespace dcabot::config
