#include "emulator/host/connection.hpp"

#include <array>
#include <charconv>

#include <utility>  // before Asio: Boost 1.74's awaitable.hpp uses std::exchange without it

#include <boost/asio.hpp>
#include <fmt/format.h>

namespace t800emu::host {

namespace asio = boost::asio;
using asio::ip::tcp;

namespace {

// Runs the context until `done` or the time-out; on a time-out the pending operation is
// cancelled and run to its (aborted) completion, so nothing refers to the caller's state after.
bool run_until(asio::io_context& io, tcp::socket& socket, const bool& done, std::chrono::milliseconds timeout) {
  io.restart();
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!done && std::chrono::steady_clock::now() < deadline) {
    io.run_one_until(deadline);
  }
  if (done) return true;
  boost::system::error_code ignored;
  socket.cancel(ignored);
  io.restart();
  while (!done) io.run_one();
  return false;
}

}  // namespace

Endpoint Endpoint::parse(const std::string& text) {
  Endpoint e;
  std::string port = text;
  if (const auto colon = text.rfind(':'); colon != std::string::npos) {
    e.address = text.substr(0, colon);
    port = text.substr(colon + 1);
    if (e.address.size() >= 2 && e.address.front() == '[' && e.address.back() == ']') e.address = e.address.substr(1, e.address.size() - 2);
    if (e.address.empty()) throw std::invalid_argument(fmt::format("'{}': no address before the ':'", text));
  }
  unsigned value = 0;
  const auto [end, ec] = std::from_chars(port.data(), port.data() + port.size(), value);
  if (port.empty() || ec != std::errc{} || end != port.data() + port.size() || value > 65535) {
    throw std::invalid_argument(fmt::format("'{}': the port must be a number from 0 to 65535", text));
  }
  boost::system::error_code bad;
  (void)asio::ip::make_address(e.address, bad);
  if (bad) throw std::invalid_argument(fmt::format("'{}': '{}' is not an IP address", text, e.address));
  e.port = static_cast<std::uint16_t>(value);
  return e;
}

std::string Endpoint::text() const {
  return address.find(':') != std::string::npos ? fmt::format("[{}]:{}", address, port) : fmt::format("{}:{}", address, port);
}

struct Connection::Impl {
  asio::io_context io;
  tcp::socket socket{io};
  FrameDecoder decoder;
  std::array<std::uint8_t, 4096> chunk{};
};

Connection::Connection(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Connection::~Connection() { close(); }
Connection::Connection(Connection&&) noexcept = default;
Connection& Connection::operator=(Connection&&) noexcept = default;

Connection Connection::connect(const Endpoint& to, std::chrono::milliseconds timeout) {
  auto impl = std::make_unique<Impl>();
  const tcp::endpoint at(asio::ip::make_address(to.address), to.port);
  bool done = false;
  boost::system::error_code result;
  impl->socket.async_connect(at, [&](const boost::system::error_code& ec) {
    result = ec;
    done = true;
  });
  if (!run_until(impl->io, impl->socket, done, timeout)) throw std::runtime_error(fmt::format("cannot connect to {}: timed out", to.text()));
  if (result) throw std::runtime_error(fmt::format("cannot connect to {}: {}", to.text(), result.message()));
  impl->socket.set_option(tcp::no_delay(true));  // one frame a period: Nagle would add its delay to every one
  return Connection(std::move(impl));
}

void Connection::send(const Frame& frame, std::chrono::milliseconds timeout) {
  if (!is_open()) throw PeerClosed("the connection is closed");
  const auto bytes = encode(frame);
  bool done = false;
  boost::system::error_code result;
  asio::async_write(impl_->socket, asio::buffer(bytes), [&](const boost::system::error_code& ec, std::size_t) {
    result = ec;
    done = true;
  });
  if (!run_until(impl_->io, impl_->socket, done, timeout)) throw ProtocolError(ErrorCode::timeout, "the peer did not take a frame in time");
  if (result) throw PeerClosed(fmt::format("the peer went away ({})", result.message()));
}

Frame Connection::receive(std::chrono::milliseconds timeout) {
  if (!is_open()) throw PeerClosed("the connection is closed");
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    if (auto f = impl_->decoder.next()) return std::move(*f);
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) throw ProtocolError(ErrorCode::timeout, "no frame from the peer in time");
    bool done = false;
    boost::system::error_code result;
    std::size_t got = 0;
    impl_->socket.async_read_some(asio::buffer(impl_->chunk), [&](const boost::system::error_code& ec, std::size_t n) {
      result = ec;
      got = n;
      done = true;
    });
    if (!run_until(impl_->io, impl_->socket, done, left)) throw ProtocolError(ErrorCode::timeout, "no frame from the peer in time");
    if (got > 0) impl_->decoder.feed({impl_->chunk.data(), got});
    if (result) {
      if (auto f = impl_->decoder.next()) return std::move(*f);
      const std::size_t cut = impl_->decoder.pending();
      throw PeerClosed(cut > 0 ? fmt::format("the peer closed the connection inside a frame ({} bytes of it had come)", cut)
                               : std::string("the peer closed the connection"));
    }
  }
}

void Connection::refuse(const ProtocolError& fault) {
  try {
    send(Error{fault.code(), fault.what()}, std::chrono::milliseconds(500));
  } catch (const std::exception&) {
    // the peer is gone or stuck: closing is all that is left
  }
  close();
}

void Connection::close() {
  if (!impl_ || !impl_->socket.is_open()) return;
  boost::system::error_code ignored;
  impl_->socket.shutdown(tcp::socket::shutdown_both, ignored);
  impl_->socket.close(ignored);
}

bool Connection::is_open() const { return impl_ && impl_->socket.is_open(); }

std::string Connection::peer() const {
  boost::system::error_code ec;
  const auto at = impl_->socket.remote_endpoint(ec);
  if (ec) return "a closed peer";
  return Endpoint{at.address().to_string(), at.port()}.text();
}

struct Listener::Impl {
  asio::io_context io;
  tcp::acceptor acceptor{io};
};

Listener::Listener(const Endpoint& at) : impl_(std::make_unique<Impl>()) {
  const tcp::endpoint ep(asio::ip::make_address(at.address), at.port);
  boost::system::error_code ec;
  impl_->acceptor.open(ep.protocol(), ec);
  if (!ec) impl_->acceptor.set_option(tcp::acceptor::reuse_address(true), ec);
  if (!ec) impl_->acceptor.bind(ep, ec);
  if (!ec) impl_->acceptor.listen(asio::socket_base::max_listen_connections, ec);
  if (ec) throw std::runtime_error(fmt::format("cannot listen on {}: {}", at.text(), ec.message()));
}

Listener::~Listener() = default;
Listener::Listener(Listener&&) noexcept = default;

std::uint16_t Listener::port() const { return impl_->acceptor.local_endpoint().port(); }

std::optional<Connection> Listener::accept(std::chrono::milliseconds timeout) {
  auto impl = std::make_unique<Connection::Impl>();
  bool done = false;
  boost::system::error_code result;
  // The peer's socket belongs to the connection's own context: each connection runs alone.
  impl_->acceptor.async_accept(impl->socket, [&](const boost::system::error_code& ec) {
    result = ec;
    done = true;
  });
  impl_->io.restart();
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!done && std::chrono::steady_clock::now() < deadline) impl_->io.run_one_until(deadline);
  if (!done) {
    boost::system::error_code ignored;
    impl_->acceptor.cancel(ignored);
    impl_->io.restart();
    while (!done) impl_->io.run_one();
    return std::nullopt;
  }
  if (result) return std::nullopt;
  boost::system::error_code ignored;
  impl->socket.set_option(tcp::no_delay(true), ignored);
  return Connection(std::move(impl));
}

}  // namespace t800emu::host
