
# llm: the chat client and the LLM layer, against tests/llm/fake_openai_server.py
f2s_test(llm json_extract SOURCES llm/json_extract_test.cc DEPS f2s_llm)
f2s_test(llm client SOURCES llm/client_test.cc DEPS f2s_llm)
target_compile_definitions(test_llm_client PRIVATE F2S_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
