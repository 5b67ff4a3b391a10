#pragma once
// occam channels: synchronous, unbuffered, one writer and one reader (rendezvous).
//
// A soft channel follows the T800's internal channel word (databook §1.4.1): the first process
// to arrive leaves its descriptor and deschedules; the second copies the message, reschedules
// the first and carries on. A hard channel (ends on two processors joined by a link) hands the
// message to a Transport instead (link layer); the kernel code is the same either way.
// Messages are priced by their size in bytes, not by their C++ type (simgrid's put(payload, size)).
#include <cstdint>
#include <string>
#include <type_traits>

#include "emulator/occam/process.hpp"

namespace t800emu::occam {

class ChannelBase;

// Moves a message between two processes over something other than shared memory (a link).
class Transport {
 public:
  virtual ~Transport() = default;
  virtual sim::Task output(Process& p, ChannelBase& c, const void* src, std::uint32_t bytes) = 0;
  virtual sim::Task input(Process& p, ChannelBase& c, void* dst, std::uint32_t bytes) = 0;
};

class ChannelBase {
 public:
  ChannelBase(std::string name, std::uint32_t bytes) : name_(std::move(name)), bytes_(bytes) {}
  ChannelBase(const ChannelBase&) = delete;
  ChannelBase& operator=(const ChannelBase&) = delete;
  virtual ~ChannelBase() = default;

  const std::string& name() const { return name_; }
  std::uint32_t message_bytes() const { return bytes_; }
  void set_transport(Transport* t) { transport_ = t; }
  Transport* transport() const { return transport_; }

  // For ALT: is there a writer waiting (so an input would not block)?
  bool output_waiting() const { return writer_ != nullptr || external_ready_; }
  // An ALTing reader enabled on this channel (its enbc found no writer) is marked ready when a
  // writer arrives, and woken if it already waits in altwt.
  void enable_alt(Process& alter) { alter_ = &alter; }
  void disable_alt() { alter_ = nullptr; }
  // A hard channel's receiving link marks data arrived (first byte) for ALT purposes.
  void set_external_ready(bool r);

  std::uint64_t messages = 0;  // completed communications, for reports

 protected:
  // bytes: this communication's length on the wire (an occam counted array, n::a, sends
  // fewer than the largest message); both ends must agree, as in occam.
  sim::Task output_bytes(Process& p, const void* src, std::uint32_t bytes);
  sim::Task input_bytes(Process& p, void* dst, std::uint32_t bytes);
  virtual void copy(void* dst, const void* src) const = 0;

 private:
  void notify_alter();

  std::string name_;
  std::uint32_t bytes_;
  Transport* transport_ = nullptr;
  Process* writer_ = nullptr;  // waiting writer and its message
  const void* writer_src_ = nullptr;
  Process* reader_ = nullptr;  // waiting reader and its destination
  void* reader_dst_ = nullptr;
  Process* alter_ = nullptr;
  bool external_ready_ = false;
};

// A channel carrying T, which is bytes long on the wire (default sizeof(T)).
template <class T>
class Channel final : public ChannelBase {
  static_assert(std::is_copy_assignable_v<T>);

 public:
  explicit Channel(std::string name, std::uint32_t bytes = sizeof(T))
      : ChannelBase(std::move(name), bytes) {}
  sim::Task out(Process& p, T value) { return send(p, std::move(value), message_bytes()); }
  sim::Task in(Process& p, T& dst) { return input_bytes(p, &dst, message_bytes()); }
  // A communication of the first `bytes` of T (at most message_bytes()).
  sim::Task out(Process& p, T value, std::uint32_t bytes) { return send(p, std::move(value), bytes); }
  sim::Task in(Process& p, T& dst, std::uint32_t bytes) { return input_bytes(p, &dst, bytes); }

 private:
  // The value lives in this coroutine's frame until the reader has copied it.
  sim::Task send(Process& p, T value, std::uint32_t bytes) { co_await output_bytes(p, &value, bytes); }
  void copy(void* dst, const void* src) const override {
    *static_cast<T*>(dst) = *static_cast<const T*>(src);
  }
};

}  // namespace t800emu::occam
