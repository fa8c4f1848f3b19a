#pragma once
/// \file summary.hpp
/// The measured numbers of a verification program: printed as a table and written as a flat
/// JSON object (`--json FILE`) that the CTest check asserts on. Keys keep insertion order.

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace wingbeat::verification {

class Summary {
 public:
  explicit Summary(std::string study) : study_(std::move(study)) {}

  void add(const std::string& key, double value, const std::string& note = "") {
    entries_.push_back({key, value, note});
  }

  void print() const {
    std::printf("\n== %s: measured ==\n", study_.c_str());
    for (const auto& e : entries_)
      std::printf("  %-34s %-16.9g %s\n", e.key.c_str(), e.value, e.note.c_str());
  }

  void write_json(const std::string& file) const {
    std::ostringstream out;
    out << std::setprecision(std::numeric_limits<double>::max_digits10);
    out << "{\n  \"study\": \"" << study_ << "\"";
    for (const auto& e : entries_) {
      out << ",\n  \"" << e.key << "\": ";
      if (std::isfinite(e.value)) out << e.value; else out << "null";
    }
    out << "\n}\n";
    const std::string tmp = file + ".tmp";
    {
      std::ofstream f(tmp);
      if (!f) throw std::runtime_error("cannot write JSON summary '" + file + "'");
      f << out.str();
    }
    if (std::rename(tmp.c_str(), file.c_str()) != 0)
      throw std::runtime_error("cannot rename '" + tmp + "' to '" + file + "'");
  }

 private:
  struct Entry {
    std::string key;
    double value;
    std::string note;
  };
  std::string study_;
  std::vector<Entry> entries_;
};

/// Least-squares slope of log(err) against log(h): the observed convergence order.
inline double fitted_order(const std::vector<double>& h, const std::vector<double>& err) {
  const std::size_t n = h.size();
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = std::log(h[i]), y = std::log(err[i]);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

/// "32,48,64" -> {32, 48, 64} (command-line lists of sizes or numbers).
inline std::vector<double> parse_list(const std::string& text) {
  std::vector<double> v;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) v.push_back(std::stod(item));
  return v;
}

}  // namespace wingbeat::verification
