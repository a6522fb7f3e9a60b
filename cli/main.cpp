// cogddn: the CogDDN Studio command line.
#include <cstdio>

#include "cli/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"CogDDN Studio: demand-driven navigation with dual-process reasoning"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Show help for every command");
  cogddn::cli::add_house_commands(app);
  cogddn::cli::add_match_commands(app);
  cogddn::cli::add_kb_commands(app);
  cogddn::cli::add_kb_build_command(*app.get_subcommand("kb"));
  cogddn::cli::add_run_commands(app);
  cogddn::cli::add_serve_commands(app);
  cogddn::cli::add_eval_commands(app);
  cogddn::cli::add_report_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const cogddn::cli::CommandError& e) {
    std::fprintf(stderr, "cogddn: %s\n", e.message.c_str());
    return e.exit_code;
  }
  return 0;
}
