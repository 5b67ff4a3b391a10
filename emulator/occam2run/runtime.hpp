#pragma once
// What an occam 2 program is made of while it runs (docs/occam.md, "Running"): the storage of
// its names, grouped in activations, and the channels its processes meet on.
//
// An activation holds the names of one workspace: a PROC's or FUNCTION's body, a PAR branch or
// one replica of a replicated PAR. Each declared name has a cell there (Decl::cell, given by the
// layout pass): where its value lives, its open dimensions if any, and how the compiled code
// reaches it (its workspace slot). Names of enclosing workspaces are found by the static chain
// (Activation::outer), as occam's scoping needs no more: there is no recursion.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <boost/container/small_vector.hpp>

#include "emulator/occam/channel.hpp"
#include "emulator/occam2/types.hpp"
#include "emulator/t800/workspace.hpp"

namespace t800emu::occam2run {

namespace types = occam2::types;

// The bytes one element of `p` takes in storage (a channel or timer is a pointer).
std::size_t element_bytes(types::Prim p);

// A channel as the interpreter uses it: a message is a run of bytes; each item of a protocol is
// one communication, of its own length (occam on the T800: one `in`/`out` per item). A channel
// may end at an ideal device instead of a process (the console, console.hpp): the instruction's
// cycles are spent and the device takes or gives the bytes at once, with no coroutine.
class ByteChannel final : public occam::ChannelBase {
 public:
  class Device {
   public:
    virtual ~Device() = default;
    virtual void take(const ByteChannel& c, const void* src, std::uint32_t bytes) = 0;  // an output to it
    virtual void give(const ByteChannel& c, void* dst, std::uint32_t bytes) = 0;        // an input from it
  };

  ByteChannel(std::string name, std::uint32_t largest) : ChannelBase(std::move(name), largest) {}
  void set_device(Device* d) { device_ = d; }
  Device* device() const { return device_; }

  class Exchange final : public ChannelBase::Exchange {
   public:
    Exchange(ByteChannel& c, occam::Process& p, const void* src, void* dst, std::uint32_t bytes, bool output)
        : ChannelBase::Exchange(c, p, bytes, output) {
      c.length_ = bytes;
      src_ = src;
      dst_ = dst;
    }
  };
  // One communication: the channel's exchange, or the device's.
  class Transfer {
   public:
    Transfer(ByteChannel& c, occam::Process& p, const void* src, void* dst, std::uint32_t bytes, bool output)
        : c_(c), p_(p), src_(src), dst_(dst), bytes_(bytes), output_(output) {
      if (c.device_ == nullptr) exchange_.emplace(c, p, src, dst, bytes, output);
    }
    bool await_ready() {
      if (exchange_) return exchange_->await_ready();
      p_.charge(output_ ? occam::Operation::output : occam::Operation::input, bytes_);
      if (!p_.spend().await_ready()) return false;
      move();
      return true;
    }
    std::coroutine_handle<> await_suspend(std::coroutine_handle<> h) {
      if (exchange_) return exchange_->await_suspend(h);
      return p_.where().spend(p_, h);
    }
    void await_resume() {
      if (exchange_) exchange_->await_resume();
      else if (!moved_) move();
    }

   private:
    void move() {
      moved_ = true;
      if (output_) c_.device_->take(c_, src_, bytes_);
      else c_.device_->give(c_, dst_, bytes_);
    }
    ByteChannel& c_;
    occam::Process& p_;
    const void* src_;
    void* dst_;
    std::uint32_t bytes_;
    bool output_;
    bool moved_ = false;
    std::optional<Exchange> exchange_;
  };
  Transfer out(occam::Process& p, const void* src, std::uint32_t bytes) { return Transfer(*this, p, src, nullptr, bytes, true); }
  Transfer in(occam::Process& p, void* dst, std::uint32_t bytes) { return Transfer(*this, p, nullptr, dst, bytes, false); }

 private:
  // Both ends of a communication agree on its length (the checker proved the protocols match).
  void copy(void* dst, const void* src) const override { std::memcpy(dst, src, length_); }
  std::uint32_t length_ = 0;
  Device* device_ = nullptr;
};

// How the compiled code reaches a name (docs/cost-model.md, "occam 2 programs"): a local of the
// workspace (`ldl n`, `ldlp n`), a pointer in the workspace (a reference parameter or an
// abbreviation: `ldl n; ldnl 0`), or a constant in the code (a VAL of a constant).
enum class Reach : std::uint8_t { local, pointer, constant };

struct Cell {
  std::byte* data = nullptr;             // the value (an array's first element)
  boost::container::small_vector<std::int64_t, 3> dims;  // an array's dimensions, outermost first (open ones known now)
  std::uint16_t slot = 0;                // its workspace slot (or its pointer's)
  std::int64_t offset = 0;               // a pointer's element, in words (`ldl p; ldnl k`)
  Reach reach = Reach::local;
  bool in_workspace = true;              // an array of up to 8 bytes; a larger one is in vector space
};

class Activation {
 public:
  Activation(int depth, Activation* outer, std::size_t cells, std::size_t storage_bytes, std::uint16_t outer_distance,
             bool static_link)
      : depth_(depth), outer_(outer), cells_(cells), storage_((storage_bytes + 7) / 8 + 1), outer_distance_(outer_distance),
        static_link_(static_link) {}
  Activation(const Activation&) = delete;
  Activation& operator=(const Activation&) = delete;

  int depth() const { return depth_; }
  Activation* outer() const { return outer_; }
  Cell& cell(int i) { return cells_[static_cast<std::size_t>(i)]; }
  std::byte* storage(std::size_t offset) { return reinterpret_cast<std::byte*>(storage_.data()) + offset; }
  // Words between this workspace's pointer and the outer one's (a PAR branch's workspace lies
  // inside its parent's); a PROC's body reaches its definer's names by a static link instead.
  std::uint16_t outer_distance() const { return outer_distance_; }
  bool static_link() const { return static_link_; }
  // The channels declared here, alive until their scope ends.
  std::vector<std::unique_ptr<ByteChannel>> channels;
  // Values that are not variables (a table, a string, an expression used as an array), held
  // until the statement that made them ends.
  std::deque<std::vector<std::byte>> temporaries;

 private:
  int depth_;
  Activation* outer_;
  std::vector<Cell> cells_;
  std::vector<std::uint64_t> storage_;
  std::uint16_t outer_distance_;
  bool static_link_;
};

}  // namespace t800emu::occam2run
