// cogddn report: a Markdown page about an evaluation, and `report merge` for shards.
#include <cstdio>

#include "cli/commands.h"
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
};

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
  report->callback([o, merge] {
    if (merge->parsed()) return;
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
