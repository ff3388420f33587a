// The LLM answer extraction (llm/json_extract.h): whatever a model answers,
// extraction finds a JSON text that parses, or says why there is none.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <string>

#include "dsl/input_error.h"
#include "llm/json_extract.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string answer(reinterpret_cast<const char*>(data), size);
  (void)f2s::llm::StripThinking(answer);
  std::string text, why;
  if (f2s::llm::ExtractJsonText(answer, &text, &why)) {
    // What was extracted is what ExtractJson parses.
    try {
      (void)f2s::llm::ExtractJson(answer, "answer");
    } catch (const f2s::InputError& e) {
      std::cerr << "ExtractJsonText accepted a text that ExtractJson rejects: " << e.what() << "\n";
      std::abort();
    }
  } else if (why.empty()) {
    std::cerr << "ExtractJsonText failed without a reason\n";
    std::abort();
  } else {
    try {
      (void)f2s::llm::ExtractJson(answer, "answer");
      std::cerr << "ExtractJson parsed what ExtractJsonText rejected\n";
      std::abort();
    } catch (const f2s::InputError&) {
    }
  }
  return 0;
}
