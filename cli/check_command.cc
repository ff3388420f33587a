// f2s check SCENE CONSTRAINTS [--mode M] [--json report.json]
#include <iostream>

#include "checks/evaluate.h"
#include "checks/floor_area_bound.h"
#include "cli/commands.h"
#include "cli/report_table.h"
#include "cli/scene_inputs.h"
#include "dsl/scene_io.h"

namespace f2s::cli {

void RegisterCheck(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand("check", "Run every exact check; exit 0 when all T1 constraints pass in every mode");
  auto scene = std::make_shared<std::string>();
  auto constraints = std::make_shared<std::string>();
  auto mode = std::make_shared<std::string>();
  auto json = std::make_shared<std::string>();
  auto failures = std::make_shared<bool>(false);
  auto no_implicit = std::make_shared<bool>(false);
  cmd->add_option("scene", *scene, "scene file, or a constraint file that names its scene")->required();
  cmd->add_option("constraints", *constraints, "constraint file (may be left out when it names its scene: give it alone)");
  cmd->add_option("--mode", *mode, "check one mode only");
  cmd->add_option("--json", *json, "write the report as JSON (schema in docs/report.md)");
  cmd->add_flag("--failures", *failures, "list failing constraints only");
  cmd->add_flag("--no-implicit", *no_implicit, "do not add the T1 constraints a file leaves out");
  cmd->callback([=]() {
    Inputs in = LoadInputs(*scene, *constraints, !*no_implicit, /*require_constraints=*/true);
    if (!mode->empty() && !in.constraints->FindMode(*mode))
      throw InputError(*constraints, "/modes", "no mode \"" + *mode + "\"");
    EvaluateOptions opt;
    opt.only_mode = *mode;
    Evaluation e = Evaluate(in.scene, in.room, *in.constraints, opt);
    PrintEvaluation(e, std::cout, *failures);
    PrintTierSummary(e, std::cout);
    // An over-furnished file fails T1 in every layout, not only in this one.
    Json excess = Json::array();
    for (const auto& x : FloorAreaExcesses(in.scene, in.room, *in.constraints)) {
      if (!mode->empty() && x.mode != *mode) continue;
      std::cerr << "f2s check: no layout can meet T1 here: " << Describe(x) << "\n";
      excess.push_back(ToJson(x));
    }
    if (!json->empty()) {
      Json report = {{"format", "function2scene/report@1"}, {"scene", *scene}, {"constraints", *constraints},
                     {"evaluation", ToJson(e)}, {"floor_area_excess", excess}};
      WriteFileAtomically(*json, report.dump(1) + "\n");
    }
    *exit_code = e.t1_all_pass() ? kExitOk : kExitUnmet;
  });
}

}  // namespace f2s::cli
