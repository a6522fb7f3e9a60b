// Each command group registers its subcommands on the root app.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace cogddn::cli {

void add_house_commands(CLI::App& app);
void add_match_commands(CLI::App& app);       // match, match eval (cmd_match.cpp)
void add_kb_commands(CLI::App& app);          // kb list, show, export (cmd_kb.cpp)
void add_run_commands(CLI::App& app);         // run (cmd_run.cpp)
void add_serve_commands(CLI::App& app);       // serve (cmd_serve.cpp)
void add_eval_commands(CLI::App& app);        // eval (cmd_eval.cpp)
void add_report_commands(CLI::App& app);      // report, report merge (cmd_report.cpp)
void add_kb_build_command(CLI::App& kb);      // kb build (cmd_kb_build.cpp)
void add_perception_commands(CLI::App& app);  // perception dataset, coco (cmd_perception.cpp)

// Subcommands of `cogddn house` that live in their own files.
void add_house_gen_commands(CLI::App& house);     // gen, stats      (cmd_house_gen.cpp)
void add_house_render_commands(CLI::App& house);  // render          (cmd_house_render.cpp)

// --hidden-objects procthor|none on a command that generates houses: `hidden` is set false
// for none (":nohidden" houses, generator version 1).
inline void add_hidden_objects_option(CLI::App* command, bool& hidden) {
  command
      ->add_option_function<std::string>(
          "--hidden-objects", [&hidden](const std::string& v) { hidden = v != "none"; },
          "Small objects inside fridges and boxes of generated houses: procthor (ProcTHOR's "
          "share, 3.7 % of small objects; the default) or none (generator version 1's houses)")
      ->check(CLI::IsMember({"procthor", "none"}));
}

// Thrown by a command to end with a message and exit status (kept out of library code).
struct CommandError {
  std::string message;
  int exit_code = 1;
};

// "a, b,c" -> {"a", "b", "c"} (spaces dropped, empty parts skipped).
inline std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s + ",") {
    if (c == ',') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else if (c != ' ') {
      cur += c;
    }
  }
  return out;
}

// A generator seed range "FIRST-LAST" or "gen:FIRST-LAST" as {first, last}; throws a
// CommandError naming `flag` otherwise.
inline std::pair<uint64_t, uint64_t> parse_seed_range(const std::string& text,
                                                      const std::string& flag) {
  const std::string body = text.rfind("gen:", 0) == 0 ? text.substr(4) : text;
  unsigned long long a = 0, b = 0;
  char tail = 0;
  if (std::sscanf(body.c_str(), "%llu-%llu%c", &a, &b, &tail) != 2 || b < a)
    throw CommandError{flag + ": expected a generator seed range gen:FIRST-LAST, got \"" + text +
                       "\""};
  return {a, b};
}

}  // namespace cogddn::cli
