// Options against a command's table, and the nearest name for a misspelt command or option.
#include "command_line.hpp"

#include <algorithm>
#include <cstdlib>

namespace wingbeat::app {

bool first_rank_by_environment() {
  for (const char* key : {"OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK", "SLURM_PROCID"})
    if (const char* v = std::getenv(key)) return std::string(v) == "0";
  return true;
}

double Options::real(const std::string& k) const {
  if (!has(k)) throw std::invalid_argument("missing option " + k);
  return number(k, values.at(k).front());
}

namespace {

const OptionSpec* find_option(const OptionList& options, const std::string& name) {
  for (const auto& o : options)
    if (name == o.name) return &o;
  return nullptr;
}

std::vector<std::string> option_names(const OptionList& options) {
  std::vector<std::string> names;
  for (const auto& o : options) names.emplace_back(o.name);
  return names;
}

/// Optimal string alignment distance: Levenshtein with a swap of neighbours as one edit
/// ("rnu" is one edit from "run").
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
    for (std::size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

}  // namespace

Options parse(const std::vector<std::string>& args, const OptionList& options) {
  Options o;
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.rfind("--", 0) != 0) { o.positional.push_back(a); continue; }
    const OptionSpec* spec = find_option(options, a);
    if (spec == nullptr) throw std::invalid_argument("unknown option '" + a + "'" + did_you_mean(a, option_names(options)));
    if (i + spec->values >= args.size())
      throw std::invalid_argument("option " + a + " needs " + std::to_string(spec->values) + " value(s)");
    auto& v = o.values[a];
    for (int k = 0; k < spec->values; ++k) v.push_back(args[++i]);
  }
  return o;
}

std::string unknown_option(const std::vector<std::string>& args, const OptionList& options) {
  for (std::size_t i = 1; i < args.size(); ++i) {
    if (args[i].rfind("--", 0) != 0) continue;
    const OptionSpec* spec = find_option(options, args[i]);
    if (spec == nullptr) return args[i];
    i += static_cast<std::size_t>(spec->values);
  }
  return "";
}

std::string nearest_name(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best, begun;
  std::size_t best_distance = std::max<std::size_t>(2, word.size() / 3) + 1;
  int begins = 0;
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_distance) best_distance = d, best = c;
    if (word.size() >= 2 && c.rfind(word, 0) == 0) ++begins, begun = c;
  }
  if (best.empty() && begins == 1) return begun;
  return best;
}

std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates) {
  const std::string n = nearest_name(word, candidates);
  return n.empty() ? "" : " (did you mean '" + n + "'?)";
}

}  // namespace wingbeat::app
