// CSV output: the time series (one row per sample and event) and the event table.
// Numbers in shortest round-trip form (exact and deterministic); SI units in every column name.
#pragma once

#include <fmt/format.h>

#include <cstddef>
#include <string>
#include <vector>

#include "simulation.hpp"

namespace jumpsim {

std::string timeseries_header();
// Appends one row (with its '\n') to `out`: at most kMaxTimeseriesRowChars bytes.
void append_timeseries_row(fmt::memory_buffer& out, const Sample& s);

std::string events_header();
std::string events_csv(const std::vector<Event>& events);

// The number format of every CSV file jumpsim writes, byte for byte what fmt's "{}" prints for a
// double (the shortest decimal that reads back as the same double: dragonbox; fixed notation for
// decimal exponents in [-4, 16), else d.ddde±XX), except that 0 and −0 print as "0" and every NaN
// as "nan" ("inf", "-inf" as fmt). Needs kNumberScratchChars bytes of room at `p` (it stores
// fixed-size blocks), returns the end of the number: at most kMaxNumberChars bytes after `p`.
inline constexpr std::size_t kMaxNumberChars = 24;  // -1.2345678901234567e-308
inline constexpr std::size_t kNumberScratchChars = 40;
char* write_number(char* p, double v) noexcept;

inline constexpr std::size_t kMaxTimeseriesRowChars = 1024;

}  // namespace jumpsim
