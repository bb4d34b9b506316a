#include "dcabot/p3dx/arcos_client.hpp"

#include <algorithm>
#include <cstdio>

namespace dcabot::p3dx {
namespace {
double seconds(std::chrono::steady_clock::duration d) {
  return std::chrono::duration<double>(d).count();
}
}  // namespace

ArcosClient::ArcosClient(std::unique_ptr<ByteStream> link, ClientOptions options)
    : link_(std::move(link)), options_(options) {}

ArcosClient::~ArcosClient() { disconnect(); }

void ArcosClient::send(const Bytes& bytes) {
  link_->write(bytes);
  last_tx_ = Clock::now();
}

void ArcosClient::pump(double wait_s) {
  std::uint8_t buffer[512];
  const std::size_t n = link_->read(buffer, wait_s);
  decoder_.feed(std::span(buffer, n));
}

std::optional<Packet> ArcosClient::wait_for(std::uint8_t id, double timeout_s) {
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(timeout_s));
  for (;;) {
    while (auto packet = decoder_.next()) {
      last_rx_ = Clock::now();
      if (packet->id == id) return packet;
      absorb(*packet);
    }
    const double left_s = seconds(deadline - Clock::now());
    if (left_s <= 0) return std::nullopt;
    pump(left_s);
  }
}

bool ArcosClient::handshake_once() {
  send(build::sync0());
  if (!wait_for(cmd::sync0, options_.sync_timeout_s)) return false;
  send(build::sync1());
  if (!wait_for(cmd::sync1, options_.sync_timeout_s)) return false;
  send(build::sync2());
  const auto reply = wait_for(cmd::sync2, options_.sync_timeout_s);
  if (!reply) return false;
  identity_ = decode_sync2_reply(*reply);
  return identity_.has_value();
}

void ArcosClient::connect() {
  bool synced = false;
  for (int attempt = 0; attempt < options_.sync_attempts && !synced; ++attempt)
    synced = handshake_once();
  if (!synced)
    throw LinkError("no ARCOS handshake after " + std::to_string(options_.sync_attempts) +
                    " attempts");
  send(build::open());
  send(build::pulse());
  send(build::config());
  if (auto reply = wait_for(sip_id::config, options_.config_timeout_s))
    config_ = decode_config_reply(*reply);
  switch_baud();
  send(build::sonar(true));
  connected_ = true;
  last_rx_ = Clock::now();
}

void ArcosClient::enable_motors() {
  if (!connected_) throw LinkError("not connected");
  send(build::enable(true));
}

void ArcosClient::switch_baud() {
  if (!options_.serial || options_.max_baud <= options_.start_baud) return;
  const int codes[] = {9600, 19200, 38400, 57600, 115200};
  int code = 0;
  for (int i = 0; i < 5; ++i)
    if (codes[i] <= options_.max_baud) code = i;
  send(build::hostbaud(code));
  link_->set_baud(codes[code]);
}

void ArcosClient::request_laser() {
  if (!connected_) throw LinkError("not connected");
  send(build::laser_start_old(-90));
  send(build::laser_end_old(90));
  send(build::laser_increment_old(100));
  send(build::laser_enable_old(1));  // 0x60 packets
}

void ArcosClient::drain() {
  // What arrived while nobody was servicing the link counts as heard: without
  // this, a caller busy for more than link_timeout_s would see a false link loss.
  std::uint8_t buffer[512];
  for (int i = 0; i < 64; ++i) {
    const std::size_t n = link_->read(buffer, 0.0);
    if (n == 0) return;
    decoder_.feed(std::span(buffer, n));
  }
}

void ArcosClient::service(double wait_s) {
  if (!connected_) throw LinkError("not connected");
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(wait_s));
  try {
    drain();
    for (;;) {
      while (auto packet = decoder_.next()) {
        last_rx_ = Clock::now();
        absorb(*packet);
      }
      const auto now = Clock::now();
      if (seconds(now - last_rx_) > options_.link_timeout_s) {
        link_lost_ = true;
        char what[64];
        std::snprintf(what, sizeof what, "no packet from the robot for %.1f s",
                      options_.link_timeout_s);
        throw LinkError(what);
      }
      const bool changed = !motion_sent_ || want_v_mmps_ != sent_v_mmps_ ||
                           want_omega_degps_ != sent_omega_degps_ || want_heading_ != sent_heading_;
      if (changed || seconds(now - last_motion_tx_) >= options_.motion_refresh_s) {
        send(build::vel(want_v_mmps_));
        send(want_heading_ ? encode_int_command(cmd::head, want_omega_degps_)
                           : build::rvel(want_omega_degps_));
        sent_v_mmps_ = want_v_mmps_;
        sent_omega_degps_ = want_omega_degps_;
        sent_heading_ = want_heading_;
        motion_sent_ = true;
        last_motion_tx_ = now;
      } else if (seconds(now - last_tx_) >= options_.pulse_idle_s) {
        send(build::pulse());
      }
      const double left_s = seconds(deadline - now);
      if (left_s <= 0) return;
      pump(std::min(left_s, 0.05));
    }
  } catch (const LinkError&) {
    link_lost_ = true;
    throw;
  }
}

void ArcosClient::set_motion(int v_mmps, int omega_degps) {
  want_v_mmps_ = v_mmps;
  want_omega_degps_ = omega_degps;
  want_heading_ = false;
}

void ArcosClient::set_motion_heading(int v_mmps, int heading_deg) {
  want_v_mmps_ = v_mmps;
  want_omega_degps_ = heading_deg;
  want_heading_ = true;
}

void ArcosClient::send_command(std::uint8_t id, int argument) {
  send(encode_int_command(id, argument));
}

void ArcosClient::estop() {
  want_v_mmps_ = want_omega_degps_ = 0;
  want_heading_ = false;
  send(build::estop());
}

const CloseReport& ArcosClient::disconnect() noexcept {
  if (!connected_) return close_report_;
  connected_ = false;
  want_v_mmps_ = want_omega_degps_ = 0;
  try {
    stop_sequence();
  } catch (const std::exception&) {
    // The link is gone; the firmware watchdog is the last line of defence.
  }
  return close_report_;
}

void ArcosClient::stop_sequence() {
  send(build::stop());
  send(build::vel(0));
  send(build::rvel(0));
  send(build::enable(false));
  link_->drain();
  // A live robot confirms ENABLE 0 in its next SIPs; a silent one cannot.
  if (!link_lost_) close_report_.motors_off_s = wait_motors_off(options_.motors_off_wait_s);
  send(build::close());
  close_report_.sent = true;
  const auto closed_at = Clock::now();
  close_report_.delivered = link_->close_output(link_lost_ ? 0.2 : options_.close_drain_s);
  close_report_.close_s = seconds(Clock::now() - closed_at);
}

std::optional<double> ArcosClient::wait_motors_off(double timeout_s) {
  const auto start = Clock::now();
  const auto deadline =
      start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
  for (;;) {
    while (auto packet = decoder_.next()) {
      auto sip = decode_sip(*packet);
      if (sip && (sip->flags & kFlagMotorsOn) == 0) return seconds(Clock::now() - start);
    }
    const double left_s = seconds(deadline - Clock::now());
    if (left_s <= 0) return std::nullopt;
    pump(std::min(left_s, 0.05));
  }
}

std::vector<Sip> ArcosClient::take_sips() { return std::exchange(sips_, {}); }
std::vector<LinkLaserScan> ArcosClient::take_laser() { return std::exchange(scans_, {}); }

void ArcosClient::absorb(const Packet& packet) {
  if (auto sip = decode_sip(packet)) {
    latest_sip_ = *sip;
    sips_.push_back(std::move(*sip));
  } else if (auto laser = decode_laser(packet)) {
    absorb_laser(*laser);
  } else if (packet.id == sip_id::config) {
    if (auto reply = decode_config_reply(packet)) config_ = reply;
  }
}

void ArcosClient::absorb_laser(const LaserPacket& laser) {
  if (laser.first_index == 0 || static_cast<int>(partial_scan_.size()) != laser.total) {
    partial_scan_.assign(static_cast<std::size_t>(laser.total), 0);
    partial_filled_ = 0;
    if (laser.first_index != 0) return;  // joined mid-scan: wait for the next one
  }
  std::copy(laser.range_mm.begin(), laser.range_mm.end(),
            partial_scan_.begin() + laser.first_index);
  partial_filled_ += static_cast<int>(laser.range_mm.size());
  if (laser.first_index + static_cast<int>(laser.range_mm.size()) == laser.total) {
    if (partial_filled_ == laser.total) scans_.push_back({partial_scan_});
    partial_scan_.clear();
    partial_filled_ = 0;
  }
}

}  // namespace dcabot::p3dx
