#pragma once
// The robot side of ARCOS, with no simulator in it: one client at a time on a
// listening TCP socket, handshake, CONFIG reply as a simulator, SIPs every
// cycle from a state callback in the units of the emulated model, motion
// commands to a command callback, the watchdog, laser packets on request, and
// a count of every command processed. `dcabot serve` wires it to the sim.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dcabot/motion/arcos_motion.hpp"
#include "dcabot/p3dx/arcos_messages.hpp"
#include "dcabot/p3dx/robot_model.hpp"
#include "dcabot/p3dx/transport.hpp"

namespace dcabot::p3dx {

struct ServedSonar {
  int index{0};     ///< transducer, 0-based
  int range_mm{0};  ///< 0 = no echo
};

/// What the served robot reports each SIP cycle (SI units; the server converts).
struct ServedState {
  double x_m{0}, y_m{0};  ///< odometric position
  double heading_rad{0};
  double left_mps{0}, right_mps{0};  ///< wheel velocities
  bool stalled_left{false}, stalled_right{false};
  double battery_v{13.0};
  std::vector<ServedSonar> sonar;  ///< readings new since the last call
  std::vector<int> laser_mm;       ///< latest full scan (-90..90 deg, 1 deg), empty if none new
};

/// What the client asked the robot to do, as velocities (VEL, RVEL, VEL2,
/// STOP, ESTOP, ENABLE; the motion callback below carries every command).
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
  double sync_timeout_s{5.0};  ///< a connection not synced by then is closed
  /// No whole packet for this long, in any phase (synced, open, half a packet
  /// sent): the connection is closed, so a silent client cannot hold the slot.
  double idle_timeout_s{5.0};
  double wheel_base_m{0.357};  ///< for VEL2
  /// The model emulated: SYNC2 subclass, CONFIG subtype and the units of every SIP field.
  RobotModel model{*find_robot_model(kDefaultServedModel)};
  bool ignore_laser_requests{false};  ///< never send laser packets (commands 35/230 ignored)
  Sync2Reply identity{};              ///< name and class; the subclass is model.name
  ConfigReply config{};               ///< the subtype is model.name
};

/// Commands processed, by name: "SYNC0", "OPEN", "VEL", "ENABLE0", "ENABLE1", "CLOSE", ...
using CommandCounts = std::map<std::string, std::uint64_t>;

/// One client connection, from accept to close.
struct SessionReport {
  std::uint64_t session{0};  ///< 1 for the first
  double duration_s{0};
  std::string ended;  ///< why: "the client closed the link", "no sync within 5 s", ...
  CommandCounts commands;
  std::uint64_t sips_sent{0};
};

struct ServerCallbacks {
  std::function<ServedState()> state;
  std::function<void(const ServedCommand&)> command;
  /// Each motion command for the firmware's motion control (motion::MotionControl),
  /// only while the motors are on and no e-stop holds (the limits always); a
  /// STOP when the watchdog trips, and an ESTOP on ENABLE 0, CLOSE or a lost client.
  std::function<void(const motion::Command&)> motion;
  /// Each command as it is processed: session number, name, integer argument (0 if none).
  std::function<void(std::uint64_t session, const std::string& name, int argument)> processed;
  std::function<void(const SessionReport&)> session_ended;
};

struct ServerStats {
  DecodeStats decode;  ///< summed over all sessions
  std::uint64_t sessions{0};
  std::uint64_t refused{0};        ///< connections turned away while busy
  std::uint64_t sync_timeouts{0};  ///< connections closed for not syncing in time
  std::uint64_t idle_timeouts{0};  ///< connections closed after idle_timeout_s of silence
  std::uint64_t watchdog_stops{0};
  std::uint64_t sips_sent{0};
  CommandCounts commands;  ///< summed over all sessions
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

  SessionReport session_;
  Clock::time_point session_start_{};
  Clock::time_point unsynced_since_{};

  void accept_clients();
  void start_session(std::unique_ptr<FdStream> client);
  void drop_client(const std::string& why);
  void count(const Packet& packet, const char* name, bool as_command);
  bool synced() const { return phase_ == Phase::synced || phase_ == Phase::open; }
  void handle(const Packet& packet);
  void handle_handshake(const Packet& packet);
  void handle_command(const Packet& packet);
  void send(const Bytes& bytes);
  void send_sip();
  void set_command(const ServedCommand& command);
  void forward_motion(const Packet& packet, int arg);
  void motion(motion::Op op, int arg = 0, int arg2 = 0);
  void check_watchdog(Clock::time_point now);
};

}  // namespace dcabot::p3dx
