#pragma once
// When each configured sensor last delivered, and the message that names the
// one that fell silent: what it is, for how long, and what had been asked of it.
#include <optional>
#include <string>
#include <vector>

namespace dcabot::p3dx {

class SensorWatch {
 public:
  /// A sensor the run needs. Messages read
  /// "<name>: no <item> for <T> s after <requested>; <hint>".
  struct Expected {
    std::string name;       ///< "laser", "sonar", "camera"
    std::string item;       ///< what it delivers: "scan", "reading", "frame"
    std::string requested;  ///< e.g. "the laser was requested over the ARCOS link (...)"
    std::string hint;       ///< what to check; may be empty
  };

  explicit SensorWatch(double timeout_s) : timeout_s_(timeout_s) {}
  /// Returns the sensor's index for heard().
  int expect(Expected sensor);
  /// Starts every clock (at activation): each sensor has timeout_s from now.
  void start(double now_s);
  void heard(int sensor, double now_s);
  /// The message for the first sensor silent for more than timeout_s, if any.
  std::optional<std::string> silent(double now_s) const;
  double timeout_s() const { return timeout_s_; }

 private:
  struct Watched {
    Expected what;
    std::optional<double> last_s;  ///< last delivery, if any since start
  };
  double timeout_s_;
  double start_s_{0};
  std::vector<Watched> sensors_;
};

}  // namespace dcabot::p3dx
