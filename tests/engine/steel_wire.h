#pragma once
// the wire the wire tests pull: a steel wire's curve of the shape of those of Thoeni et al. 2013
// (a stiff first segment, a hardening, a plateau before failure); round numbers of our own.
#include "engine/wire_law.h"

namespace talus::testing {

inline WireSpec steel_wire() {
  WireSpec w;
  w.diameter = 0.003;  // unit: m
  w.curve = {{0.002, 2.6e8}, {0.02, 3.2e8}, {0.05, 3.8e8},
             {0.15, 5.1e8},  {0.3, 5.6e8},  {0.35, 5.6e8}};  // (strain, stress in Pa)
  return w;
}

}  // namespace talus::testing
