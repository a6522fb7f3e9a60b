// The trained demand matcher on disk, keyed by everything training reads and by the build.
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "core/common/binary_io.h"
#include "core/common/file_write.h"
#include "core/common/json_view.h"
#include "core/match/category_attributes.h"
#include "core/match/demand_matcher.h"
#include "core/match/wordnet.h"
#include "core/reason/openai/request_hash.h"

namespace cogddn::core {

namespace fs = std::filesystem;

namespace {

constexpr size_t kKeptFiles = 6;

// The running executable's path, size and modification time: any rebuild changes the key,
// so a cache never outlives the code that wrote it.
std::string build_identity() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  struct stat st {};
  if (ec || ::stat(exe.c_str(), &st) != 0) return "";
  return exe.string() + " " + std::to_string(st.st_size) + " " + std::to_string(st.st_mtime);
}

Result<std::string> cache_key(const InstructionSet& train, const CategoryTable& table,
                              const MatcherOptions& opts) {
  const std::string build = build_identity();
  if (build.empty()) return Error{"matcher cache", "cannot identify the running build"};
  BinaryWriter w;
  w.str("cogddn-matcher-cache 1");
  w.str(build);
  // field by field: the struct's padding bytes are not part of the options
  const FeatureOptions& f = opts.features;
  const BaseScorerOptions& b = opts.scorer;
  w.pod(opts.use_wordnet), w.pod(f.lemmas), w.pod(f.stop_words), w.pod(f.bigrams);
  w.pod(f.bigram_weight), w.pod(f.wordnet_senses), w.pod(f.synonym_weight);
  w.pod(f.similar_weight), w.pod(f.derived_weight), w.pod(f.hypernym_weight);
  w.pod(f.gloss_weight), w.pod(b.linear.loss), w.pod(b.linear.epochs);
  w.pod(b.linear.learning_rate), w.pod(b.linear.l2), w.pod(b.linear.positive_weight);
  w.pod(b.linear.seed), w.pod(b.category_example_weight), w.pod(b.attribute_example_weight);
  w.pod(b.neighbour_votes), w.pod(opts.calibration_folds), w.pod(opts.refusal.visible_count);
  w.pod(opts.refusal.near_count), w.pod(opts.refusal.seed), w.pod(opts.max_attributes);
  w.pod(opts.extra_attributes), w.pod(opts.refusal_gate), w.pod(opts.seed);
  for (const Instruction& ins : train.items()) {
    w.str(ins.text);
    for (const std::string& c : ins.categories) w.str(c);
    w.str("");
  }
  w.str("outside");
  for (const std::string& text : train.outside()) w.str(text);
  auto attributes = category_attributes(table, opts.extra_attributes);
  if (!attributes) return attributes.error();
  for (const Category& c : table.all()) {
    w.str(c.name);
    for (const std::string& a : (*attributes)[size_t(c.index)]) w.str(a);
  }
  return sha256_hex(w.bytes());
}

void prune(const fs::path& dir) {
  std::error_code ec;
  std::vector<std::pair<fs::file_time_type, fs::path>> files;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().extension() == ".matcher") files.emplace_back(e.last_write_time(ec), e.path());
  std::sort(files.rbegin(), files.rend());
  for (size_t k = kKeptFiles; k < files.size(); ++k) fs::remove(files[k].second, ec);
}

}  // namespace

std::string matcher_cache_dir() {
  if (const char* dir = std::getenv("COGDDN_MATCHER_CACHE"); dir && *dir)
    return std::string(dir) == "off" ? "" : dir;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg)
    return std::string(xdg) + "/cogddn/matcher";
  if (const char* home = std::getenv("HOME"); home && *home)
    return std::string(home) + "/.cache/cogddn/matcher";
  return "";
}

std::string DemandMatcher::save() const {
  BinaryWriter w;
  w.pod(options_);
  w.pod(uint64_t(names_.size()));
  for (const std::string& n : names_) w.str(n);
  w.pod(uint64_t(attributes_of_.size()));
  for (const std::vector<size_t>& of : attributes_of_) w.pods(of);
  w.pod(uint64_t(attributes_.size()));
  for (const Attribute& a : attributes_) w.str(a.text), write_sparse(w, a.vector);
  scorer_.save(w);
  w.pod(calibrator_.weights());
  w.pod(gated_);
  w.pod(gate_.weights());
  w.pod(gate_threshold_);
  w.pod(threshold_);
  w.pod(training_);
  return w.bytes();
}

DemandMatcher DemandMatcher::load(std::string_view bytes, const CategoryTable& table) {
  BinaryReader r(bytes);
  DemandMatcher m;
  m.options_ = r.pod<MatcherOptions>();
  const WordNet* wordnet = nullptr;
  if (m.options_.use_wordnet) {
    auto wn = WordNet::open();
    if (!wn) throw std::runtime_error(wn.error().message());
    wordnet = *wn;
  }
  m.names_.resize(size_t(r.pod<uint64_t>()));
  for (std::string& n : m.names_) n = r.str();
  m.attributes_of_.resize(size_t(r.pod<uint64_t>()));
  for (std::vector<size_t>& of : m.attributes_of_) of = r.pods<size_t>();
  m.attributes_.resize(size_t(r.pod<uint64_t>()));
  for (Attribute& a : m.attributes_) a.text = r.str(), a.vector = read_sparse(r);
  m.scorer_.load(r, wordnet);
  m.calibrator_.set_weights(r.pod<std::array<double, kCalibrationFeatures + 1>>());
  m.gated_ = r.pod<bool>();
  m.gate_.set_weights(r.pod<std::array<double, kCalibrationFeatures + 1>>());
  m.gate_threshold_ = r.pod<double>();
  m.threshold_ = r.pod<double>();
  m.training_ = r.pod<MatcherTraining>();
  if (!r.at_end() || m.names_.size() != table.size()) throw std::runtime_error("not this table's");
  for (size_t c = 0; c < m.names_.size(); ++c) m.index_.emplace(m.names_[c], c);
  m.negation_ = NegationParser(table, wordnet);
  m.new_cache();
  return m;
}

Result<DemandMatcher> DemandMatcher::train_cached(const InstructionSet& train,
                                                  const CategoryTable& table,
                                                  const MatcherOptions& opts) {
  const std::string dir = matcher_cache_dir();
  auto key = dir.empty() ? Result<std::string>(Error{"", ""}) : cache_key(train, table, opts);
  if (!key) return DemandMatcher::train(train, table, opts);
  const fs::path path = fs::path(dir) / (*key + ".matcher");
  if (auto bytes = read_text_file(path.string()); bytes) {
    try {
      return DemandMatcher::load(*bytes, table);
    } catch (const std::exception&) {
      // a damaged or foreign file: train again and replace it
    }
  }
  auto m = DemandMatcher::train(train, table, opts);
  if (!m) return m;
  std::error_code ec;
  fs::create_directories(dir, ec);
  // a cache that cannot be written costs the next process a training, nothing more
  if (!ec && write_file_atomic(path.string(), m->save()).ok()) prune(dir);
  return m;
}

}  // namespace cogddn::core
