#include "dcabot/p3dx/arcos_server.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "dcabot/common/units.hpp"

namespace dcabot::p3dx {
namespace {

double seconds(std::chrono::steady_clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

void add(DecodeStats& to, const DecodeStats& from) {
  to.packets += from.packets;
  to.bad_checksum += from.bad_checksum;
  to.bad_length += from.bad_length;
  to.unknown_id += from.unknown_id;
  to.garbage_bytes += from.garbage_bytes;
}

}  // namespace

ArcosServer::ArcosServer(ServerOptions options, ServerCallbacks callbacks)
    : options_(std::move(options)),
      callbacks_(std::move(callbacks)),
      listener_(options_.host, options_.port) {
  options_.identity.subclass = std::string(options_.model.name);
  options_.config.subtype = std::string(options_.model.name);
}

ArcosServer::~ArcosServer() { drop_client("the server stopped"); }

ServerStats ArcosServer::stats() const {
  ServerStats out = stats_;
  add(out.decode, decoder_.stats());
  if (client_)
    for (const auto& [name, n] : session_.commands) out.commands[name] += n;
  return out;
}

void ArcosServer::run(const std::atomic<bool>& stop) {
  while (!stop.load()) poll(0.05);
  drop_client("the server stopped");
}

void ArcosServer::accept_clients() {
  while (auto incoming = listener_.accept(0.0)) {
    if (client_) {
      ++stats_.refused;  // one client at a time: close the newcomer at once
      continue;
    }
    start_session(std::move(incoming));
  }
}

void ArcosServer::start_session(std::unique_ptr<FdStream> client) {
  client_ = std::move(client);
  ++stats_.sessions;
  decoder_ = Decoder(is_client_command_id);
  phase_ = Phase::unsynced;
  session_start_ = last_packet_ = unsynced_since_ = Clock::now();
  watchdog_tripped_ = false;
  session_ = SessionReport{};
  session_.session = stats_.sessions;
}

void ArcosServer::drop_client(const std::string& why) {
  if (!client_) return;
  add(stats_.decode, decoder_.stats());
  decoder_ = Decoder(is_client_command_id);
  client_.reset();
  phase_ = Phase::unsynced;
  laser_mode_ = 0;
  estop_ = false;
  set_command({});  // a client that vanishes stops the robot
  motion(motion::Op::estop);
  for (const auto& [name, n] : session_.commands) stats_.commands[name] += n;
  session_.duration_s = seconds(Clock::now() - session_start_);
  session_.ended = why;
  if (callbacks_.session_ended) callbacks_.session_ended(session_);
}

void ArcosServer::poll(double max_wait_s) {
  accept_clients();
  if (!client_) {
    // Nobody connected: wait for one, but keep the robot stopped.
    if (auto incoming = listener_.accept(max_wait_s)) start_session(std::move(incoming));
    return;
  }
  try {
    const auto now = Clock::now();
    double wait_s = max_wait_s;
    if (phase_ == Phase::open) wait_s = std::clamp(seconds(next_sip_ - now), 0.0, max_wait_s);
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
    if (!synced() && seconds(Clock::now() - unsynced_since_) > options_.sync_timeout_s) {
      ++stats_.sync_timeouts;  // a silent connection must not hold the only client slot
      char why[64];
      std::snprintf(why, sizeof why, "no sync within %.1f s", options_.sync_timeout_s);
      drop_client(why);
      return;
    }
    if (seconds(Clock::now() - last_packet_) > options_.idle_timeout_s) {
      ++stats_.idle_timeouts;  // in every phase: the watchdog stopped it, now free the slot
      char why[64];
      std::snprintf(why, sizeof why, "no packet for %.1f s", options_.idle_timeout_s);
      drop_client(why);
      return;
    }
    check_watchdog(Clock::now());
    if (phase_ == Phase::open && Clock::now() >= next_sip_) send_sip();
  } catch (const LinkClosed&) {
    drop_client("the client closed the link");
  } catch (const LinkError& e) {
    drop_client(e.what());
  }
}

void ArcosServer::send(const Bytes& bytes) {
  if (client_) client_->write(bytes);
}

void ArcosServer::count(const Packet& packet, const char* name, bool as_command) {
  std::string key = name;
  if (packet.id == cmd::enable && as_command)
    key += command_int(packet).value_or(0) != 0 ? "1" : "0";
  ++session_.commands[key];
  if (callbacks_.processed)
    callbacks_.processed(session_.session, key, command_int(packet).value_or(0));
}

void ArcosServer::handle(const Packet& packet) {
  if (phase_ == Phase::open || (phase_ == Phase::synced && packet.id != cmd::sync0)) {
    count(packet, command_name(packet.id), true);
    handle_command(packet);
  } else {
    static const char* const kSync[] = {"SYNC0", "SYNC1", "SYNC2"};
    count(packet, packet.id <= 2 ? kSync[packet.id] : command_name(packet.id), false);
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
      unsynced_since_ = Clock::now();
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
      next.omega_radps = deg_to_rad(arg);
      break;
    case cmd::vel2: {
      const auto [left, right] = vel2_wheels_mmps(arg, options_.model.vel2_divisor_mmps);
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
      if (!options_.ignore_laser_requests) laser_mode_ = std::clamp(arg, 0, 2);
      break;
    default:
      break;  // PULSE, HOSTBAUD (no line rate on TCP), limits, ...: accepted, nothing to do
  }
  // Motion only moves a robot whose motors are on, and not after an e-stop.
  if (!next.motors_enabled || (estop_ && packet.id != cmd::enable))
    next.v_mps = next.omega_radps = 0;
  if (packet.id == cmd::enable && next.motors_enabled) estop_ = false;
  forward_motion(packet, arg);
  set_command(next);
}

void ArcosServer::motion(motion::Op op, int arg, int arg2) {
  if (op != motion::Op::stop && op != motion::Op::estop) watchdog_tripped_ = false;
  if (callbacks_.motion) callbacks_.motion({op, arg, arg2});
}

void ArcosServer::forward_motion(const Packet& packet, int arg) {
  using motion::Op;
  switch (packet.id) {  // the limits are settings: taken whatever the motors do
    case cmd::setv:
      return motion(Op::setv, arg);
    case cmd::setrv:
      return motion(Op::setrv, arg);
    case cmd::seta:
      return motion(Op::seta, arg);
    case cmd::setra:
      return motion(Op::setra, arg);
    case cmd::close:
      return motion(Op::estop);
    case cmd::enable:
      if (arg == 0) motion(Op::estop);
      return;
    case cmd::estop:
      return motion(Op::estop);
    default:
      break;
  }
  if (!command_.motors_enabled || estop_) return;
  switch (packet.id) {
    case cmd::vel:
      return motion(Op::vel, arg);
    case cmd::rvel:
      return motion(Op::rvel, arg);
    case cmd::rotate:
      return motion(Op::rotate, arg);
    case cmd::head:
      return motion(Op::head, arg);
    case cmd::dhead:
      return motion(Op::dhead, arg);
    case cmd::move:
      return motion(Op::move, arg);
    case cmd::stop:
      return motion(Op::stop);
    case cmd::vel2: {
      const auto [left, right] = vel2_wheels_mmps(arg, options_.model.vel2_divisor_mmps);
      return motion(Op::vel2, left, right);
    }
    default:
      return;
  }
}

void ArcosServer::set_command(const ServedCommand& command) {
  const bool changed = !(command == command_);
  command_ = command;
  if (command.v_mps != 0 || command.omega_radps != 0) watchdog_tripped_ = false;
  if (changed && callbacks_.command) callbacks_.command(command_);
}

void ArcosServer::check_watchdog(Clock::time_point now) {
  const double silent_s = seconds(now - last_packet_);
  if (silent_s < options_.watchdog_s || watchdog_tripped_) return;
  watchdog_tripped_ = true;
  motion(motion::Op::stop);  // the firmware stops whatever it was doing (MOVE, HEAD, ...)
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
  const RobotModel& m = options_.model;
  Sip sip;
  sip.x_raw = m.position_raw(state.x_m);
  sip.y_raw = m.position_raw(state.y_m);
  sip.th_raw = m.heading_raw(state.heading_rad);
  sip.left_vel_raw = m.velocity_raw(state.left_mps);
  sip.right_vel_raw = m.velocity_raw(state.right_mps);
  sip.moving = sip.left_vel_raw != 0 || sip.right_vel_raw != 0;
  sip.battery_dv = static_cast<int>(std::lround(state.battery_v * 10.0));
  sip.stall_bumpers =
      (state.stalled_left ? kStallLeft : 0U) | (state.stalled_right ? kStallRight : 0U);
  sip.flags = (command_.motors_enabled ? kFlagMotorsOn : 0U) | (sonar_on_ ? kFlagSonarArrays : 0U) |
              (estop_ ? kFlagEstop : 0U);
  if (sonar_on_)
    for (const ServedSonar& s : state.sonar)
      sip.sonar.push_back({s.index, m.range_raw(s.range_mm)});
  send(encode_packet(encode_sip(sip)));
  ++stats_.sips_sent;
  ++session_.sips_sent;
  if (laser_mode_ != 0 && !state.laser_mm.empty()) {
    for (const Packet& p :
         encode_laser_scan(state.laser_mm, laser_mode_ == 2, sip.x_raw, sip.y_raw, sip.th_raw))
      send(encode_packet(p));
  }
}

}  // namespace dcabot::p3dx
