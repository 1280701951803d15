# Sources of the ga area (owned by its author; listed by hand).
target_sources(leggen_core PRIVATE
  bound_penalty.cpp
  cma_es.cpp
  genome.cpp
  nsga2.cpp
  operators.cpp
  optimizer.cpp
  optimizer_settings.cpp
  pareto.cpp
  simple_ga.cpp
  state_json.cpp)
