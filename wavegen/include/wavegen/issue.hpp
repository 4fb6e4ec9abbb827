#pragma once
// Validation result shared by all wavegen specs.
#include <stdexcept>
#include <string>
#include <vector>

namespace sphflume::wavegen {

// One finding of a validation: the scene key it concerns, the offending value,
// the allowed range in words, and whether it stops the run (error) or only teaches (warning).
struct Issue {
  std::string key;
  double value = 0.0;
  std::string allowed;
  bool is_error = true;
};

// Thrown by constructors that receive a spec with errors; what() lists every error.
class ValidationError : public std::invalid_argument {
 public:
  explicit ValidationError(std::vector<Issue> issues);
  const std::vector<Issue>& issues() const noexcept { return issues_; }

 private:
  std::vector<Issue> issues_;
};

// "key = value: allowed" (prefixed "error" or "warning").
std::string format_issue(const Issue& issue);
bool has_errors(const std::vector<Issue>& issues);
// Throws ValidationError holding the errors (warnings are dropped) if there are any.
void throw_if_errors(const std::vector<Issue>& issues);

}  // namespace sphflume::wavegen
