
# llm: the chat client and the LLM layer, against tests/llm/fake_openai_server.py
f2s_test(llm json_extract SOURCES llm/json_extract_test.cc DEPS f2s_llm)
f2s_test(llm client SOURCES llm/client_test.cc DEPS f2s_llm)
target_compile_definitions(test_llm_client PRIVATE F2S_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
f2s_test(llm parse SOURCES llm/parse_test.cc DEPS f2s_llm)
target_compile_definitions(test_llm_parse PRIVATE F2S_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
f2s_test(llm cli_parse SOURCES llm/cli_parse_test.cc DEPS f2s_llm)
target_compile_definitions(test_llm_cli_parse PRIVATE F2S_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}" F2S_TEST_BINARY="$<TARGET_FILE:f2s>")
add_dependencies(test_llm_cli_parse f2s)
f2s_test(llm judge SOURCES llm/judge_test.cc DEPS f2s_llm)
target_compile_definitions(test_llm_judge PRIVATE F2S_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
