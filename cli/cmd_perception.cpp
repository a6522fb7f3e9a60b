// cogddn perception dataset | coco: labelled frames of the seen houses for training the
// learned detector, and their export to COCO JSON.
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <tuple>

#include "cli/agent_flags.h"
#include "cli/commands.h"
#include "core/common/file_write.h"
#include "core/perception/onnx_export.h"
#include "core/perception/perception_rates.h"
#include "sim/eval/scene_split.h"
#include "sim/perception_data/dataset.h"
#include "sim/perception_data/perception_eval.h"

namespace cogddn::cli {

namespace {

namespace fs = std::filesystem;

struct DatasetOptions {
  std::string scenes = "gen:0-199";
  int frames = 1000;
  uint64_t seed = 0;
  int size = 192;
  int frames_per_walk = 20;
  bool primitives = false;
  bool hidden_objects = true;
  std::string out;
};

struct EvalOptions {
  std::string scenes = "gen:100000-100019";
  int frames = 400;
  uint64_t seed = 0;
  int size = 192;
  bool primitives = false;
  bool hidden_objects = true;
  std::string modes = "noisy,oracle";
  std::string detector;           // the learned mode's model folder ("" = the shipped one)
  std::string perception_config;  // noisy's rates
  std::string asset_db;           // for ProcTHOR houses
  int min_pixels = 50;
  std::string out;
};

struct CocoOptions {
  std::string dataset;
  std::string split;
  std::string out;
};

void run_dataset(const DatasetOptions& o) {
  sim::DatasetSpec spec;
  std::tie(spec.first_seed, spec.last_seed) = parse_seed_range(o.scenes, "--scenes");
  spec.frames = o.frames;
  spec.seed = o.seed;
  spec.image_px = o.size;
  spec.frames_per_walk = o.frames_per_walk;
  spec.mesh_models = !o.primitives;
  spec.hidden_objects = o.hidden_objects;
  spec.out_dir = o.out;
  const bool tty = isatty(fileno(stderr));
  auto report = sim::write_perception_dataset(spec, [&](int n) {
    if (tty && (n % 50 == 0 || n == spec.frames))
      std::fprintf(stderr, "\r  frames %d/%d", n, spec.frames);
  });
  if (tty) std::fprintf(stderr, "\n");
  if (!report) throw CommandError{report.error().message()};
  std::printf("%d frames (%d train, %d val, %d test), %ld labelled objects, in %s, %.1f s\n",
              report->frames, report->frames_per_split["train"], report->frames_per_split["val"],
              report->frames_per_split["test"], report->objects, o.out.c_str(), report->wall_s);
}

void run_eval(const EvalOptions& o) {
  sim::PerceptionEvalSpec spec;
  // a generator range stays a range (its houses get hidden objects); anything else a scene
  // split names (a folder, a collection, a house file) becomes its house references
  const bool range = o.scenes.find_first_not_of("gen:0123456789-") == std::string::npos &&
                     o.scenes.find('-') != std::string::npos;
  if (range) {
    std::tie(spec.frames.first_seed, spec.frames.last_seed) =
        parse_seed_range(o.scenes, "--scenes");
  } else {
    auto refs = sim::expand_scene_split(o.scenes);
    if (!refs) throw CommandError{"--scenes: " + refs.error().message()};
    spec.frames.house_refs = std::move(refs).value();
    spec.scenes = o.scenes;
  }
  spec.frames.asset_db = o.asset_db;
  spec.frames.frames = o.frames;
  spec.frames.seed = o.seed;
  spec.frames.image_px = o.size;
  spec.frames.mesh_models = !o.primitives;
  spec.frames.hidden_objects = o.hidden_objects;
  spec.min_pixels = o.min_pixels;
  for (const std::string& name : split_list(o.modes)) {
    sim::EvalMode mode{name, {}, nullptr};
    if (name == "learned") {
      mode.detector = load_detector_or_throw(o.detector, o.hidden_objects);
    } else {
      auto parsed = core::parse_perception_mode(name);
      if (!parsed) throw CommandError{"--modes: " + parsed.error().what + " or learned"};
      mode.spec.mode = *parsed;
      if (*parsed == core::PerceptionSpec::Mode::Noisy && !o.perception_config.empty()) {
        auto rates = core::read_perception_config(o.perception_config, mode.spec);
        if (!rates) throw CommandError{"--perception-config: " + rates.error().message()};
        mode.spec = std::move(rates).value();
      }
    }
    spec.modes.push_back(std::move(mode));
  }
  auto figures = sim::evaluate_perception(spec);
  if (!figures) throw CommandError{figures.error().message()};
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (ec) throw CommandError{o.out + ": cannot create: " + ec.message()};
  for (const auto& [file, text] :
       {std::pair<std::string, std::string>{"perception_eval.json", figures->dump(1) + "\n"},
        {"perception_eval.md", sim::perception_eval_markdown(*figures)}})
    if (auto ok = core::write_file_atomic(o.out + "/" + file, text); !ok)
      throw CommandError{ok.error().message()};
  std::fputs(sim::perception_eval_markdown(*figures).c_str(), stdout);
  std::printf("\n%s/perception_eval.{json,md}\n", o.out.c_str());
}

// `cogddn perception train ARGS` runs cogddn-perception-train ARGS from this program's folder:
// the training tool links libtorch, which `cogddn` itself never does.
[[noreturn]] void run_train(const std::vector<std::string>& args) {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  const fs::path tool = self.parent_path() / "cogddn-perception-train";
  if (ec || !fs::exists(tool))
    throw CommandError{"the training tool (" + tool.string() +
                       ") is not built: it needs libtorch (apt-get install libtorch-dev, then "
                       "./scripts/build.sh); `cogddn` runs trained models without it"};
  std::vector<std::string> argv_text = {tool.string()};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::fflush(stdout);
  execv(tool.c_str(), argv.data());
  throw CommandError{tool.string() + ": cannot run: " + std::strerror(errno)};
}

void run_coco(const CocoOptions& o) {
  if (auto ok = sim::export_coco(o.dataset, o.split, o.out); !ok)
    throw CommandError{ok.error().message()};
  std::printf("%s: COCO JSON of %s\n", o.out.c_str(),
              o.split.empty() ? "every frame" : o.split.c_str());
}

struct OnnxOptions {
  std::string detector;  // "" = the shipped model
  std::string out;
};

// A Darknet model folder as an ONNX model folder: model.onnx and the card, marked as such.
void run_export_onnx(const OnnxOptions& o) {
  const std::shared_ptr<const core::DetectorModel> model = load_detector_or_throw(o.detector);
  if (!model->onnx.empty())
    throw CommandError{"--detector: " + model->dir + " is an ONNX model already"};
  auto convs = core::read_darknet_weights(model->dir + "/model.weights", model->net);
  if (!convs) throw CommandError{convs.error().message()};
  auto onnx = core::detector_onnx(model->net, *convs);
  if (!onnx) throw CommandError{onnx.error().message()};
  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (ec) throw CommandError{o.out + ": cannot create: " + ec.message()};
  core::Json card = model->card;
  card["exported_from"] = model->dir;
  if (auto ok = core::write_file_atomic(o.out + "/model.onnx", *onnx); !ok)
    throw CommandError{ok.error().message()};
  if (auto ok = core::write_file_atomic(o.out + "/model_card.json", card.dump(1) + "\n"); !ok)
    throw CommandError{ok.error().message()};
  // loading it back runs the contract's checks on what was written
  load_detector_or_throw(o.out);
  std::printf(
      "%s/model.onnx (%zu bytes) and model_card.json: input \"image\" [1, 3, %d, %d], "
      "outputs heatmap, regression, free\n",
      o.out.c_str(), onnx->size(), model->net.input_px, model->net.input_px);
}

}  // namespace

void add_perception_commands(CLI::App& app) {
  CLI::App* p = app.add_subcommand("perception", "Training data for the learned detector");
  p->require_subcommand(1);

  auto d = std::make_shared<DatasetOptions>();
  CLI::App* ds = p->add_subcommand(
      "dataset", "Render labelled frames of seen houses (PNG + JSON lines, docs/perception.md)");
  ds->add_option("--scenes", d->scenes, "Seen houses, a generator range gen:FIRST-LAST")
      ->capture_default_str();
  ds->add_option("--frames", d->frames, "Frames to render")
      ->check(CLI::Range(1, 10000000))
      ->capture_default_str();
  ds->add_option("--seed", d->seed, "Seed of the split, the walks and the poses");
  ds->add_option("--size", d->size, "Frame width and height in pixels")
      ->check(CLI::Range(32, 1024))
      ->capture_default_str();
  ds->add_option("--frames-per-walk", d->frames_per_walk, "Frames per walk through a house")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  ds->add_flag("--primitives", d->primitives,
               "Draw objects as primitives (skip the furniture meshes)");
  add_hidden_objects_option(ds, d->hidden_objects);
  ds->add_option("-o,--out", d->out, "Output folder (must not hold a dataset)")->required();
  ds->callback([d] { run_dataset(*d); });

  auto e = std::make_shared<EvalOptions>();
  CLI::App* ev = p->add_subcommand(
      "eval", "Measure perception modes against the labels of frames of (unseen) houses");
  ev->add_option("--scenes", e->scenes,
                 "Houses, as cogddn eval takes scenes: a generator range gen:FIRST-LAST, a folder "
                 "of ProcTHOR house files, a houses.jsonl[.gz] collection or one house file")
      ->capture_default_str();
  ev->add_option("--asset-db", e->asset_db, "ProcTHOR's asset-database.json, for ProcTHOR houses");
  ev->add_option("--frames", e->frames, "Frames to render")
      ->check(CLI::Range(1, 10000000))
      ->capture_default_str();
  ev->add_option("--seed", e->seed, "Seed of the walks and of noisy perception");
  ev->add_option("--size", e->size, "Frame width and height in pixels")
      ->check(CLI::Range(32, 1024))
      ->capture_default_str();
  ev->add_option("--modes", e->modes,
                 "Perception modes, comma-separated: noisy, oracle, learned (the detector)")
      ->capture_default_str();
  ev->add_option("--detector", e->detector,
                 "The learned mode's model folder (default: the one shipped in assets/)");
  ev->add_option("--perception-config", e->perception_config,
                 "JSON file of the noisy mode's rates (the rest keep their defaults)");
  ev->add_option("--min-pixels", e->min_pixels, "Smaller objects are ignored")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  ev->add_flag("--primitives", e->primitives,
               "Draw objects as primitives (skip the furniture meshes)");
  add_hidden_objects_option(ev, e->hidden_objects);
  ev->add_option("-o,--out", e->out, "Folder for perception_eval.json and .md")->required();
  ev->callback([e] { run_eval(*e); });

  CLI::App* tr = p->add_subcommand(
      "train", "Train the learned detector on a dataset (needs libtorch; --help lists options)");
  tr->prefix_command();
  tr->set_help_flag();
  tr->callback([tr] { run_train(tr->remaining()); });

  auto x = std::make_shared<OnnxOptions>();
  CLI::App* xo = p->add_subcommand(
      "export-onnx", "Write a detector model folder as ONNX (the contract of docs/perception.md)");
  xo->add_option("--detector", x->detector, "Model folder (default: the one shipped in assets/)");
  xo->add_option("-o,--out", x->out, "Folder for model.onnx and model_card.json")->required();
  xo->callback([x] { run_export_onnx(*x); });

  auto c = std::make_shared<CocoOptions>();
  CLI::App* co = p->add_subcommand("coco", "Export a dataset's labels as COCO JSON");
  co->add_option("dataset", c->dataset, "The dataset folder")->required();
  co->add_option("--split", c->split, "train, val or test (default every frame)")
      ->check(CLI::IsMember({"train", "val", "test"}));
  co->add_option("-o,--out", c->out, "The COCO JSON file to write")->required();
  co->callback([c] { run_coco(*c); });
}

}  // namespace cogddn::cli
