#pragma once
// One TCP connection of the host link, frame by frame, with every wait bounded: the emulator's
// side of `serve` and the plant's side of `plant --connect` both block on one frame at a time,
// so the connection drives its own io_context for at most the time-out given and no thread is
// left behind (docs/host-protocol.md).
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "emulator/host/frame.hpp"

namespace t800emu::host {

// The peer went away: it closed the connection (mid-frame or between frames) or it reset it.
class PeerClosed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An address and port as the command line gives it: "127.0.0.1:5000", "[::1]:5000", or a port
// alone for loopback. Throws std::invalid_argument with what is wrong.
struct Endpoint {
  std::string address = "127.0.0.1";
  std::uint16_t port = 0;
  static Endpoint parse(const std::string& text);
  std::string text() const;
};

class Connection {
 public:
  ~Connection();
  Connection(Connection&&) noexcept;
  Connection& operator=(Connection&&) noexcept;

  // Connects to a listening peer within the time-out; throws std::runtime_error if it cannot.
  static Connection connect(const Endpoint& to, std::chrono::milliseconds timeout);

  // Writes one frame; throws PeerClosed if the peer has gone, ProtocolError(timeout) if it does
  // not take the bytes in time (a peer that stopped reading).
  void send(const Frame& frame, std::chrono::milliseconds timeout);
  // The next frame; throws ProtocolError for a bad one or a time-out, PeerClosed if the peer
  // closed first.
  Frame receive(std::chrono::milliseconds timeout);
  // Answers a protocol fault with its error frame (best effort) and closes.
  void refuse(const ProtocolError& fault);
  void close();
  bool is_open() const;
  std::string peer() const;  // "127.0.0.1:40312", for the log

  struct Impl;

 private:
  explicit Connection(std::unique_ptr<Impl> impl);
  friend class Listener;
  std::unique_ptr<Impl> impl_;
};

// A listening socket; the serving side accepts one peer at a time.
class Listener {
 public:
  explicit Listener(const Endpoint& at);  // throws std::runtime_error (address in use, ...)
  ~Listener();
  Listener(Listener&&) noexcept;
  // The port actually bound (the port asked for, or the one the system chose for port 0).
  std::uint16_t port() const;
  // The next peer, or nothing if none came within the time-out (so a caller can check a stop flag).
  std::optional<Connection> accept(std::chrono::milliseconds timeout);

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace t800emu::host
