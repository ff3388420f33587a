# llm: see later issues
