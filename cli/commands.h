#pragma once
// The subcommands of `tracer`. Each registers itself on the app and runs when selected; a command
// reports bad input by throwing tt::Error, which main turns into one message and exit status 1.
#include <CLI/CLI.hpp>

namespace tt {

void add_texinfo_command(CLI::App& app);
void add_lookup_command(CLI::App& app);
void add_render_command(CLI::App& app);
void add_compare_command(CLI::App& app);
void add_filters_command(CLI::App& app);
void add_footprint_command(CLI::App& app);
void add_merge_command(CLI::App& app);

}  // namespace tt
