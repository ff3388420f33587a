#pragma once
// Command-line options of the commands that call an LLM (--base-url,
// --model, --timeout, --retries, --max-tokens, --no-structured). The API key
// is deliberately not an option: command lines show up in `ps` and shell
// history, so it comes only from F2S_LLM_API_KEY or OPENAI_API_KEY.
#include <CLI/CLI.hpp>

#include "llm/client.h"

namespace f2s::cli {

void AddLlmOptions(CLI::App* cmd, llm::LlmOverrides* overrides);

}  // namespace f2s::cli
