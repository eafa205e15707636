#pragma once
// what an on_interval callback receives: the state's arrays as read-only numpy arrays over the
// engine's own memory (no copies), valid during the call only (the engine re-sorts and may
// move them afterwards: copy what is kept).
#include "bindings.h"
#include "runner/run_driver.h"

namespace talus::python {

struct PyIntervalView {
  const runner::IntervalView* view = nullptr;  // null once the call is over
  const runner::IntervalView& get() const;     // raises RuntimeError once the call is over
};

}  // namespace talus::python
