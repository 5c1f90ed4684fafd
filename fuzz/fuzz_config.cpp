// libFuzzer target: arbitrary bytes as a configuration file, with and without an override.
// A ConfigError is the expected answer to bad input; any other exception, a crash or a sanitizer
// report is a bug. Accepted configurations must also survive the round trip through get_value.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "config.hpp"

namespace {

[[noreturn]] void bug(const char* what) {
  std::fprintf(stderr, "fuzz_config: %s\n", what);
  std::abort();
}

void check_round_trip(const jumpsim::Params& p) {
  // Every key prints a value that set_value accepts back unchanged.
  jumpsim::Params q = p;
  for (const jumpsim::KeySpec& k : jumpsim::config_schema()) {
    const std::string v = jumpsim::get_value(p, k.path);
    jumpsim::set_value(q, k.path, v, "round trip");
    if (jumpsim::get_value(q, k.path) != v) bug("get_value/set_value round trip changed a value");
  }
  jumpsim::validate(q, "round trip");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  // The first line, when it looks like KEY=VALUE, doubles as a --set override on the rest.
  std::vector<std::string> overrides;
  if (const auto nl = text.find('\n'); nl != std::string::npos && nl < 200 && text.find('=') < nl)
    overrides.push_back(text.substr(0, nl));
  for (const auto& ov : {std::vector<std::string>{}, overrides}) {
    try {
      const jumpsim::Params p = jumpsim::load_config_string(text, "fuzz.yaml", ov);
      check_round_trip(p);
    } catch (const jumpsim::ConfigError& e) {
      if (std::string(e.what()).empty()) bug("empty ConfigError message");
    } catch (const std::exception& e) {
      std::fprintf(stderr, "fuzz_config: unexpected exception: %s\n", e.what());
      std::abort();
    }
    if (overrides.empty()) break;
  }
  // parse_number on the raw bytes: must never accept a non-finite value.
  if (size < 64) {
    if (const auto v = jumpsim::parse_number(text); v && !(*v - *v == 0)) bug("non-finite number");
  }
  return 0;
}
