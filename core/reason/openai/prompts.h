// The prompt templates of the model roles, read from assets/prompts/<name>.txt: match,
// explore, exploit, reflect (the paper's P_m, P_e, P_x, P_r), annotate (the expert
// annotator) and repair. A template is a [system] and a [user] section with {{placeholders}};
// lines before the first section are comments. Loading checks every placeholder against
// the ones its role fills, so a typo is an error naming the file and line, not a silent gap.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <string_view>

#include "core/common/result.h"

namespace cogddn::core {

struct PromptTemplate {
  std::string system;  // may be empty
  std::string user;
  std::string source;  // the file it came from
};

using PromptValues = std::map<std::string, std::string, std::less<>>;

class PromptSet {
 public:
  // Loads the six templates from `dir` ("" = assets/prompts); errors name file and line.
  static Result<std::shared_ptr<const PromptSet>> load(const std::string& dir);
  // `name` is one of match, explore, exploit, reflect, annotate, repair.
  const PromptTemplate& get(std::string_view name) const;

 private:
  std::map<std::string, PromptTemplate, std::less<>> templates_;
};

// Each directory's templates, loaded once per process.
Result<std::shared_ptr<const PromptSet>> shared_prompt_set(const std::string& dir);

// Parses one template's text; `role` selects the placeholders it may use.
Result<PromptTemplate> parse_prompt_template(std::string_view text, std::string_view role,
                                             const std::string& source);
// `text` with each {{name}} replaced by values[name]. A name missing from `values` is a
// programmer error (std::invalid_argument): load-time checks make it unreachable for users.
std::string render_prompt(const std::string& text, const PromptValues& values);

}  // namespace cogddn::core
