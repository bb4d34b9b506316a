#pragma once
// The client side of ARCOS: handshake, OPEN, CONFIG, motors on only when asked
// (after a clean handshake), motion commands with refresh, PULSE keep-alive,
// SIPs and laser packets in, link-loss detection, and a stop sequence that is
// known to have arrived before the link goes.
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dcabot/p3dx/arcos_messages.hpp"
#include "dcabot/p3dx/transport.hpp"

namespace dcabot::p3dx {

struct ClientOptions {
  double sync_timeout_s{0.5};  ///< wait per handshake step
  int sync_attempts{5};
  double config_timeout_s{1.0};   ///< CONFIG reply wait (a robot without one is not a simulator)
  double link_timeout_s{1.0};     ///< no packet this long: link lost
  double motion_refresh_s{0.5};   ///< resend VEL/RVEL at least this often
  double pulse_idle_s{0.5};       ///< PULSE when nothing went out this long
  int start_baud{9600};           ///< serial only
  int max_baud{38400};            ///< serial only: HOSTBAUD up to this after the handshake
  bool serial{false};             ///< the stream is a serial line (HOSTBAUD applies)
  double motors_off_wait_s{0.5};  ///< stop sequence: wait this long for a SIP saying motors off
  double close_drain_s{1.0};      ///< stop sequence: wait this long for the robot to close
};

/// How the stop sequence went, for the log.
struct CloseReport {
  bool sent{false};                    ///< STOP, VEL 0, RVEL 0, ENABLE 0 and CLOSE all written
  std::optional<double> motors_off_s;  ///< a SIP said motors off this long after ENABLE 0
  bool delivered{false};               ///< ByteStream::close_output confirmed delivery
  double close_s{0};                   ///< time from CLOSE to the end of close_output
};

/// A scan assembled from 0x60/0x61 packets; beam i at -90 + i deg.
struct LinkLaserScan {
  std::vector<int> range_mm;
};

class ArcosClient {
 public:
  ArcosClient(std::unique_ptr<ByteStream> link, ClientOptions options);
  ~ArcosClient();
  ArcosClient(const ArcosClient&) = delete;
  ArcosClient& operator=(const ArcosClient&) = delete;

  /// Handshake, OPEN, CONFIG, baud switch, SONAR on; motors stay off. Throws LinkError.
  void connect();
  /// Old simulator laser commands 36, 37, 38 (-90..90 deg at 1 deg), 35 (0x60 packets).
  void request_laser();
  /// ENABLE 1. Throws LinkError.
  void enable_motors();
  /// Read and answer traffic for wait_s. Throws LinkError if the link is lost.
  void service(double wait_s);
  /// Desired motion; sent on change and refreshed by service().
  void set_motion(int v_mmps, int omega_degps);
  /// Desired motion as Aria's action clients steer: VEL and HEAD (an absolute
  /// heading in the robot's own odometry frame, held by its firmware).
  void set_motion_heading(int v_mmps, int heading_deg);
  /// Any command with an integer argument, sent now (MOVE, DHEAD, SETA, ...).
  void send_command(std::uint8_t id, int argument);
  void estop();
  /// The stop sequence: STOP, VEL 0, RVEL 0, ENABLE 0, a wait for a SIP that
  /// says motors off (Aria pauses 100 ms here), CLOSE, then
  /// ByteStream::close_output (a TCP half-close and drain; tcdrain on a
  /// serial line). Idempotent and never throws; the first call's report stays.
  const CloseReport& disconnect() noexcept;

  bool connected() const { return connected_; }
  bool link_lost() const { return link_lost_; }
  const std::optional<Sync2Reply>& identity() const { return identity_; }
  const std::optional<ConfigReply>& config() const { return config_; }
  bool simulator() const { return config_ && is_simulator(*config_); }
  /// Latest SIP, and everything new since the last take_*().
  const std::optional<Sip>& latest_sip() const { return latest_sip_; }
  std::vector<Sip> take_sips();
  std::vector<LinkLaserScan> take_laser();
  const CloseReport& close_report() const { return close_report_; }

 private:
  using Clock = std::chrono::steady_clock;
  std::unique_ptr<ByteStream> link_;
  ClientOptions options_;
  Decoder decoder_{is_robot_packet_id};
  bool connected_{false};
  bool link_lost_{false};
  CloseReport close_report_;
  std::optional<Sync2Reply> identity_;
  std::optional<ConfigReply> config_;
  std::optional<Sip> latest_sip_;
  std::vector<Sip> sips_;
  std::vector<LinkLaserScan> scans_;
  std::vector<int> partial_scan_;
  int partial_filled_{0};
  int want_v_mmps_{0}, want_omega_degps_{0};
  int sent_v_mmps_{0}, sent_omega_degps_{0};
  bool want_heading_{false}, sent_heading_{false};  ///< omega fields hold HEAD's degrees
  bool motion_sent_{false};
  Clock::time_point last_rx_{}, last_tx_{}, last_motion_tx_{};

  void send(const Bytes& bytes);
  std::optional<Packet> wait_for(std::uint8_t id, double timeout_s);
  bool handshake_once();
  void pump(double wait_s);
  void drain();
  void absorb(const Packet& packet);
  void absorb_laser(const LaserPacket& laser);
  void switch_baud();
  void stop_sequence();
  std::optional<double> wait_motors_off(double timeout_s);
};

}  // namespace dcabot::p3dx
