#include "emulator/occam2run/console.hpp"

#include "emulator/occam/usage_error.hpp"

namespace t800emu::occam2run {

Console::Console(std::string keyboard_bytes) : Console(std::move(keyboard_bytes), own_screen_, own_error_) {}

Console::Console(std::string keyboard_bytes, std::string& screen, std::string& error) : keyboard_in_(std::move(keyboard_bytes)) {
  screen_out_.text = &screen;
  error_out_.text = &error;
  keyboard_.set_device(&keyboard_in_);
  keyboard_.set_external_ready(true);  // a byte is always there (an ALT's guard is ready)
  screen_.set_device(&screen_out_);
  error_.set_device(&error_out_);
}

void Console::Sink::take(const ByteChannel&, const void* src, std::uint32_t bytes) { text->append(static_cast<const char*>(src), bytes); }
void Console::Sink::give(const ByteChannel& c, void*, std::uint32_t) {
  throw occam::UsageError("input from " + c.name() + ", which is an output of the console");
}

void Console::Source::give(const ByteChannel&, void* dst, std::uint32_t bytes) {
  auto* out = static_cast<unsigned char*>(dst);
  for (std::uint32_t i = 0; i < bytes; ++i) out[i] = next < text.size() ? static_cast<unsigned char>(text[next++]) : 255;
}
void Console::Source::take(const ByteChannel& c, const void*, std::uint32_t) {
  throw occam::UsageError("output to " + c.name() + ", which is an input of the console");
}

}  // namespace t800emu::occam2run
