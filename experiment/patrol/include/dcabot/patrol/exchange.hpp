#pragma once
// What a fleet's robots learn from each other over the radio (patrol.sharing),
// one Exchange per fleet run, called once per cycle with every robot's position
// and the presentations its DCA made in that cycle.
//
//   none:          nothing is sent; no radio draws.
//   presentations: each presentation (mature or semi-mature) is one message to
//                  each other robot; its recipient learns it as it arrives.
//   mcav:          at the first cycle with t_s >= k * mcav_period_s - 1e-9
//                  (k = 1, 2, ...; one send per cycle however many periods it
//                  passed), each robot sends its own cumulative MCAV table
//                  (this cycle's presentations included; sent even when empty)
//                  as one message to each other robot. A recipient keeps the
//                  newest table it applied from each sender and learns only the
//                  difference to it, so a lost table is made up for by the next
//                  one, and a table no newer than one applied is ignored.
//
// Order: cycle() first delivers what is due, then adds this cycle's own
// presentations, then sends. Radio draws go sender ascending, then recipient
// ascending, then message order (a sender's presentations as listed). What a
// robot learns in a cycle is ordered by sender, then by antigen type (mcav) or
// by sending order (presentations). So the outcome depends on the robots'
// indices only, never on the order their controllers were stepped in.
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "dcabot/config/patrol_spec.hpp"
#include "dcabot/dca/dca.hpp"
#include "dcabot/dca/mcav.hpp"
#include "dcabot/patrol/radio.hpp"

namespace dcabot::patrol {

/// What a robot learnt from one sender: one presentation (mature or semi is 1),
/// or an MCAV table's difference for one antigen type.
struct Learnt {
  std::size_t from{0};  ///< the sender's robot index
  dca::AntigenType antigen{0};
  std::uint64_t mature{0};  ///< mature presentations learnt
  std::uint64_t semi{0};    ///< semi-mature presentations learnt
  double k_sum{0};          ///< their k (Presentation::k), summed
  bool operator==(const Learnt&) const = default;
};

class Exchange {
 public:
  /// `radio_seed`: derive_seed(run seed, "radio").
  Exchange(const config::PatrolSpec& spec, std::size_t robots, std::uint64_t radio_seed);

  /// One cycle at t_s (non-decreasing from call to call). `positions` and
  /// `made` hold one entry per robot (std::invalid_argument otherwise).
  void cycle(double t_s, const std::vector<Position>& positions,
             const std::vector<std::vector<dca::Presentation>>& made);

  /// What `robot` learnt in the last cycle(), in the order above.
  const std::vector<Learnt>& learnt(std::size_t robot) const { return learnt_.at(robot); }
  /// The robot's own presentations so far.
  const dca::McavTable& own(std::size_t robot) const { return own_.at(robot); }
  /// Its own presentations plus everything it learnt (a learnt k_sum is added
  /// with the first presentation of its entry).
  const dca::McavTable& merged(std::size_t robot) const { return merged_.at(robot); }

  const RadioCounts& totals() const { return radio_.totals(); }
  /// radio.csv's rows (radio_csv, write_radio_csv), up to the last cycle's second.
  const std::vector<RadioRow>& rows() const { return radio_.rows(); }
  /// Copies delivered by the radio that have not reached their recipient yet.
  std::size_t in_flight() const { return in_flight_.size(); }
  std::size_t robots() const { return robots_; }

 private:
  using Entries = std::map<dca::AntigenType, dca::McavEntry>;
  /// One copy on its way: a presentation, or a sender's table.
  struct Copy {
    std::size_t from{0};
    std::size_t to{0};
    double due_s{0};
    Learnt presentation;
    std::shared_ptr<const Entries> table;  ///< null for a presentation
    std::uint64_t sequence{0};             ///< the table's k (its period)
  };
  /// The newest table a recipient applied from one sender.
  struct Applied {
    std::uint64_t sequence{0};  ///< 0: none yet
    Entries entries;
  };

  void deliver(double t_s);
  void deliver_group(std::vector<Copy>::const_iterator first,
                     std::vector<Copy>::const_iterator last);
  void apply_table(const Copy& newest);
  void send_presentations(double t_s, const std::vector<Position>& positions,
                          const std::vector<std::vector<dca::Presentation>>& made);
  void send_tables(double t_s, const std::vector<Position>& positions);
  void learn(std::size_t robot, const Learnt& learnt);

  config::PatrolSpec spec_;
  std::size_t robots_;
  Radio radio_;
  double last_t_s_;
  std::uint64_t next_period_{1};
  std::vector<Copy> in_flight_;                ///< in sending order
  std::vector<std::vector<Applied>> applied_;  ///< [recipient][sender]
  std::vector<std::vector<Learnt>> learnt_;
  std::vector<dca::McavTable> own_;
  std::vector<dca::McavTable> merged_;
};

}  // namespace dcabot::patrol
