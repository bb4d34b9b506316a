#include "dcabot/dca/mcav.hpp"

namespace dcabot::dca {

double McavEntry::mcav() const {
  return presentations == 0 ? 0.0
                            : static_cast<double>(mature) / static_cast<double>(presentations);
}

double McavEntry::k_alpha() const {
  return presentations == 0 ? 0.0 : k_sum / static_cast<double>(presentations);
}

const McavEntry& McavTable::add(AntigenType antigen, int context, double k) {
  McavEntry& entry = entries_[antigen];
  ++entry.presentations;
  entry.k_sum += k;
  if (context == 1) ++entry.mature;
  return entry;
}

const McavEntry* McavTable::find(AntigenType antigen) const {
  const auto it = entries_.find(antigen);
  return it == entries_.end() ? nullptr : &it->second;
}

bool McavTable::anomalous(AntigenType antigen, double threshold) const {
  const McavEntry* entry = find(antigen);
  return entry != nullptr && entry->mcav() > threshold;
}

}  // namespace dcabot::dca
