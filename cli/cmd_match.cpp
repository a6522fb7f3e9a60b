// cogddn match "demand" [--train FILE] [--visible A,B,...]   and   cogddn match eval
#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "core/common/clock.h"
#include "core/match/demand_matcher.h"
#include "core/match/match_eval.h"

namespace cogddn::cli {

namespace {

struct MatchOptions {
  std::string demand;
  std::string train;  // empty: assets/demands.json:seen
  std::vector<std::string> visible;
  bool visible_given = false;
  int top = 10;
};

struct EvalOptions {
  std::string train;
  std::string test;
  std::string baseline;  // "" or "tfidf"
  int cv_folds = 0;
  std::string json;    // the figures as JSON
  std::string misses;  // the learned matcher's wrong top-1 demands, JSON lines
  bool table_affordances_only = false;
};

core::InstructionSet load_set(const std::string& spec, const core::CategoryTable& table) {
  auto set = spec.empty() ? core::InstructionSet::builtin_seen(table)
                          : core::InstructionSet::load(spec, table);
  if (!set) throw CommandError{set.error().message()};
  return std::move(set).value();
}

double seconds_since(core::SteadyClock::time_point start) {
  return core::ms_since(start) / 1000;
}

void run_match(const MatchOptions& o) {
  if (o.demand.empty())
    throw CommandError{"match: give a demand, e.g. cogddn match \"I am thirsty\""};
  const core::CategoryTable& table = core::CategoryTable::builtin();
  const core::InstructionSet train = load_set(o.train, table);
  const auto start = core::SteadyClock::now();
  auto trained = core::DemandMatcher::train_cached(train, table);
  if (!trained) throw CommandError{trained.error().message()};
  const core::DemandMatcher& matcher = *trained;
  std::printf("matcher trained on %s (%zu instructions), ready in %.2f s; threshold %.2f\n",
              train.source().c_str(), train.size(), seconds_since(start), matcher.threshold());
  std::printf("demand: \"%s\"\n", o.demand.c_str());

  const core::MatchResult r = matcher.match(o.demand, o.visible);
  std::printf("attributes:");
  for (size_t k = 0; k < r.analysis.attributes.size(); ++k)
    std::printf("%s %s", k ? ";" : "", r.analysis.attributes[k].c_str());
  std::printf("\nranked categories:\n");
  for (size_t k = 0; k < r.analysis.ranked.size() && int(k) < o.top; ++k)
    std::printf("  %2zu. %-18s %.3f%s\n", k + 1, r.analysis.ranked[k].category.c_str(),
                r.analysis.ranked[k].score,
                r.analysis.ranked[k].score >= matcher.threshold() ? "" : "  (under threshold)");
  if (!o.visible_given) return;
  for (const std::string& name : o.visible)
    if (!table.find(name))
      std::printf("note: \"%s\" is not a known category and never matches\n", name.c_str());
  if (r.matched.empty()) {
    std::printf("matched: none (refused)\n");
  } else {
    std::printf("matched:\n");
    for (const core::MatchedObject& m : r.matched)
      std::printf("  detection %zu  %-18s %.3f\n", m.detection_index, m.category.c_str(), m.score);
  }
  std::printf("%s\n", r.explanation.c_str());
}

void print_row(const char* method, const core::MatchCounts& c) {
  std::printf("%-26s %6.3f %9.3f %10.3f %10.3f %14.3f %10.3f\n", method, c.top1(), c.recall_at_3(),
              c.refusal_precision(), c.refusal_recall(), c.matched_right(), c.threshold());
}

using Rows = std::vector<std::pair<const char*, core::MatchCounts>>;

void write_figures(const EvalOptions& o, const core::InstructionSet& train,
                   const core::InstructionSet& test, const Rows& rows) {
  nlohmann::json j = {{"train", train.source()}, {"train_instructions", train.size()}};
  if (o.cv_folds)
    j["cv_folds"] = o.cv_folds;
  else
    j["test"] = test.source(), j["test_instructions"] = test.size();
  for (const auto& [name, c] : rows) {
    nlohmann::json m = {{"method", name},
                        {"top1", c.top1()},
                        {"recall_at_3", c.recall_at_3()},
                        {"refusal_precision", c.refusal_precision()},
                        {"refusal_recall", c.refusal_recall()},
                        {"matched_right", c.matched_right()},
                        {"threshold", c.threshold()}};
    if (c.outside > 0) m["outside"] = c.outside, m["outside_refused"] = c.outside_refused;
    j["methods"].push_back(std::move(m));
  }
  std::ofstream out(o.json);
  out << j.dump(1) << "\n";
  if (!out) throw CommandError{"match eval: cannot write --json " + o.json};
}

// One line per test demand whose best category is no answer: what was wanted, the top 3.
void write_misses(const std::string& path, const core::InstructionSet& train,
                  const core::InstructionSet& test, const core::CategoryTable& table,
                  const core::MatcherOptions& options) {
  if (test.size() == 0) throw CommandError{"match eval: --misses needs --test"};
  auto matcher = core::DemandMatcher::train(train, table, options);
  if (!matcher) throw CommandError{matcher.error().message()};
  std::ofstream out(path);
  size_t n = 0;
  for (const core::Instruction& ins : test.items()) {
    const core::DemandAnalysis a = matcher->analyze(ins.text);
    if (a.ranked.empty() || std::find(ins.categories.begin(), ins.categories.end(),
                                      a.ranked.front().category) != ins.categories.end())
      continue;
    nlohmann::json top = nlohmann::json::array();
    for (size_t k = 0; k < 3 && k < a.ranked.size(); ++k)
      top.push_back({{"category", a.ranked[k].category},
                     {"score", a.ranked[k].score},
                     {"attribute", a.ranked[k].attribute}});
    out << nlohmann::json{{"demand", ins.text}, {"answers", ins.categories}, {"top3", top}}.dump()
        << "\n";
    ++n;
  }
  if (!out) throw CommandError{"match eval: cannot write --misses " + path};
  std::printf("%zu misses of %zu written to %s\n", n, test.size(), path.c_str());
}

void run_eval(const EvalOptions& o) {
  const core::CategoryTable& table = core::CategoryTable::builtin();
  if (!o.baseline.empty() && o.baseline != "tfidf")
    throw CommandError{"match eval: --baseline takes \"tfidf\", got \"" + o.baseline + "\""};
  if (o.cv_folds == 0 && o.test.empty())
    throw CommandError{"match eval: give --test FILE, or --cv K to cross-validate on --train"};
  if (o.cv_folds != 0 && !o.test.empty())
    throw CommandError{"match eval: --cv cross-validates inside --train; drop --test"};
  const core::InstructionSet train = load_set(o.train, table);
  core::MatcherOptions options;
  options.extra_attributes = !o.table_affordances_only;
  std::vector<std::pair<const char*, core::MatchMethod>> methods = {
      {"learned (linear+WordNet)", core::MatchMethod::Learned}};
  if (o.baseline == "tfidf")
    methods.push_back({"tfidf nearest neighbour", core::MatchMethod::TfidfBaseline});

  if (o.cv_folds != 0) {
    std::printf("%d-fold cross-validation inside %s (%zu instructions)\n", o.cv_folds,
                train.source().c_str(), train.size());
  } else {
    std::printf("train %s (%zu instructions)\ntest  %s", train.source().c_str(), train.size(),
                o.test.c_str());
  }
  std::vector<std::pair<const char*, core::MatchCounts>> rows;
  core::InstructionSet test;
  if (o.cv_folds == 0) {
    test = load_set(o.test, table);
    std::printf(" (%zu instructions)\n", test.size());
  }
  for (const auto& [name, method] : methods) {
    const auto start = core::SteadyClock::now();
    auto counts = o.cv_folds != 0 ? core::cross_validate(method, train, o.cv_folds, table, options)
                                  : core::evaluate(method, train, test, table, options);
    if (!counts) throw CommandError{counts.error().message()};
    std::fprintf(stderr, "%s: %.1f s\n", name, seconds_since(start));
    rows.emplace_back(name, *counts);
  }
  const core::MatchCounts& any = rows.front().second;
  std::printf(
      "refusal cases: %zu negatives (%d categories in view, none an answer: %d that share "
      "instructions with the answers in the training data, the rest at random) and %zu "
      "positives (one of them swapped for an answer)\n",
      any.negatives, options.refusal.visible_count, options.refusal.near_count, any.positives);
  std::printf("%-26s %6s %9s %10s %10s %14s %10s\n", "method", "top-1", "recall@3", "refusal-P",
              "refusal-R", "matched-right", "threshold");
  for (const auto& [name, counts] : rows) print_row(name, counts);
  for (const auto& [name, counts] : rows)
    if (counts.outside > 0)
      std::printf("%s: %zu of %zu outside demands (nothing in a house satisfies them) refused\n",
                  name, counts.outside_refused, counts.outside);
  if (!o.json.empty()) write_figures(o, train, test, rows);
  if (!o.misses.empty()) write_misses(o.misses, train, test, table, options);
}

}  // namespace

void add_match_commands(CLI::App& app) {
  auto mo = std::make_shared<MatchOptions>();
  CLI::App* match = app.add_subcommand(
      "match",
      "Demand matching: the attributes and ranked categories of a demand, and what in view fits");
  match->add_option("demand", mo->demand, "The demand, e.g. \"I am thirsty\"");
  match->add_option("--train", mo->train,
                    "Training data: DDN-format JSON or demands.json:seen|unseen (default: the "
                    "assets' demands.json:seen)");
  match
      ->add_option("--visible", mo->visible,
                   "Categories in view, in detection order (Cup,Sofa,...)")
      ->delimiter(',');
  match->add_option("--top", mo->top, "How many ranked categories to print")
      ->check(CLI::Range(1, 109));

  auto eo = std::make_shared<EvalOptions>();
  CLI::App* eval = match->add_subcommand("eval", "Top-1, recall@3 and refusal precision/recall");
  eval->add_option("--train", eo->train, "Training data (default: the assets' demands.json:seen)");
  eval->add_option("--test", eo->test, "Test data: DDN-format JSON or demands.json:seen|unseen");
  eval->add_option("--baseline", eo->baseline, "Also measure a reference baseline: tfidf");
  eval->add_option("--cv", eo->cv_folds,
                   "Cross-validate with K folds inside --train instead of --test")
      ->check(CLI::Range(2, 100));
  eval->add_flag("--table-affordances-only", eo->table_affordances_only,
                 "Attributes from the category table alone, not assets/attributes.json (an "
                 "ablation)");
  eval->add_option("--json", eo->json, "Also write the figures to this JSON file");
  eval->add_option("--misses", eo->misses,
                   "Write the test demands whose best category is no answer (JSON lines: the "
                   "demand, its answers, the top 3)");
  eval->callback([eo] { run_eval(*eo); });

  match->callback([match, mo] {
    if (match->got_subcommand("eval")) return;
    mo->visible_given = match->count("--visible") > 0;
    run_match(*mo);
  });
}

}  // namespace cogddn::cli
