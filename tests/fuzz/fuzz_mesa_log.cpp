// libFuzzer target: any bytes as Mesa's compile and link info logs
// (core/mesa_log.cpp), against a fixed pair of shader sources.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/mesa_log.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string log(reinterpret_cast<const char*>(data), size);
  static const std::string vs = "#version 330 core\nlayout(location = 0) in vec3 aPos;\nout vec3 FragPos;\n"
                                "void main() { FragPos = aPos; gl_Position = vec4(aPos, 1.0); }\n";
  static const std::string fs = "#version 330 core\nin vec3 fragPos;\nout vec4 FragColor;\n"
                                "void main() { FragColor = vec4(fragPos, 1.0); }\n";
  sc::parse_mesa_compile_log(log, "a.frag", fs);
  sc::parse_mesa_link_log(log, "a.vert", vs, "a.frag", fs);
  return 0;
}
