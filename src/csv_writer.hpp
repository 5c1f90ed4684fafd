// CSV output: the time series (one row per sample and event) and the event table.
// Numbers in shortest round-trip form (exact and deterministic); SI units in every column name.
#pragma once

#include <fmt/format.h>

#include <string>
#include <vector>

#include "simulation.hpp"

namespace jumpsim {

std::string timeseries_header();
void append_timeseries_row(fmt::memory_buffer& out, const Sample& s);

std::string events_header();
std::string events_csv(const std::vector<Event>& events);

}  // namespace jumpsim
