#include "cli/batch_cli.h"
#include "cli/commands.h"

namespace sc {

int cmd_bless(int argc, char** argv) {
  CLI::App app{"Render each case with its own shaders and write its golden image, only where the golden is "
               "missing or the render no longer passes against it. Lists every golden written.",
               "shadercheck bless"};
  BatchCli cli;
  add_batch_options(app, cli);
  app.footer("Refuses to write a golden from a render that has NaN/Inf pixels or is blank.\n"
             "Exit status: 0 done; 1 some case could not be blessed; 2 usage or case-file error.");
  int status = 0;
  if (parse_or_exit(app, argc, argv, status)) return status;
  cli.options.run.mode = RunMode::bless;
  cli.list_written = true;
  cli.refresh_digests = true;
  return run_batch_cli(cli, "bless");
}

}  // namespace sc
