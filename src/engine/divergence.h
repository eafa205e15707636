#pragma once
// the divergence guard: a non-finite pose or velocity, or an overlap beyond a fraction of the
// smaller radius, means the step is too large for the contacts (or the input is wrong).
// cost: one pass over bodies and pairs; the runner calls it once per sampling interval.
#include <string>

#include "engine/state.h"

namespace talus {

struct Divergence {
  bool found = false;
  Index body = 0;            // the body at fault (its stable id)
  double overlap_ratio = 0;  // overlap / smaller radius, when an overlap is the cause
  std::string what;          // a sentence naming the body and the cause
};

// the largest accepted overlap / smaller radius of a run: impacts at 4 m/s reach ~3 %, so a
// fifth is a step too large for the contacts, not a hard impact.
constexpr double default_overlap_limit = 0.2;

// overlap_limit: the largest accepted overlap / smaller radius.
Divergence check_divergence(const State& state, double overlap_limit = default_overlap_limit);

}  // namespace talus
