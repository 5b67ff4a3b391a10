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

  // co_await of one communication without a coroutine frame in the common case: a soft
  // channel whose instruction's cycles can be spent at once (Process::SpendAwaiter) either
  // meets the other process there and carries on, or deschedules in await_suspend. Otherwise
  // (a transport, or cycles that must wait for the CPU) a coroutine runs the rest.
  class Exchange {
   public:
    bool await_ready();
    std::coroutine_handle<> await_suspend(std::coroutine_handle<> h);
    void await_resume() {
      rest_.await_resume();  // rethrows what the rest threw, if it ran
    }

   protected:
    Exchange(ChannelBase& c, Process& p, std::uint32_t bytes, bool output)
        : c_(c), p_(p), bytes_(bytes), output_(output) {}
    ChannelBase& c_;
    Process& p_;
    const void* src_ = nullptr;  // the message (output)
    void* dst_ = nullptr;        // where it goes (input)

   private:
    std::uint32_t bytes_;
    bool output_;
    bool blocks_ = false;  // await_ready found nobody: await_suspend deschedules
    sim::Task rest_;       // the general path, when taken
  };

 protected:
  // bytes: this communication's length on the wire (an occam counted array, n::a, sends
  // fewer than the largest message); both ends must agree, as in occam.
  sim::Task output_bytes(Process& p, const void* src, std::uint32_t bytes);
  sim::Task input_bytes(Process& p, void* dst, std::uint32_t bytes);
  virtual void copy(void* dst, const void* src) const = 0;

 private:
  // The soft channel's rendezvous, once the instruction's cycles are spent: true if the other
  // process was there (the message has moved), false if p must wait (it is registered).
  bool output_meets(Process& p, const void* src);
  bool input_meets(Process& p, void* dst);
  sim::Task output_rest(Process& p, const void* src);  // spend, then meet or wait
  sim::Task input_rest(Process& p, void* dst);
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

  // c ! value: the value lives in the awaiter (in the awaiting frame) until the reader has it.
  class Output final : public Exchange {
   public:
    Output(Channel& c, Process& p, T value, std::uint32_t bytes) : Exchange(c, p, bytes, true), value_(std::move(value)) {}
    bool await_ready() {
      src_ = &value_;
      return Exchange::await_ready();
    }

   private:
    T value_;
  };
  // c ! register: the message is read when the reader takes it, not when the output starts, so
  // a reader arriving later gets what the register holds then (a device register: the
  // environment's sensors, whose latest sample a late controller reads).
  class OutputFrom final : public Exchange {
   public:
    OutputFrom(Channel& c, Process& p, const T& reg, std::uint32_t bytes) : Exchange(c, p, bytes, true) { src_ = &reg; }
  };
  class Input final : public Exchange {
   public:
    Input(Channel& c, Process& p, T& dst, std::uint32_t bytes) : Exchange(c, p, bytes, false) { dst_ = &dst; }
  };

  Output out(Process& p, T value) { return Output(*this, p, std::move(value), message_bytes()); }
  Input in(Process& p, T& dst) { return Input(*this, p, dst, message_bytes()); }
  OutputFrom out_from(Process& p, const T& reg) { return OutputFrom(*this, p, reg, message_bytes()); }
  // A communication of the first `bytes` of T (at most message_bytes()).
  Output out(Process& p, T value, std::uint32_t bytes) { return Output(*this, p, std::move(value), bytes); }
  Input in(Process& p, T& dst, std::uint32_t bytes) { return Input(*this, p, dst, bytes); }

 private:
  void copy(void* dst, const void* src) const override {
    *static_cast<T*>(dst) = *static_cast<const T*>(src);
  }
};

}  // namespace t800emu::occam
