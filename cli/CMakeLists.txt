add_executable(f2s main.cc scene_inputs.cc validate_command.cc)
target_link_libraries(f2s PRIVATE f2s_dsl CLI11::CLI11)
