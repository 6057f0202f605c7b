#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "cli/validators.h"
#include "cli/batch_cli.h"
#include "cli/commands.h"
#include "core/exit_status.h"
#include "core/text_util.h"

namespace fs = std::filesystem;
#include "cli/renderer_option.h"

namespace sc {
namespace {

// The file's bytes to standard output, unbuffered by iostreams.
bool copy_to_stdout(const std::string& path, std::string& why) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) {
    why = "cannot read the render back";
    return false;
  }
  char buf[1 << 16];
  size_t n;
  bool ok = true;
  while (ok && (n = std::fread(buf, 1, sizeof buf, f)) > 0) ok = std::fwrite(buf, 1, n, stdout) == n;
  std::fclose(f);
  ok = ok && std::fflush(stdout) == 0;
  if (!ok) why = "cannot write to standard output";
  return ok;
}

}  // namespace

int cmd_render(int argc, char** argv) {
  CLI::App app{"Render one case to an image file (.png: clamped and quantised to 8 bits; .exr: 32-bit float).",
               "shadercheck render"};
  BatchCli cli;
  cli.options.setup.memory_limit_mb = kDefaultWorkerMemoryMb;
  std::string case_path, output, stdout_format = "png";
  app.add_option("case", case_path, "the case file")->required()->check(CLI::ExistingFile);
  app.add_option("-o,--output", output, "the image to write (.png or .exr; '-': standard output, see --type)")
      ->required();
  app.add_option("--type", stdout_format, "the format of `-o -`: png (default) or exr")
      ->check(CLI::IsMember({"png", "exr"}));
  app.add_option("--timeout", cli.options.pool.timeout_s, "time limit in seconds (default 10)")
      ->check(finite_range(0.05, 86400.0));
  app.add_option("--vertex", cli.options.vertex_override, "use this vertex shader for the main object");
  app.add_option("--fragment", cli.options.fragment_override, "use this fragment shader for the main object");
  add_color_option(app, cli.color);
  add_renderer_option(app, cli.options.setup.renderer);
  int status = 0;
  if (parse_or_exit(app, argc, argv, status)) return status;
  cli.options.paths = {case_path};
  cli.options.pool.jobs = 1;
  cli.options.run.mode = RunMode::render;
  if (output != "-") {
    cli.options.run.render_output = output;
    return run_batch_cli(cli, "render");
  }
  // `-o -`: the worker writes a file in a private folder; its bytes go to standard
  // output, and every line the command prints goes to standard error.
  if (::isatty(STDOUT_FILENO)) {
    std::cerr << "shadercheck render: error: -o - writes a binary image: redirect standard output to a file or a pipe\n";
    return to_int(ExitStatus::usage);
  }
  std::string tmpl = (fs::temp_directory_path() / "shadercheck-render-XXXXXX").string();
  if (!::mkdtemp(tmpl.data())) {
    std::cerr << "shadercheck render: error: cannot make a temporary folder\n";
    return to_int(ExitStatus::usage);
  }
  cli.options.run.render_output = tmpl + "/render." + stdout_format;
  cli.console_to_stderr = true;
  cli.quiet = true;
  status = run_batch_cli(cli, "render");
  std::string why;
  if (status == 0 && !copy_to_stdout(cli.options.run.render_output, why)) {
    std::cerr << "shadercheck render: error: " << why << "\n";
    status = to_int(ExitStatus::usage);
  }
  std::error_code ec;
  fs::remove_all(tmpl, ec);
  return status;
}

}  // namespace sc
