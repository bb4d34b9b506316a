#pragma once
// The robot side of ARCOS, with no simulator in it: one client at a time on a
// listening TCP socket, handshake, CONFIG reply as a simulator, SIPs every
// cycle from a state callback, motion commands to a command callback, the
// watchdog, laser packets on request. `dcabot serve` wires it to the sim.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "dcabot/p3dx/arcos_messages.hpp"
#include "dcabot/p3dx/transport.hpp"

namespace dcabot::p3dx {

/// What the served robot reports each SIP cycle.
struct ServedState {
  double x_m{0}, y_m{0};  ///< odometric position
  double heading_rad{0};
  double left_mps{0}, right_mps{0};  ///< wheel velocities
  bool stalled_left{false}, stalled_right{false};
  double battery_v{13.0};
  std::vector<SonarReading> sonar;  ///< readings new since the last call
  std::vector<int> laser_mm;        ///< latest full scan (-90..90 deg, 1 deg), empty if none new
};

/// What the client asked the robot to do.
struct ServedCommand {
  double v_mps{0};
  double omega_radps{0};
  bool motors_enabled{false};
  bool operator==(const ServedCommand&) const = default;
};

struct ServerOptions {
  std::string host{"127.0.0.1"};
  int port{8101};  ///< 0 picks a free port
  double sip_period_s{0.1};
  double watchdog_s{2.0};      ///< no packet for this long: stop
  double wheel_base_m{0.357};  ///< for VEL2
  Sync2Reply identity{};
  ConfigReply config{};
};

struct ServerCallbacks {
  std::function<ServedState()> state;
  std::function<void(const ServedCommand&)> command;
};

struct ServerStats {
  DecodeStats decode;  ///< summed over all sessions
  std::uint64_t sessions{0};
  std::uint64_t refused{0};  ///< connections turned away while busy
  std::uint64_t watchdog_stops{0};
  std::uint64_t sips_sent{0};
};

class ArcosServer {
 public:
  ArcosServer(ServerOptions options, ServerCallbacks callbacks);
  ~ArcosServer();
  int port() const { return listener_.port(); }
  /// One step of the serve loop: waits at most max_wait_s for traffic.
  void poll(double max_wait_s);
  /// Serve until `stop` is set (checked at least every 50 ms).
  void run(const std::atomic<bool>& stop);
  ServerStats stats() const;
  bool has_client() const { return client_ != nullptr; }

 private:
  using Clock = std::chrono::steady_clock;
  enum class Phase { unsynced, sync0, sync1, synced, open };
  ServerOptions options_;
  ServerCallbacks callbacks_;
  TcpListener listener_;
  std::unique_ptr<FdStream> client_;
  Decoder decoder_{is_client_command_id};
  ServerStats stats_;
  Phase phase_{Phase::unsynced};
  ServedCommand command_{};
  bool sonar_on_{true};
  bool estop_{false};
  int laser_mode_{0};  ///< 0 off, 1 -> 0x60, 2 -> 0x61
  Clock::time_point last_packet_{};
  Clock::time_point next_sip_{};
  bool watchdog_tripped_{false};

  void accept_clients();
  void drop_client();
  void handle(const Packet& packet);
  void handle_handshake(const Packet& packet);
  void handle_command(const Packet& packet);
  void send(const Bytes& bytes);
  void send_sip();
  void set_command(const ServedCommand& command);
  void check_watchdog(Clock::time_point now);
};

}  // namespace dcabot::p3dx
