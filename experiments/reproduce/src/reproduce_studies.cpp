#include "reproduce_studies.hpp"

namespace catchopt::reproduce {

std::string flowMapField(const std::string& text, const std::string& key) {
  const std::string tag = key + ":";
  std::size_t at = text.find(tag);
  // A whole key only: "gravity:" must not match inside "weight_gravity:".
  while (at != std::string::npos && at > 0 && text[at - 1] != '{' && text[at - 1] != ' ' && text[at - 1] != ',') {
    at = text.find(tag, at + 1);
  }
  if (at == std::string::npos) return "";
  std::size_t begin = at + tag.size();
  while (begin < text.size() && text[begin] == ' ') ++begin;
  if (begin >= text.size()) return "";
  const std::size_t end = text[begin] == '[' ? text.find(']', begin) + 1 : text.find_first_of(",}", begin);
  return text.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
}

std::string throwLabel(const std::string& ball) {
  const std::string seed = flowMapField(ball, "random_seed");
  return seed.empty() ? "report's ball" : "seed " + seed;
}

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

void writeStudyReadme(const Context& context, const Finding& f, const fs::path& folder, const std::string& what,
                      const std::vector<std::string>& experiment_files, const std::vector<std::string>& files) {
  std::string text = "# " + f.title + "\n\n" + what + "\n\nMade by `scripts/make_study_results.sh` (`catchopt reproduce " +
                     std::string(context.quick() ? "--quick " : "") + "--only " + f.id +
                     "`, the finding `" + f.id + "` of results/report/REPORT.md) from";
  for (std::size_t k = 0; k < experiment_files.size(); ++k) {
    text += (k ? (k + 1 == experiment_files.size() ? " and " : ", ") : " ") + std::string("[") + experiment_files[k] +
            "](../../" + experiment_files[k] + ")";
  }
  text += ".\n\n";
  text += "- **The report:** " + f.report_claim + "\n";
  text += "- **Ours:** " + f.ours + "\n";
  text += "- **Verdict: " + std::string(toString(f.verdict)) + "** (rule: " + f.rule + ")\n";
  if (!f.quick_note.empty()) text += "- **Quick run:** " + f.quick_note + "\n";
  text += "\n" + f.explanation + "\n\n";
  for (const std::string& block : f.details) text += block + "\n";
  text += "Files:";
  for (const std::string& file : files) text += " [" + file + "](" + file + ");";
  text.back() = '.';
  writeText(folder / "README.md", text + "\n");
}

}  // namespace catchopt::reproduce
