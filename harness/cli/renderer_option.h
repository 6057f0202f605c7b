// --renderer auto|osmesa|egl[:device N], the same on every command that draws.
#pragma once
#include <CLI/CLI.hpp>

#include "render/renderer.h"

namespace sc {

inline CLI::Option* add_renderer_option(CLI::App& app, RendererConfig& config) {
  return app
      .add_option_function<std::string>(
          "--renderer",
          [&config](const std::string& text) {
            std::string error;
            if (!parse_renderer_spec(text, config, error)) throw CLI::ValidationError("--renderer", error);
          },
          "GL implementation: auto ($SHADERCHECK_RENDERER if set, else OSMesa if it loads, else EGL), "
          "osmesa, egl (surfaceless: llvmpipe), egl:device N (an EGL device, e.g. a GPU)")
      ->type_name("NAME");
}

}  // namespace sc
