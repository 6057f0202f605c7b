// What a command may draw on its terminal: colour (--color=auto|always|never,
// NO_COLOR) and progress bars (only on a terminal, never with -q). Decided once
// in each command's CLI; the layers below take plain bools.
#pragma once
#include <string>

namespace sc {

enum class ColorMode { automatic, always, never };

// "auto" | "always" | "never" (also "yes"/"no" and "force" as GNU tools take them).
bool parse_color_mode(const std::string& text, ColorMode& out);

// always: yes; never: no; auto: `fd` is a terminal, TERM is not "dumb" and NO_COLOR
// (https://no-color.org) is unset or empty. An explicit --color=always wins over NO_COLOR.
bool use_color(ColorMode mode, int fd);

// `fd` is a terminal (progress bars are drawn only there).
bool is_terminal(int fd);

}  // namespace sc
