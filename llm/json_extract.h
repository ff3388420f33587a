#pragma once
// Getting the JSON object out of a model's answer. Models wrap JSON in
// ```json fences, put prose before or after it, or think aloud first
// (<think>...</think>); structured output makes this rarer, not impossible.
#include <string>

#include "dsl/json_view.h"

namespace f2s::llm {

// The JSON text found in `answer`, tried in this order: the whole answer
// (after removing <think> blocks), each fenced block (```json or ```), then
// each balanced {...} object from the left (braces inside strings ignored).
// The first candidate that parses wins. Returns false and sets `*why` when no
// candidate parses: the reason names the best candidate's parse error.
bool ExtractJsonText(const std::string& answer, std::string* json_text, std::string* why);

// As above, parsed; throws InputError(label, "", reason) when nothing parses.
Json ExtractJson(const std::string& answer, const std::string& label);

// `answer` without <think>...</think> blocks (an unterminated one is removed
// to the end), trimmed.
std::string StripThinking(const std::string& answer);

}  // namespace f2s::llm
