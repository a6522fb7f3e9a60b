#include "core/eval/table_format.h"

#include <cctype>
#include <cstdio>

namespace cogddn::core {

namespace {

std::string percent(double fraction) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", 100.0 * fraction);
  return buf;
}

std::string with_interval(const Rate& r) {
  return percent(r.value) + " [" + percent(r.ci.lo) + ", " + percent(r.ci.hi) + "]";
}

std::string fraction(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", v);
  return buf;
}

// CSV field: quoted when it holds a comma, a quote or a newline.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string short_cell(const std::string& cell) {
  if (cell == "seen-seen") return "S/S";
  if (cell == "seen-unseen") return "S/U";
  if (cell == "unseen-seen") return "U/S";
  if (cell == "unseen-unseen") return "U/U";
  return cell;
}

}  // namespace

std::string cell_title(const std::string& cell) {
  const auto dash = cell.find('-');
  if (dash == std::string::npos) return cell;
  std::string scenes = cell.substr(0, dash), ins = cell.substr(dash + 1);
  if (!scenes.empty()) scenes[0] = char(std::toupper(static_cast<unsigned char>(scenes[0])));
  return scenes + " scenes, " + ins + " instructions";
}

std::string table_markdown(const std::vector<TableRow>& rows,
                           const std::vector<std::string>& cells) {
  std::string out = "| Method | Modality | Memory |";
  std::string rule = "|---|---|---|";
  for (const std::string& c : cells) {
    const std::string s = short_cell(c);
    out += " " + s + " NSR | " + s + " SPL | " + s + " SSR |";
    rule += "---:|---:|---:|";
  }
  out += "\n" + rule + "\n";
  for (const TableRow& r : rows) {
    out += "| " + r.method + (r.note.empty() || r.applicable ? "" : " (" + r.note + ")") + " | " +
           r.modality + " | " + r.memory + " |";
    for (const std::string& c : cells) {
      auto it = r.cells.find(c);
      if (!r.applicable || it == r.cells.end() || it->second.episodes == 0) {
        out += " n/a | n/a | n/a |";
        continue;
      }
      out += " " + percent(it->second.nsr.value) + " | " + percent(it->second.spl.value) + " | " +
             percent(it->second.ssr.value) + " |";
    }
    out += "\n";
  }
  out += "\nPercentages. ";
  for (size_t i = 0; i < cells.size(); ++i)
    out += (i ? "; " : "") + short_cell(cells[i]) + " = " + cell_title(cells[i]);
  out += ".\n";
  return out;
}

std::string intervals_markdown(const std::vector<TableRow>& rows,
                               const std::vector<std::string>& cells) {
  std::string out =
      "| Method | Cell | Episodes | NSR [95 % CI] | SPL [95 % CI] | SSR [95 % CI] "
      "|\n|---|---|---:|---|---|---|\n";
  for (const TableRow& r : rows) {
    if (!r.applicable) continue;
    for (const std::string& c : cells) {
      auto it = r.cells.find(c);
      if (it == r.cells.end() || it->second.episodes == 0) continue;
      const MetricBlock& m = it->second;
      out += "| " + r.method + " | " + c + " | " + std::to_string(m.episodes) + " | " +
             with_interval(m.nsr) + " | " + with_interval(m.spl) + " | " + with_interval(m.ssr) +
             " |\n";
    }
  }
  return out;
}

std::string table_csv(const std::vector<TableRow>& rows, const std::vector<std::string>& cells) {
  std::string out =
      "method,modality,memory,cell,episodes,nsr,nsr_lo,nsr_hi,spl,spl_lo,spl_hi,ssr,ssr_lo,ssr_hi,"
      "note\n";
  for (const TableRow& r : rows) {
    for (const std::string& c : cells) {
      out += csv_field(r.method) + "," + csv_field(r.modality) + "," + csv_field(r.memory) + "," +
             c + ",";
      auto it = r.cells.find(c);
      if (!r.applicable || it == r.cells.end()) {
        out += "0,,,,,,,,,," + csv_field(r.note) + "\n";
        continue;
      }
      const MetricBlock& m = it->second;
      out += std::to_string(m.episodes);
      for (const Rate* rate : {&m.nsr, &m.spl, &m.ssr})
        out +=
            "," + fraction(rate->value) + "," + fraction(rate->ci.lo) + "," + fraction(rate->ci.hi);
      out += "," + csv_field(r.note) + "\n";
    }
  }
  return out;
}

std::string rounds_markdown(const std::vector<RoundMetrics>& rounds) {
  std::string out =
      "| Round | Episodes | NSR [95 % CI] | SPL [95 % CI] | SSR [95 % CI] | KB entries written |\n"
      "|---:|---:|---|---|---|---:|\n";
  for (const RoundMetrics& r : rounds)
    out += "| " + std::to_string(r.round) + " | " + std::to_string(r.overall.episodes) + " | " +
           with_interval(r.overall.nsr) + " | " + with_interval(r.overall.spl) + " | " +
           with_interval(r.overall.ssr) + " | " + std::to_string(r.overall.kb_written) + " |\n";
  return out;
}

}  // namespace cogddn::core
