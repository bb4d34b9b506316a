#include "dcabot/patrol/exchange.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace dcabot::patrol {
namespace {

Learnt learnt_of(const dca::Presentation& p, std::size_t from) {
  const bool mature = p.context == 1;
  return {from, p.antigen, mature ? 1u : 0u, mature ? 0u : 1u, p.k};
}

void check_size(std::size_t size, std::size_t robots, const char* what) {
  if (size != robots)
    throw std::invalid_argument(std::string("patrol::Exchange::cycle: ") + what + " for " +
                                std::to_string(size) + " robots, not " + std::to_string(robots));
}

}  // namespace

Exchange::Exchange(const config::PatrolSpec& spec, std::size_t robots, std::uint64_t radio_seed)
    : spec_(spec),
      robots_(robots),
      radio_(spec.radio, radio_seed),
      last_t_s_(-std::numeric_limits<double>::infinity()),
      applied_(robots, std::vector<Applied>(robots)),
      learnt_(robots),
      own_(robots),
      merged_(robots) {
  if (spec.sharing == config::Sharing::mcav && !(spec.mcav_period_s > 0))
    throw std::invalid_argument("patrol::Exchange: mcav_period_s must be positive");
}

void Exchange::cycle(double t_s, const std::vector<Position>& positions,
                     const std::vector<std::vector<dca::Presentation>>& made) {
  check_size(positions.size(), robots_, "positions");
  check_size(made.size(), robots_, "presentations");
  if (!(t_s >= last_t_s_))
    throw std::invalid_argument("patrol::Exchange::cycle: time went back to " +
                                std::to_string(t_s) + " s");
  last_t_s_ = t_s;
  for (auto& list : learnt_) list.clear();
  deliver(t_s);
  for (std::size_t r = 0; r < robots_; ++r) {
    for (const dca::Presentation& p : made[r]) {
      own_[r].add(p);
      merged_[r].add(p);
    }
  }
  if (spec_.sharing == config::Sharing::presentations) send_presentations(t_s, positions, made);
  if (spec_.sharing == config::Sharing::mcav) send_tables(t_s, positions);
  radio_.cover(t_s);
}

void Exchange::deliver(double t_s) {
  std::vector<Copy> due;
  std::vector<Copy> waiting;
  for (Copy& copy : in_flight_) (copy.due_s <= t_s ? due : waiting).push_back(std::move(copy));
  in_flight_ = std::move(waiting);
  // Canonical order: recipient, then sender; a sender's copies stay in sending order.
  std::stable_sort(due.begin(), due.end(), [](const Copy& a, const Copy& b) {
    return a.to != b.to ? a.to < b.to : a.from < b.from;
  });
  for (auto first = due.cbegin(); first != due.cend();) {
    const auto last = std::find_if(first, due.cend(), [&](const Copy& c) {
      return c.to != first->to || c.from != first->from;
    });
    deliver_group(first, last);
    first = last;
  }
}

void Exchange::deliver_group(std::vector<Copy>::const_iterator first,
                             std::vector<Copy>::const_iterator last) {
  if (first->table == nullptr) {
    for (auto it = first; it != last; ++it) learn(it->to, it->presentation);
    return;
  }
  // Tables are cumulative: the newest of the group holds the others.
  const auto newest = std::max_element(
      first, last, [](const Copy& a, const Copy& b) { return a.sequence < b.sequence; });
  apply_table(*newest);
}

void Exchange::apply_table(const Copy& newest) {
  Applied& applied = applied_[newest.to][newest.from];
  if (newest.sequence <= applied.sequence) return;  // older than one applied
  for (const auto& [antigen, entry] : *newest.table) {
    const auto before = applied.entries.find(antigen);
    const dca::McavEntry old = before == applied.entries.end() ? dca::McavEntry{} : before->second;
    Learnt diff{newest.from, antigen, entry.mature - old.mature,
                (entry.presentations - entry.mature) - (old.presentations - old.mature),
                entry.k_sum - old.k_sum};
    if (diff.mature + diff.semi > 0) learn(newest.to, diff);
  }
  applied.sequence = newest.sequence;
  applied.entries = *newest.table;
}

void Exchange::send_presentations(double t_s, const std::vector<Position>& positions,
                                  const std::vector<std::vector<dca::Presentation>>& made) {
  for (std::size_t from = 0; from < robots_; ++from) {
    for (std::size_t to = 0; to < robots_; ++to) {
      if (to == from) continue;
      for (const dca::Presentation& p : made[from]) {
        if (radio_.send(t_s, positions[from], positions[to], kPresentationBytes) != Fate::delivered)
          continue;
        in_flight_.push_back({from, to, radio_.due_s(t_s), learnt_of(p, from), nullptr, 0});
      }
    }
  }
}

void Exchange::send_tables(double t_s, const std::vector<Position>& positions) {
  const double period_s = spec_.mcav_period_s;
  if (t_s < static_cast<double>(next_period_) * period_s - kTimeSlack_s) return;
  const std::uint64_t sequence = next_period_;
  for (std::size_t from = 0; from < robots_; ++from) {
    const auto table = std::make_shared<const Entries>(own_[from].entries());
    const std::size_t bytes = kMcavHeaderBytes + kMcavEntryBytes * table->size();
    for (std::size_t to = 0; to < robots_; ++to) {
      if (to == from) continue;
      if (radio_.send(t_s, positions[from], positions[to], bytes) != Fate::delivered) continue;
      in_flight_.push_back({from, to, radio_.due_s(t_s), {}, table, sequence});
    }
  }
  // One send however many periods this cycle passed; the next at the following multiple.
  const auto passed = static_cast<std::uint64_t>(std::floor((t_s + kTimeSlack_s) / period_s));
  next_period_ = std::max(next_period_ + 1, passed + 1);
}

void Exchange::learn(std::size_t robot, const Learnt& learnt) {
  learnt_[robot].push_back(learnt);
  // McavTable counts one presentation at a time; the k_sum goes with the first.
  double k = learnt.k_sum;
  for (std::uint64_t i = 0; i < learnt.mature; ++i, k = 0) merged_[robot].add(learnt.antigen, 1, k);
  for (std::uint64_t i = 0; i < learnt.semi; ++i, k = 0) merged_[robot].add(learnt.antigen, 0, k);
}

}  // namespace dcabot::patrol
