// `tracer`: a ray tracer built around filtered texture lookup. See README.md for the commands.
#include <cstdio>
#include <exception>

#include "texture/core/error.h"
#include "cli/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"tracer: a ray tracer built around filtered texture lookup"};
  app.require_subcommand(1);
  tt::add_texinfo_command(app);
  tt::add_lookup_command(app);
  tt::add_render_command(app);
  tt::add_compare_command(app);
  tt::add_filters_command(app);
  tt::add_footprint_command(app);
  tt::add_merge_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const tt::Error& e) {
    std::fprintf(stderr, "tracer: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tracer: internal error: %s\n", e.what());
    return 2;
  }
  return 0;
}
