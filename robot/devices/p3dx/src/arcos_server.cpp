#include "dcabot/p3dx/arcos_server.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace dcabot::p3dx {
namespace {
constexpr double kDegToRad = std::numbers::pi / 180.0;
}

ArcosServer::ArcosServer(ServerOptions options, ServerCallbacks callbacks)
    : options_(std::move(options)),
      callbacks_(std::move(callbacks)),
      listener_(options_.host, options_.port) {}

ArcosServer::~ArcosServer() { drop_client(); }

ServerStats ArcosServer::stats() const {
  ServerStats out = stats_;
  const DecodeStats& live = decoder_.stats();
  out.decode.packets += live.packets;
  out.decode.bad_checksum += live.bad_checksum;
  out.decode.bad_length += live.bad_length;
  out.decode.unknown_id += live.unknown_id;
  out.decode.garbage_bytes += live.garbage_bytes;
  return out;
}

void ArcosServer::run(const std::atomic<bool>& stop) {
  while (!stop.load()) poll(0.05);
  drop_client();
}

void ArcosServer::accept_clients() {
  while (auto incoming = listener_.accept(0.0)) {
    if (client_) {
      ++stats_.refused;  // one client at a time: close the newcomer at once
      continue;
    }
    client_ = std::move(incoming);
    ++stats_.sessions;
    decoder_ = Decoder(is_client_command_id);
    phase_ = Phase::unsynced;
    last_packet_ = Clock::now();
    watchdog_tripped_ = false;
  }
}

void ArcosServer::drop_client() {
  if (!client_) return;
  const DecodeStats& s = decoder_.stats();
  stats_.decode.packets += s.packets;
  stats_.decode.bad_checksum += s.bad_checksum;
  stats_.decode.bad_length += s.bad_length;
  stats_.decode.unknown_id += s.unknown_id;
  stats_.decode.garbage_bytes += s.garbage_bytes;
  decoder_ = Decoder(is_client_command_id);
  client_.reset();
  phase_ = Phase::unsynced;
  laser_mode_ = 0;
  estop_ = false;
  set_command({});  // a client that vanishes stops the robot
}

void ArcosServer::poll(double max_wait_s) {
  accept_clients();
  if (!client_) {
    // Nobody connected: wait for one, but keep the robot stopped.
    if (auto incoming = listener_.accept(max_wait_s)) {
      client_ = std::move(incoming);
      ++stats_.sessions;
      decoder_ = Decoder(is_client_command_id);
      phase_ = Phase::unsynced;
      last_packet_ = Clock::now();
      watchdog_tripped_ = false;
    }
    return;
  }
  try {
    const auto now = Clock::now();
    double wait_s = max_wait_s;
    if (phase_ == Phase::open) {
      wait_s = std::clamp(std::chrono::duration<double>(next_sip_ - now).count(), 0.0, max_wait_s);
    }
    std::uint8_t buffer[512];
    const std::size_t n = client_->read(buffer, wait_s);
    decoder_.feed(std::span(buffer, n));
    while (client_) {
      auto packet = decoder_.next();
      if (!packet) break;
      last_packet_ = Clock::now();
      handle(*packet);
    }
    if (!client_) return;
    check_watchdog(Clock::now());
    if (phase_ == Phase::open && Clock::now() >= next_sip_) send_sip();
  } catch (const LinkError&) {
    drop_client();
  }
}

void ArcosServer::send(const Bytes& bytes) {
  if (client_) client_->write(bytes);
}

void ArcosServer::handle(const Packet& packet) {
  if (phase_ == Phase::open || (phase_ == Phase::synced && packet.id != cmd::sync0)) {
    handle_command(packet);
  } else {
    handle_handshake(packet);
  }
}

void ArcosServer::handle_handshake(const Packet& packet) {
  // Echo SYNC0 and SYNC1, answer SYNC2; out of order restarts the sequence.
  if (packet.id == cmd::sync0) {
    send(encode_packet(cmd::sync0));
    phase_ = Phase::sync0;
  } else if (packet.id == cmd::sync1 && phase_ == Phase::sync0) {
    send(encode_packet(cmd::sync1));
    phase_ = Phase::sync1;
  } else if (packet.id == cmd::sync2 && phase_ == Phase::sync1) {
    send(encode_packet(encode_sync2_reply(options_.identity)));
    phase_ = Phase::synced;
  } else {
    phase_ = Phase::unsynced;
  }
}

void ArcosServer::handle_command(const Packet& packet) {
  const int arg = command_int(packet).value_or(0);
  ServedCommand next = command_;
  switch (packet.id) {
    case cmd::open:
      phase_ = Phase::open;
      next_sip_ = Clock::now();
      break;
    case cmd::close:
      phase_ = Phase::unsynced;
      laser_mode_ = 0;
      next = {};
      break;
    case cmd::enable:
      next.motors_enabled = arg != 0;
      if (!next.motors_enabled) next.v_mps = next.omega_radps = 0;
      break;
    case cmd::vel:
      next.v_mps = arg / 1000.0;
      break;
    case cmd::rvel:
      next.omega_radps = arg * kDegToRad;
      break;
    case cmd::vel2: {
      const auto [left, right] = vel2_wheels_mmps(arg);
      next.v_mps = (left + right) / 2000.0;
      next.omega_radps = (right - left) / 1000.0 / options_.wheel_base_m;
      break;
    }
    case cmd::stop:
      next.v_mps = next.omega_radps = 0;
      break;
    case cmd::estop:
      estop_ = true;
      next.v_mps = next.omega_radps = 0;
      break;
    case cmd::sonar:
      sonar_on_ = arg != 0;
      break;
    case cmd::config:
      send(encode_packet(encode_config_reply(options_.config)));
      break;
    case cmd::laser_enable_old:
    case cmd::laser_enable:
      laser_mode_ = std::clamp(arg, 0, 2);
      break;
    default:
      break;  // PULSE, HOSTBAUD (no line rate on TCP), limits, ...: accepted, nothing to do
  }
  // Motion only moves a robot whose motors are on, and not after an e-stop.
  if (!next.motors_enabled || (estop_ && packet.id != cmd::enable))
    next.v_mps = next.omega_radps = 0;
  if (packet.id == cmd::enable && next.motors_enabled) estop_ = false;
  set_command(next);
}

void ArcosServer::set_command(const ServedCommand& command) {
  const bool changed = !(command == command_);
  command_ = command;
  if (command.v_mps != 0 || command.omega_radps != 0) watchdog_tripped_ = false;
  if (changed && callbacks_.command) callbacks_.command(command_);
}

void ArcosServer::check_watchdog(Clock::time_point now) {
  const double silent_s = std::chrono::duration<double>(now - last_packet_).count();
  if (silent_s < options_.watchdog_s || watchdog_tripped_) return;
  watchdog_tripped_ = true;
  if (command_.v_mps != 0 || command_.omega_radps != 0) {
    ++stats_.watchdog_stops;
    ServedCommand stopped = command_;
    stopped.v_mps = stopped.omega_radps = 0;
    set_command(stopped);
  }
}

void ArcosServer::send_sip() {
  next_sip_ += std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(options_.sip_period_s));
  if (next_sip_ < Clock::now()) next_sip_ = Clock::now();  // never burst to catch up
  ServedState state = callbacks_.state ? callbacks_.state() : ServedState{};
  Sip sip;
  sip.x_mm = wrap_position_mm(state.x_m);
  sip.y_mm = wrap_position_mm(state.y_m);
  sip.th = th_from_rad(state.heading_rad);
  sip.left_mmps = static_cast<int>(std::lround(state.left_mps * 1000.0));
  sip.right_mmps = static_cast<int>(std::lround(state.right_mps * 1000.0));
  sip.moving = sip.left_mmps != 0 || sip.right_mmps != 0;
  sip.battery_dv = static_cast<int>(std::lround(state.battery_v * 10.0));
  sip.stall_bumpers =
      (state.stalled_left ? kStallLeft : 0U) | (state.stalled_right ? kStallRight : 0U);
  sip.flags = (command_.motors_enabled ? kFlagMotorsOn : 0U) | (sonar_on_ ? kFlagSonarArrays : 0U) |
              (estop_ ? kFlagEstop : 0U);
  if (sonar_on_) sip.sonar = std::move(state.sonar);
  send(encode_packet(encode_sip(sip)));
  ++stats_.sips_sent;
  if (laser_mode_ != 0 && !state.laser_mm.empty()) {
    for (const Packet& p :
         encode_laser_scan(state.laser_mm, laser_mode_ == 2, sip.x_mm, sip.y_mm, sip.th))
      send(encode_packet(p));
  }
}

}  // namespace dcabot::p3dx
