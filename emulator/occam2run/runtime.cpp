#include "emulator/occam2run/runtime.hpp"

namespace t800emu::occam2run {

std::size_t element_bytes(types::Prim p) {
  switch (p) {
    case types::Prim::Bool:
    case types::Prim::Byte: return 1;
    case types::Prim::Int16: return 2;
    case types::Prim::Int:
    case types::Prim::Int32:
    case types::Prim::Real32: return 4;
    case types::Prim::Int64:
    case types::Prim::Real64:
    case types::Prim::Chan:
    case types::Prim::Timer: return 8;
  }
  return 8;
}

}  // namespace t800emu::occam2run
