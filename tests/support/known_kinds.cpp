// linked into the tests that read flume scenarios: the kinds talus knows are added before any
// test runs, as talus's main adds them.
#include "kinds/kinds.h"

namespace {

const bool added = (talus::kinds::add_known_kinds(), true);

}  // namespace
