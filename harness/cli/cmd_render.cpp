#include "cli/batch_cli.h"
#include "cli/commands.h"
#include "cli/renderer_option.h"

namespace sc {

int cmd_render(int argc, char** argv) {
  CLI::App app{"Render one case to an image file (.png: clamped and quantised to 8 bits; .exr: 32-bit float).",
               "shadercheck render"};
  BatchCli cli;
  std::string case_path;
  app.add_option("case", case_path, "the case file")->required()->check(CLI::ExistingFile);
  app.add_option("-o,--output", cli.options.run.render_output, "the image to write (.png or .exr)")->required();
  app.add_option("--timeout", cli.options.pool.timeout_s, "time limit in seconds (default 10)");
  app.add_option("--vertex", cli.options.vertex_override, "use this vertex shader for the main object");
  app.add_option("--fragment", cli.options.fragment_override, "use this fragment shader for the main object");
  add_renderer_option(app, cli.options.setup.renderer);
  int status = 0;
  if (parse_or_exit(app, argc, argv, status)) return status;
  cli.options.paths = {case_path};
  cli.options.pool.jobs = 1;
  cli.options.run.mode = RunMode::render;
  return run_batch_cli(cli, "render");
}

}  // namespace sc
