// cogddn: the CogDDN Studio command line.
#include <cstdio>
#include <string>

#include "cli/commands.h"

namespace {

// The subcommands, as a sentence ("house, match, ...").
std::string subcommand_list(const CLI::App& app) {
  std::string out;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    out += (out.empty() ? "" : ", ") + sub->get_name();
  return out;
}

// CLI11 reports a missing subcommand before an unknown word; say what was not understood.
std::string first_unknown(const CLI::App& app, int argc, char** argv) {
  if (argc < 2) return "";
  const std::string first = argv[1];
  if (first == "-h" || first == "--help" || first == "--help-all") return "";
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    if (sub->check_name(first)) return "";
  return first;
}

}  // namespace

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
  cogddn::cli::add_perception_commands(app);
  if (const std::string unknown = first_unknown(app, argc, argv); !unknown.empty()) {
    std::fprintf(stderr, "cogddn: unknown %s \"%s\"; the commands are %s (cogddn --help)\n",
                 unknown[0] == '-' ? "option" : "command", unknown.c_str(),
                 subcommand_list(app).c_str());
    return int(CLI::ExitCodes::ExtrasError);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::RequiredError& e) {
    if (argc < 2) {
      std::fprintf(stderr, "cogddn: give a command: %s (cogddn --help)\n",
                   subcommand_list(app).c_str());
      return e.get_exit_code();
    }
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const cogddn::cli::CommandError& e) {
    std::fprintf(stderr, "cogddn: %s\n", e.message.c_str());
    return e.exit_code;
  }
  return 0;
}
