f2s_library(solver
  SOURCES pose_table.cc top_arrangement.cc constructive_start.cc term_builder.cc move_util.cc moves.cc group_moves.cc targeted_moves.cc hygiene.cc layout_solver.cc solve_report.cc
  DEPS f2s_checks f2s_costs Ceres::ceres Threads::Threads)
# repair (issue 6): the paper's check-and-repair loop as a baseline, its
# refinement policies (scripted, llm with recorded/replayed transcripts), and
# the solver-versus-repair comparison behind `f2s compare`.
f2s_library(repair
  SOURCES repair_policy.cc scripted_policy.cc repair.cc chat_transcript.cc llm_policy.cc compare.cc
  DEPS f2s_solver f2s_llm)
