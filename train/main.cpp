// cogddn-perception-train: the training half of `cogddn perception train`, a program of its
// own so that `cogddn` itself never links libtorch (the main job does not install it).
#include <CLI/CLI.hpp>

#include <cstdio>

#include "train/trainer.h"

int main(int argc, char** argv) {
  cogddn::train::TrainSpec spec;
  CLI::App app{"Train the learned detector on a perception dataset (docs/perception.md)",
               "cogddn perception train"};
  app.add_option("--dataset", spec.dataset_dir, "A `cogddn perception dataset` folder")->required();
  app.add_option("-o,--out", spec.out_dir,
                 "Output folder: model.cfg, model.weights, model_card.json")
      ->required();
  app.add_option("--epochs", spec.epochs, "Passes over the train split")
      ->capture_default_str()
      ->check(CLI::Range(1, 10000));
  app.add_option("--batch", spec.batch, "Frames per step")
      ->capture_default_str()
      ->check(CLI::Range(2, 4096));
  app.add_option("--lr", spec.learning_rate, "Adam's learning rate")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--width", spec.width, "The net's channel multiplier")
      ->capture_default_str()
      ->check(CLI::Range(2, 128));
  app.add_option("--max-frames", spec.max_frames,
                 "Train frames used, evenly over the split (0 = all)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--val-frames", spec.val_frames, "Val frames scored after each epoch (0 = all)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--threads", spec.threads, "libtorch threads")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  app.add_option("--seed", spec.seed, "Initialisation, order and mirroring")->capture_default_str();
  app.add_flag("--resume", spec.resume, "Continue the run in --out after its last finished epoch");
  app.add_flag("!--no-mirror", spec.mirror, "Do not flip frames left-right");
  CLI11_PARSE(app, argc, argv);
  spec.command = "cogddn perception train";
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--resume") continue;
    spec.command += " " + arg;
  }
  auto done = cogddn::train::train_detector(spec);
  if (!done) {
    std::fprintf(stderr, "error: %s\n", done.error().message().c_str());
    return 1;
  }
  std::printf("wrote %s/model.cfg, model.weights, model_card.json (val mean AP50 %.3f)\n",
              spec.out_dir.c_str(), done.value()["val_mean_ap50"].get<double>());
  return 0;
}
