// f2s: the function2scene command line. Dispatches to one function per
// subcommand; only here are input errors caught, printed as one line, and
// turned into exit code 2.
#include <glog/logging.h>

#include <cstdlib>
#include <iostream>

#include "cli/commands.h"
#include "dsl/input_error.h"

int main(int argc, char** argv) {
  using namespace f2s::cli;
  // Ceres reports through glog: an LM step it rejects (a Cholesky that met
  // a singular matrix, which LM answers with more damping) is a WARNING on
  // stderr, even under --quiet. Only its errors are shown, unless
  // F2S_DEBUG_CERES asks for everything.
  if (!std::getenv("F2S_DEBUG_CERES")) FLAGS_minloglevel = google::GLOG_ERROR;
  CLI::App app{"f2s: furniture layout from functional constraints (Function2Scene, numeric engine)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "f2s 0.1.0");
  int exit_code = kExitOk;
  RegisterValidate(app, &exit_code);
  RegisterCheck(app, &exit_code);
  RegisterTool(app, &exit_code);
  RegisterSolve(app, &exit_code);
  RegisterParse(app, &exit_code);
  RegisterRender(app, &exit_code);
  RegisterRoom(app, &exit_code);
  RegisterGenerate(app, &exit_code);
  RegisterRepair(app, &exit_code);
  RegisterCompare(app, &exit_code);
  RegisterDesign(app, &exit_code);
  RegisterMetrics(app, &exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitBadInput;
  } catch (const f2s::InputError& e) {
    std::cerr << "f2s: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "f2s: error: " << e.what() << "\n";
    return kExitBadInput;
  }
  return exit_code;
}
