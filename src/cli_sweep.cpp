// Placeholder: the sweep, merge, solve and optimize subcommands (issue 3) are added here.
#include "cli.hpp"

namespace jumpsim {
void add_sweep_commands(CLI::App& /*app*/, int& /*exit_code*/) {}
}  // namespace jumpsim
