#pragma once
// The program's console: keyboard, screen and error as ideal devices (docs/occam.md,
// "Running"). A communication with one costs the program its instruction, as with a process
// already waiting at the other end, and never blocks; the keyboard gives its bytes, then 255
// for ever; screen and error keep what the program outputs. They are channels ending at a
// device (ByteChannel::Device), not at a process: none waits for ever, so a program that ends
// leaves nothing blocked behind it.
#include <cstdint>
#include <string>

#include "emulator/occam2run/runtime.hpp"

namespace t800emu::occam2run {

class Console {
 public:
  explicit Console(std::string keyboard_bytes);
  // The screen's and error's bytes appended to strings of the caller's (a run's record).
  Console(std::string keyboard_bytes, std::string& screen, std::string& error);
  Console(const Console&) = delete;
  Console& operator=(const Console&) = delete;

  ByteChannel& keyboard() { return keyboard_; }
  ByteChannel& screen() { return screen_; }
  ByteChannel& error() { return error_; }
  const std::string& screen_output() const { return *screen_out_.text; }
  const std::string& error_output() const { return *error_out_.text; }

 private:
  class Sink final : public ByteChannel::Device {
   public:
    std::string* text = nullptr;
    void take(const ByteChannel& c, const void* src, std::uint32_t bytes) override;
    void give(const ByteChannel& c, void* dst, std::uint32_t bytes) override;
  };
  class Source final : public ByteChannel::Device {
   public:
    explicit Source(std::string t) : text(std::move(t)) {}
    std::string text;
    std::size_t next = 0;
    void take(const ByteChannel& c, const void* src, std::uint32_t bytes) override;
    void give(const ByteChannel& c, void* dst, std::uint32_t bytes) override;
  };
  std::string own_screen_, own_error_;
  Source keyboard_in_;
  Sink screen_out_, error_out_;
  ByteChannel keyboard_{"keyboard", 1}, screen_{"screen", 1}, error_{"error", 1};
};

}  // namespace t800emu::occam2run
