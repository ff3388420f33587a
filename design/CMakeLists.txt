# design (issue 7): `f2s design`, the whole pipeline (room -> furniture draft
# -> constraints -> solve -> judges -> reports) above llm, solver and render.
f2s_library(design
  SOURCES design.cc
  DEPS f2s_llm f2s_solver f2s_render)
