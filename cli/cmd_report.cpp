// cogddn report: a Markdown page about an evaluation, and `report merge` for shards.
#include <cstdio>
#include <filesystem>

#include "cli/commands.h"
#include "core/common/file_write.h"
#include "core/eval/paired.h"
#include "sim/eval/merge.h"
#include "sim/eval/report.h"

namespace cogddn::cli {

namespace {

struct ReportOptions {
  std::string run_dir;
  std::string out;
  int failed = 3;
  std::vector<std::string> merge_files;
  std::string merge_out;
  std::string merge_kb;
  std::vector<std::string> compare_dirs;
  std::string compare_out;
  std::string before_label = "before", after_label = "after";
  int bootstrap = 10000;
  uint64_t seed = 1;
};

std::vector<core::EpisodeResult> results_of(const std::string& dir) {
  auto r = core::read_results_jsonl(dir + "/results.jsonl");
  if (!r) throw CommandError{r.error().message()};
  return std::move(r).value();
}

void run_compare(const ReportOptions& o) {
  const std::vector<std::string> labels = {o.before_label, o.after_label};
  auto c = core::compare_paired(results_of(o.compare_dirs[0]), results_of(o.compare_dirs[1]),
                                o.bootstrap, o.seed);
  if (!c) throw CommandError{c.error().message()};
  core::Json j = core::paired_comparison_to_json(*c);
  j["before"] = {{"label", labels[0]}, {"eval", o.compare_dirs[0]}};
  j["after"] = {{"label", labels[1]}, {"eval", o.compare_dirs[1]}};
  const std::string md = "# " + labels[1] + " against " + labels[0] + " on the same episodes\n\n" +
                         core::paired_comparison_markdown(*c, labels[0], labels[1]);
  if (!o.compare_out.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(o.compare_out, ec);
    for (auto [name, text] : {std::pair{"/compare.json", j.dump(1) + "\n"}, {"/compare.md", md}})
      if (auto st = core::write_file_atomic(o.compare_out + name, text); !st)
        throw CommandError{st.error().message()};
  }
  std::printf("%s", md.c_str());
}

}  // namespace

void add_report_commands(CLI::App& app) {
  auto o = std::make_shared<ReportOptions>();
  CLI::App* report =
      app.add_subcommand("report", "Write a Markdown report of an evaluation, or merge shards");
  report->add_option("run_dir", o->run_dir, "An `eval --out` folder (or an `eval --table` folder)");
  report->add_option("-o,--out", o->out, "Report folder (report.md and its images)");
  report->add_option("--failed", o->failed, "Failed episodes to replay and draw")
      ->check(CLI::Range(0, 100));
  CLI::App* merge =
      report->add_subcommand("merge", "Recombine shards' results.jsonl into one summary");
  merge
      ->add_option("results", o->merge_files,
                   "results.jsonl of each shard (each beside its eval.json)")
      ->required();
  merge->add_option("-o,--out", o->merge_out, "Output folder for the merged results and summary")
      ->required();
  merge->add_option("--kb", o->merge_kb,
                    "Also write the knowledge base one unsharded run would have left");
  merge->callback([o] {
    auto out = sim::merge_shards({o->merge_files, o->merge_out, o->merge_kb});
    if (!out) throw CommandError{out.error().message()};
    std::printf("merged %zu shards: %zu of %ld episodes%s\nsummary: %s/summary.{json,md,csv}\n",
                out->shards, out->summary.results.size(), out->summary.total_episodes,
                out->complete ? "" : " (some episodes have no result yet)", o->merge_out.c_str());
  });
  CLI::App* compare = report->add_subcommand(
      "compare", "Paired before/after comparison of two evaluations of one episodes file");
  compare->add_option("evals", o->compare_dirs, "The two `eval --out` folders: before, after")
      ->required()
      ->expected(2);
  compare->add_option("-o,--out", o->compare_out, "Folder for compare.json and compare.md");
  compare->add_option("--before-label", o->before_label, "Name of the first side")
      ->capture_default_str();
  compare->add_option("--after-label", o->after_label, "Name of the second side")
      ->capture_default_str();
  compare->add_option("--bootstrap", o->bootstrap, "Paired bootstrap samples")
      ->check(CLI::Range(0, 1000000))
      ->capture_default_str();
  compare->add_option("--seed", o->seed, "Seed of the bootstrap")->capture_default_str();
  compare->callback([o] { run_compare(*o); });
  report->callback([o, merge, compare] {
    if (merge->parsed() || compare->parsed()) return;
    if (o->run_dir.empty())
      throw CommandError{"report: name the evaluation folder (cogddn report DIR -o REPORT)"};
    if (o->out.empty()) throw CommandError{"report: -o REPORT_DIR is required"};
    sim::ReportSpec spec;
    spec.failed_episodes = o->failed;
    auto page = sim::write_report(o->run_dir, o->out, spec);
    if (!page) throw CommandError{page.error().message()};
    std::printf("report: %s\n", page->c_str());
  });
}

}  // namespace cogddn::cli
