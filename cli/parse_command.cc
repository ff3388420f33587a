// f2s parse BRIEF -o constraints.json [--scene scene.json]: a design brief
// turned into a constraint file by an LLM (llm/parse.h), validated (and bound
// to the scene when one is given), written whole or not at all.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "cli/commands.h"
#include "cli/llm_options.h"
#include "dsl/constraint_kinds.h"
#include "dsl/input_error.h"
#include "dsl/scene_io.h"
#include "llm/client.h"
#include "llm/parse.h"

namespace f2s::cli {

namespace {

namespace fs = std::filesystem;

std::string ReadBrief(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot read the brief");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

// Options shared by the commands that call an LLM.
void AddLlmOptions(CLI::App* cmd, llm::LlmOverrides* o) {
  cmd->add_option("--base-url", o->base_url, "OpenAI-compatible endpoint, e.g. http://127.0.0.1:8080/v1 (default: $F2S_LLM_BASE_URL)");
  cmd->add_option("--model", o->model, "model name (default: $F2S_LLM_MODEL); the key comes only from $F2S_LLM_API_KEY or $OPENAI_API_KEY");
  cmd->add_option_function<double>("--timeout", [o](double v) { o->timeout_s = v; }, "total seconds per request (default 600)")
      ->check(CLI::PositiveNumber);
  cmd->add_option_function<int>("--retries", [o](int v) { o->max_retries = v; }, "retries after 429, 5xx and network errors (default 4)")
      ->check(CLI::Range(0, 20));
  cmd->add_option_function<int>("--max-tokens", [o](int v) { o->max_tokens = v; }, "max_tokens of each request (default: the server's)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag_function("--no-structured", [o](int64_t) { o->structured_output = false; },
                         "never send response_format (for servers that mishandle JSON schemas)");
}

void RegisterParse(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand("parse", "Turn a design brief into a constraint file with an LLM");
  struct Args {
    std::string brief, output, scene, example;
    int repair_rounds = 1;
    llm::LlmOverrides llm;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("brief", a->brief, "the design brief (text or Markdown)")->required();
  cmd->add_option("-o,--output", a->output, "constraint file to write (function2scene/constraints@1)")->required();
  cmd->add_option("--scene", a->scene, "scene to bind the constraints to (its names are shown to the model)");
  cmd->add_option("--example", a->example, "one-shot example directory (default: examples/spare_room)");
  cmd->add_option("--repair-rounds", a->repair_rounds, "round trips that send validation errors back (default 1)")
      ->check(CLI::Range(0, 5));
  AddLlmOptions(cmd, &a->llm);
  cmd->callback([a, exit_code]() {
    const std::string brief = ReadBrief(a->brief);
    std::error_code ec;
    fs::path dir = fs::path(a->output).parent_path();
    if (!dir.empty() && !fs::is_directory(dir, ec))
      throw InputError(a->output, "", "the output directory does not exist");
    if (!a->scene.empty()) (void)LoadScene(a->scene);  // bad input fails before any call is paid for

    llm::LlmConfig config = llm::ApplyOverrides(llm::ConfigFromEnvironment(), a->llm);
    if (!config.Configured()) throw llm::LlmError("f2s parse needs an LLM: " + config.Problem());
    llm::LlmClient client(config);
    llm::ParseOptions opts;
    opts.example_dir = a->example;
    opts.scene_path = a->scene;
    opts.output_path = a->output;
    opts.brief_path = a->brief;
    opts.repair_rounds = a->repair_rounds;
    llm::ParseResult r;
    try {
      r = llm::ParseBrief(client, brief, opts);
    } catch (const llm::ParseFailure& e) {
      throw llm::ParseFailure(std::string(e.what()) + " (llm: " + client.usage().Summary() + ")", e.raw_answer_path());
    }
    WriteFileAtomically(a->output, r.constraints.dump(1) + "\n");

    std::map<int, int> per_tier;
    int judged = 0;
    for (const auto& c : r.set.constraints) {
      per_tier[c.tier]++;
      const KindSpec* k = FindKind(c.kind);
      if (k && k->cls == KindClass::kJudged) ++judged;
    }
    std::cout << "wrote " << a->output << ": " << r.set.constraints.size() << " constraints (";
    for (int t = 1; t <= 6; ++t) std::cout << (t > 1 ? " " : "") << "T" << t << "=" << per_tier[t];
    std::cout << "; " << judged << " judged by an LLM/VLM), " << r.set.personas.size() << " personas, "
              << r.set.activities.size() << " activities, " << r.set.modes.size() << " modes"
              << (a->scene.empty() ? "" : ", bound to " + a->scene) << "\n";
    if (r.rounds > 1) std::cout << "repaired after " << r.repaired.size() << " validation errors in the first answer\n";
    std::cout << "llm: " << client.usage().Summary() << " [" << client.config().model << " at "
              << client.EndpointForDisplay() << "]\n";
    *exit_code = kExitOk;
  });
}

}  // namespace f2s::cli
