#pragma once
// The client side of ARCOS: handshake, OPEN, CONFIG, motors on only after a
// clean handshake, motion commands with refresh, PULSE keep-alive, SIPs and
// laser packets in, link-loss detection, and a safe disconnect.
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
  double config_timeout_s{1.0};  ///< CONFIG reply wait (a robot without one is not a simulator)
  double link_timeout_s{1.0};    ///< no packet this long: link lost
  double motion_refresh_s{0.5};  ///< resend VEL/RVEL at least this often
  double pulse_idle_s{0.5};      ///< PULSE when nothing went out this long
  int start_baud{9600};          ///< serial only
  int max_baud{38400};           ///< serial only: HOSTBAUD up to this after the handshake
  bool serial{false};            ///< the stream is a serial line (HOSTBAUD applies)
  bool laser_over_link{true};    ///< ask a simulator for its laser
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

  /// Handshake, OPEN, CONFIG, baud switch, SONAR on, then motors on. Throws LinkError.
  void connect();
  /// Read and answer traffic for wait_s. Throws LinkError if the link is lost.
  void service(double wait_s);
  /// Desired motion; sent on change and refreshed by service().
  void set_motion(int v_mmps, int omega_degps);
  /// STOP plus zero velocities, now.
  void stop();
  void estop();
  /// stop, ENABLE 0, CLOSE. Idempotent and never throws.
  void disconnect();

  bool connected() const { return connected_; }
  bool link_lost() const { return link_lost_; }
  const std::optional<Sync2Reply>& identity() const { return identity_; }
  const std::optional<ConfigReply>& config() const { return config_; }
  bool simulator() const { return config_ && is_simulator(*config_); }
  /// Latest SIP, and everything new since the last take_*().
  const std::optional<Sip>& latest_sip() const { return latest_sip_; }
  std::vector<Sip> take_sips();
  std::vector<LinkLaserScan> take_laser();
  const DecodeStats& decode_stats() const { return decoder_.stats(); }

 private:
  using Clock = std::chrono::steady_clock;
  std::unique_ptr<ByteStream> link_;
  ClientOptions options_;
  Decoder decoder_{is_robot_packet_id};
  bool connected_{false};
  bool motors_on_{false};
  bool link_lost_{false};
  std::optional<Sync2Reply> identity_;
  std::optional<ConfigReply> config_;
  std::optional<Sip> latest_sip_;
  std::vector<Sip> sips_;
  std::vector<LinkLaserScan> scans_;
  std::vector<int> partial_scan_;
  int partial_filled_{0};
  int want_v_mmps_{0}, want_omega_degps_{0};
  int sent_v_mmps_{0}, sent_omega_degps_{0};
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
  void request_laser();
};

}  // namespace dcabot::p3dx
