#pragma once
// the flume's key table: the shared keys (grain, contact, run, report) and its own (flume,
// walls, sample, settling), with its rules; kinds.cpp adds it to the scenario layer's.
#include "scenario/kind_table.h"

namespace talus::flume {

scenario::KindTable kind_table();

}  // namespace talus::flume
