#include "core/terminal.h"

#include <unistd.h>

#include <cstdlib>
#include <cstring>

namespace sc {

bool parse_color_mode(const std::string& t, ColorMode& out) {
  if (t == "auto" || t == "tty" || t == "if-tty") out = ColorMode::automatic;
  else if (t == "always" || t == "yes" || t == "force") out = ColorMode::always;
  else if (t == "never" || t == "no" || t == "none") out = ColorMode::never;
  else return false;
  return true;
}

bool is_terminal(int fd) { return ::isatty(fd) == 1; }

bool use_color(ColorMode mode, int fd) {
  switch (mode) {
    case ColorMode::always: return true;
    case ColorMode::never: return false;
    case ColorMode::automatic: break;
  }
  const char* no_color = std::getenv("NO_COLOR");
  if (no_color && *no_color) return false;
  const char* term = std::getenv("TERM");
  if (term && std::strcmp(term, "dumb") == 0) return false;
  return is_terminal(fd);
}

}  // namespace sc
