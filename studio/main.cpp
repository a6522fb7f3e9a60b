// cogddn-studio: the desktop studio. Flags choose the first run (the same switches as
// `cogddn run`), the knowledge base and the window; --headless-screenshot renders the
// studio after some decisions into a PNG and exits (under Xvfb a DISPLAY is all it needs).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <limits>

#include "cli/agent_flags.h"
#include "cli/commands.h"
#include "studio/app.h"

namespace {

using namespace cogddn;

struct StudioFlags {
  long seed = 0;
  std::string house;
  std::string demand = "I am thirsty";
  int max_steps = core::kDefaultMaxSteps;
  std::string kb;
  long kb_entry = 0;
  std::string asset_db;
  bool primitives = false;
  std::string size = "1440x900";
  std::string screenshot;
  int steps = 0;
  std::string widget_map;
};

core::Result<std::pair<int, int>> parse_size(const std::string& text) {
  int w = 0, h = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%dx%d%c", &w, &h, &tail) != 2 || w < 640 || h < 480 || w > 8192 ||
      h > 8192)
    return core::Error{"--size", "expected WIDTHxHEIGHT of at least 640x480, got \"" + text + "\""};
  return std::pair{w, h};
}

int run(const StudioFlags& f, const cli::AgentFlags& agent_flags) {
  auto size = parse_size(f.size);
  if (!size) throw cli::CommandError{size.error().message()};

  sim::RunFactorySpec factory_spec;
  factory_spec.asset_db = f.asset_db;
  factory_spec.mesh_models = !f.primitives;
  auto factory = sim::RunFactory::create(factory_spec);
  if (!factory) throw cli::CommandError{factory.error().message()};

  studio::StudioOptions options;
  options.factory = *factory;
  if (!f.kb.empty()) {
    auto kb = core::KbStore::open(f.kb);
    if (!kb) throw cli::CommandError{kb.error().message()};
    options.kb = std::shared_ptr<core::KbStore>(std::move(kb).value());
  }
  studio::ViewModel vm(std::move(options));
  if (f.kb_entry > 0) {
    if (!vm.kb()) throw cli::CommandError{"--kb-entry: needs --kb FILE"};
    if (!vm.open_kb_entry(f.kb_entry)) throw cli::CommandError{"--kb-entry: " + vm.notice().text};
  }
  studio::RunSetup& setup = vm.setup();
  if (!f.house.empty()) {
    setup.house_source = studio::HouseSource::File;
    setup.house_file = f.house;
  }
  setup.seed = int(f.seed);
  setup.demand = f.demand;
  setup.max_steps = f.max_steps;
  setup.agent = cli::agent_config_from_flags(agent_flags);

  studio::AppOptions app;
  app.width = size->first;
  app.height = size->second;
  app.screenshot_path = f.screenshot;
  app.screenshot_steps = f.steps;
  app.widget_map_path = f.widget_map;
  if (auto status = studio::run_app(vm, app); !status)
    throw cli::CommandError{status.error().message()};
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "CogDDN Studio: step through an agent's decisions, read its chain of thought, edit the "
      "knowledge base"};
  StudioFlags f;
  app.add_option("--seed", f.seed, "Generate the first run's house from this seed (gen:N)")
      ->check(CLI::Range(0L, 1L << 30));
  app.add_option("--house", f.house,
                 "Or a house reference: a ProcTHOR .json, or houses.jsonl.gz#i");
  app.add_option("--demand", f.demand, "The need in plain words");
  app.add_option("--max-steps", f.max_steps, "Step limit")->check(CLI::Range(1, 10000));
  app.add_option("--kb", f.kb,
                 "Knowledge base (SQLite) to browse, edit, consult and store reflections in");
  app.add_option("--kb-entry", f.kb_entry, "Open this knowledge-base entry in the editor")
      ->check(CLI::Range(1L, std::numeric_limits<long>::max()));
  app.add_option("--asset-db", f.asset_db, "ProcTHOR asset-database.json for ProcTHOR houses");
  app.add_flag("--primitives", f.primitives,
               "Draw objects as primitives (skip the furniture meshes)");
  app.add_option("--size", f.size, "Window size WIDTHxHEIGHT");
  app.add_option("--headless-screenshot", f.screenshot,
                 "Take --steps decisions, write the window to this PNG, exit");
  app.add_option("--steps", f.steps, "Decisions before the screenshot")
      ->check(CLI::Range(0, 10000));
  app.add_option("--widget-map", f.widget_map,
                 "Keep the screen rectangles of the controls UI tests click in this JSON file");
  auto agent_flags = cli::add_agent_flags(app);
  try {
    app.parse(argc, argv);
    return run(f, *agent_flags);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const cli::CommandError& e) {
    std::fprintf(stderr, "cogddn-studio: %s\n", e.message.c_str());
    return e.exit_code;
  }
}
