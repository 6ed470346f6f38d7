# Benchmark programs (not tests, not installed): bench/run and docs/performance.md use them.
executable('hempdem-bench-kernel', 'kernel.c', dependencies : core_dep,
  c_args : registry_c_args, install : false)
