# llm: the OpenAI-compatible chat client (libcurl), JSON extraction from
# answers, brief -> constraints, room description -> structure, judges.
f2s_library(llm
  SOURCES client.cc json_extract.cc ask.cc parse.cc judge.cc room.cc
  DEPS f2s_dsl CURL::libcurl nlohmann_json::nlohmann_json)
# The one-shot example is read at run time; this is the last place looked.
target_compile_definitions(f2s_llm PRIVATE F2S_DEFAULT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
