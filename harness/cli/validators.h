// Option checks shared by the commands. CLI11's Range lets NaN through (every
// comparison with NaN is false): `--timeout nan` once disabled the time limit.
#pragma once
#include <CLI/CLI.hpp>

#include <cmath>
#include <sstream>
#include <string>

namespace sc {

inline CLI::Validator finite_range(double lo, double hi) {
  std::ostringstream desc;
  desc << "FINITE in [" << lo << " - " << hi << "]";
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        double v = 0;
        size_t used = 0;
        try {
          v = std::stod(text, &used);
        } catch (const std::exception&) {
          return "'" + text + "' is not a number";
        }
        if (used != text.size() || !std::isfinite(v)) return "'" + text + "' is not a finite number";
        if (v < lo || v > hi) {
          std::ostringstream os;
          os << "'" << text << "' is not in [" << lo << ", " << hi << "]";
          return os.str();
        }
        return "";
      },
      desc.str());
}

}  // namespace sc
