// cogddn kb list|show|export: reading and exporting the knowledge base (kb.sqlite).
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <memory>
#include <optional>

#include "cli/commands.h"
#include "core/common/clock.h"
#include "core/kb/entry_json.h"
#include "core/kb/sharegpt_export.h"
#include "core/kb/store.h"

namespace cogddn::cli {

namespace {

constexpr const char* kDefaultKb = "kb.sqlite";

struct FilterOptions {
  std::string source, process, category, tag, search, since, until;
};

struct ListOptions {
  std::string kb = kDefaultKb;
  FilterOptions filter;
  int page = 1;
  int limit = 20;
  bool newest_first = false;
  bool json = false;
};

struct ShowOptions {
  std::string kb = kDefaultKb;
  int64_t id = 0;
  bool json = false;
};

struct ExportOptions {
  std::string kb = kDefaultKb;
  FilterOptions filter;
  std::string format = "sharegpt";
  std::string out_dir;
  std::string name = "cogddn_kb";
  bool absolute_paths = false;
};

std::unique_ptr<core::KbStore> open_existing(const std::string& path) {
  core::KbOpenOptions options;
  options.create_if_missing = false;
  auto store = core::KbStore::open(path, options);
  if (!store) {
    std::string hint;
    if (store.error().kind == core::KbErrorKind::NotFound)
      hint = path == kDefaultKb ? " (no kb.sqlite in this folder; pass --kb FILE)" : "";
    throw CommandError{store.error().message() + hint};
  }
  return std::move(store).value();
}

// "2025-01-31" or "2025-01-31T12:30[:15]", UTC -> Unix milliseconds.
int64_t parse_utc_ms(const std::string& text, const char* flag) {
  std::tm tm{};
  int n = 0;
  const int got =
      std::sscanf(text.c_str(), "%4d-%2d-%2d%n", &tm.tm_year, &tm.tm_mon, &tm.tm_mday, &n);
  if (got != 3)
    throw CommandError{std::string(flag) + ": \"" + text +
                       "\" is not a date (YYYY-MM-DD[THH:MM[:SS]])"};
  if (size_t(n) < text.size()) {
    int m = 0;
    tm.tm_sec = 0;
    const int time_got = std::sscanf(text.c_str() + n, "T%2d:%2d%n:%2d%n", &tm.tm_hour, &tm.tm_min,
                                     &m, &tm.tm_sec, &m);
    if (time_got < 2 || size_t(n + m) != text.size())
      throw CommandError{std::string(flag) + ": \"" + text +
                         "\" is not a date (YYYY-MM-DD[THH:MM[:SS]])"};
  }
  if (tm.tm_mon < 1 || tm.tm_mon > 12 || tm.tm_mday < 1 || tm.tm_mday > 31 || tm.tm_hour > 23 ||
      tm.tm_min > 59 || tm.tm_sec > 60)
    throw CommandError{std::string(flag) + ": \"" + text + "\" is out of range"};
  tm.tm_year -= 1900;
  tm.tm_mon -= 1;
  return int64_t(timegm(&tm)) * 1000;
}

core::KbQuery make_query(const FilterOptions& f) {
  core::KbQuery q;
  if (!f.source.empty()) {
    q.source = core::parse_kb_source(f.source);
    if (!q.source)
      throw CommandError{"--source: \"" + f.source + "\" is not expert, reflection or user"};
  }
  if (!f.process.empty()) {
    q.process = core::parse_kb_process(f.process);
    if (!q.process)
      throw CommandError{"--process: \"" + f.process + "\" is not explore or exploit"};
  }
  q.category = f.category;
  q.tag = f.tag;
  q.text = f.search;
  if (!f.since.empty()) q.created_from_ms = parse_utc_ms(f.since, "--since");
  if (!f.until.empty()) q.created_to_ms = parse_utc_ms(f.until, "--until");
  return q;
}

void add_filter_flags(CLI::App* cmd, FilterOptions& f) {
  cmd->add_option("--source", f.source, "Only entries from: expert, reflection, user");
  cmd->add_option("--process", f.process, "Only explore or exploit situations");
  cmd->add_option("--category", f.category, "Only entries whose target has this category");
  cmd->add_option("--tag", f.tag, "Only entries with this tag");
  cmd->add_option("--search", f.search, "Text in the description, reasoning or demand");
  cmd->add_option("--since", f.since, "Created at or after (UTC, YYYY-MM-DD[THH:MM[:SS]])");
  cmd->add_option("--until", f.until, "Created before (UTC)");
}

// Cuts to at most `width` bytes without splitting a UTF-8 sequence.
std::string clip(const std::string& text, size_t width) {
  std::string flat;
  for (char c : text) flat += (c == '\n' || c == '\t') ? ' ' : c;
  if (flat.size() <= width) return flat;
  size_t cut = width - 3;
  while (cut > 0 && (static_cast<unsigned char>(flat[cut]) & 0xC0) == 0x80) --cut;
  return flat.substr(0, cut) + "...";
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

void run_list(const ListOptions& o) {
  auto store = open_existing(o.kb);
  core::KbQuery q = make_query(o.filter);
  q.page = o.page;
  q.limit = o.limit;
  q.newest_first = o.newest_first;
  auto page = store->list(q);
  if (!page) throw CommandError{page.error().message()};
  if (o.json) {
    core::Json entries = core::Json::array();
    for (const core::KbEntry& e : page->entries) entries.push_back(core::kb_entry_to_json(e));
    core::Json out{{"entries", std::move(entries)},
                   {"total", page->total},
                   {"page", page->page},
                   {"limit", page->limit},
                   {"next_cursor", nullptr}};
    if (page->next_cursor) out["next_cursor"] = *page->next_cursor;
    std::printf("%s\n", out.dump(2).c_str());
    return;
  }
  std::printf("%7s  %-10s  %-7s  %-16s  %-22s  %4s  %-19s  %s\n", "id", "source", "process",
              "target", "decision", "rev", "created (UTC)", "description");
  for (const core::KbEntry& e : page->entries) {
    std::printf("%7lld  %-10s  %-7s  %-16s  %-22s  %4lld  %-19s  %s\n", (long long)e.id,
                std::string(core::kb_source_name(e.source)).c_str(),
                std::string(core::kb_process_name(e.situation.process)).c_str(),
                clip(joined(e.situation.target_categories), 16).c_str(),
                clip(core::decision_text(e.decision), 22).c_str(), (long long)e.revision,
                core::utc_text(e.created_ms).c_str(), clip(e.description, 60).c_str());
  }
  const int64_t pages = (page->total + q.limit - 1) / q.limit;
  std::printf(
      "page %d of %lld (%lld matching entries)%s\n", page->page,
      (long long)std::max<int64_t>(pages, 1), (long long)page->total,
      page->next_cursor ? (", next: --page " + std::to_string(page->page + 1)).c_str() : "");
}

void run_show(const ShowOptions& o) {
  auto store = open_existing(o.kb);
  auto entry = store->get(o.id);
  if (!entry) throw CommandError{entry.error().message()};
  const core::KbEntry& e = *entry;
  if (o.json) {
    std::printf("%s\n", core::kb_entry_to_json(e).dump(2).c_str());
    return;
  }
  const core::Situation& s = e.situation;
  std::printf("entry %lld, revision %lld\n", (long long)e.id, (long long)e.revision);
  std::printf("  source       %s\n", std::string(core::kb_source_name(e.source)).c_str());
  std::printf("  created      %s UTC, updated %s UTC\n", core::utc_text(e.created_ms).c_str(),
              core::utc_text(e.updated_ms).c_str());
  if (!e.episode_id.empty() || e.step >= 0)
    std::printf("  episode      %s, step %d\n", e.episode_id.empty() ? "-" : e.episode_id.c_str(),
                e.step);
  std::printf("  demand       %s\n", e.demand.c_str());
  std::printf("  process      %s\n", std::string(core::kb_process_name(s.process)).c_str());
  if (!s.target_categories.empty())
    std::printf("  target       %s, bearing %.1f deg (+ right), distance %.2f m\n",
                joined(s.target_categories).c_str(), s.target_bearing_deg, s.target_distance_m);
  if (e.target_position_m)
    std::printf("  position     x %.2f, y %.2f, z %.2f m (level camera frame)\n",
                e.target_position_m->x, e.target_position_m->y, e.target_position_m->z);
  std::printf("  free ahead  ");
  for (float f : s.free_ahead_m) std::printf(" %.2f", f);
  std::printf(" m (left to right)\n");
  std::printf("  obstacle     %s\n", s.obstacle_flag ? "the last MoveAhead was blocked" : "no");
  std::printf("  horizon      %d deg\n", s.horizon_deg);
  if (!e.frame_path.empty()) {
    const std::string file = store->resolve_frame_path(e);
    std::error_code ec;
    std::printf("  frame        %s%s\n", file.c_str(),
                std::filesystem::exists(file, ec) ? "" : "  (missing)");
  }
  if (!e.tags.empty()) std::printf("  tags         %s\n", joined(e.tags).c_str());
  std::printf("  description  %s\n", e.description.c_str());
  std::printf("  reasoning    %s\n", e.reasoning.c_str());
  std::printf("  decision     %s\n", core::decision_text(e.decision).c_str());
  if (e.done_box)
    std::printf("  done box     [%d, %d, %d, %d]\n", e.done_box->x0, e.done_box->y0, e.done_box->x1,
                e.done_box->y1);
}

void run_export(const ExportOptions& o) {
  if (o.format != "sharegpt")
    throw CommandError{"kb export: --format \"" + o.format + "\" is not supported (sharegpt)"};
  auto store = open_existing(o.kb);
  core::ShareGptExportOptions options;
  options.out_dir = o.out_dir;
  options.dataset_name = o.name;
  options.filter = make_query(o.filter);
  options.absolute_image_paths = o.absolute_paths;
  auto summary = core::export_sharegpt(*store, options);
  if (!summary) throw CommandError{summary.error().message()};
  std::printf("wrote %lld samples (%lld with an image) to %s\n", (long long)summary->samples,
              (long long)summary->with_image, summary->json_path.c_str());
  std::printf("dataset \"%s\" registered in %s\n", o.name.c_str(),
              summary->dataset_info_path.c_str());
  if (!summary->text_only_ids.empty()) {
    std::string ids;
    for (size_t i = 0; i < summary->text_only_ids.size() && i < 10; ++i)
      ids += (i ? ", " : "") + std::to_string(summary->text_only_ids[i]);
    if (summary->text_only_ids.size() > 10) ids += ", ...";
    std::fprintf(stderr,
                 "warning: %zu entries exported text-only (frame missing or not a PNG): %s\n",
                 summary->text_only_ids.size(), ids.c_str());
  }
}

}  // namespace

void add_kb_commands(CLI::App& app) {
  CLI::App* kb = app.add_subcommand("kb", "Inspect and export the knowledge base (SQLite)");
  kb->require_subcommand(1);

  auto list_opts = std::make_shared<ListOptions>();
  CLI::App* list = kb->add_subcommand("list", "List entries, with filters and paging");
  list->add_option("--kb", list_opts->kb, "Knowledge-base file")->capture_default_str();
  add_filter_flags(list, list_opts->filter);
  list->add_option("--page", list_opts->page, "Page number, from 1")->capture_default_str();
  list->add_option("--limit", list_opts->limit, "Entries per page (1-1000)")->capture_default_str();
  list->add_flag("--newest-first", list_opts->newest_first, "Newest entries first");
  list->add_flag("--json", list_opts->json, "Print the page as JSON (the HTTP API's shape)");
  list->callback([list_opts] { run_list(*list_opts); });

  auto show_opts = std::make_shared<ShowOptions>();
  CLI::App* show = kb->add_subcommand("show", "Show one entry in full");
  show->add_option("id", show_opts->id, "Entry id")->required();
  show->add_option("--kb", show_opts->kb, "Knowledge-base file")->capture_default_str();
  show->add_flag("--json", show_opts->json, "Print the entry as JSON");
  show->callback([show_opts] { run_show(*show_opts); });

  auto export_opts = std::make_shared<ExportOptions>();
  CLI::App* exp = kb->add_subcommand(
      "export",
      "Write a fine-tuning set (ShareGPT JSON + PNG frames) for LLaMA-Factory / ms-swift");
  exp->add_option("--format", export_opts->format, "Output format")->capture_default_str();
  exp->add_option("-o,--out", export_opts->out_dir, "Output folder")->required();
  exp->add_option("--kb", export_opts->kb, "Knowledge-base file")->capture_default_str();
  exp->add_option("--name", export_opts->name, "Dataset name in dataset_info.json")
      ->capture_default_str();
  exp->add_flag("--absolute-paths", export_opts->absolute_paths,
                "Write absolute image paths (for a trainer run from another folder)");
  add_filter_flags(exp, export_opts->filter);
  exp->callback([export_opts] { run_export(*export_opts); });
}

}  // namespace cogddn::cli
