// wingbeat_json_check FILE CHECK...: asserts measured values of a verification JSON summary.
// A CHECK is "key<=value", "key>=value" or "key=target+-tolerance". Prints one line per check
// with the measured value; exits 1 if any check fails or a key is missing (or null).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s FILE key<=v|key>=v|key=t+-tol ...\n", argv[0]);
    return 2;
  }
  std::ifstream in(argv[1]);
  if (!in) {
    std::fprintf(stderr, "json_check: cannot read '%s' (did the verification run fail?)\n", argv[1]);
    return 1;
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  std::map<std::string, double> values;
  const std::regex pair("\"([A-Za-z0-9_]+)\"\\s*:\\s*([-+0-9.eE]+|null)");
  for (std::sregex_iterator it(text.begin(), text.end(), pair), end; it != end; ++it)
    values[(*it)[1]] = (*it)[2] == "null" ? NAN : std::strtod((*it)[2].str().c_str(), nullptr);

  int failures = 0;
  const std::string number = "[-+]?[0-9]*\\.?[0-9]+(?:[eE][-+]?[0-9]+)?";
  const std::regex check("([A-Za-z0-9_]+)(<=|>=|=)(" + number + ")(\\+-(" + number + "))?");
  for (int i = 2; i < argc; ++i) {
    std::smatch m;
    const std::string c = argv[i];
    if (!std::regex_match(c, m, check)) {
      std::fprintf(stderr, "json_check: malformed check '%s'\n", argv[i]);
      return 2;
    }
    const auto found = values.find(m[1]);
    const double bound = std::strtod(m[3].str().c_str(), nullptr);
    bool ok = false;
    double v = NAN;
    if (found != values.end()) {
      v = found->second;
      if (m[2] == "<=") ok = v <= bound;
      else if (m[2] == ">=") ok = v >= bound;
      else ok = std::abs(v - bound) <= std::strtod(m[5].str().c_str(), nullptr);
    }
    std::printf("%s %-40s measured %.9g\n", ok ? "PASS" : "FAIL", argv[i], v);
    failures += ok ? 0 : 1;
  }
  return failures == 0 ? 0 : 1;
}
