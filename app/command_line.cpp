// Options against a command's table, and the nearest name for a misspelt command or option.
#include "command_line.hpp"

#include "io/nearest_name.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

namespace wingbeat::app {

bool first_rank_by_environment() {
  for (const char* key : {"OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK", "SLURM_PROCID"})
    if (const char* v = std::getenv(key)) return std::string(v) == "0";
  return true;
}

void refuse_to_replace(const std::vector<std::string>& outputs, const Options& o) {
  if (o.has("--force")) return;
  for (const auto& path : outputs)
    if (std::filesystem::exists(path))
      throw std::invalid_argument(path + " exists (a run's output or an earlier one's): not replaced; --force replaces "
                                  "it, --out names another file");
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

std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates) {
  const std::string n = io::nearest_name(word, candidates);
  return n.empty() ? "" : " (did you mean '" + n + "'?)";
}

}  // namespace wingbeat::app
