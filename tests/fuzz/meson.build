# libFuzzer harness of the experiment-file parser and validator (tools/fuzz).
# The core is linked in with registry_c_args so that the harness finds the
# plugins of this build tree.
fuzz_config = executable('fuzz-config', 'fuzz_config.c',
  dependencies : core_dep, c_args : registry_c_args,
  link_args : ['-fsanitize=fuzzer'],
  build_by_default : true)
# the harness itself over the kept crashers and the malformed files (no fuzzing)
test('fuzz-replay', fuzz_config,
  args : ['-runs=0', meson.current_source_dir() / 'regressions',
          meson.current_source_dir() / '..' / 'configs' / 'bad'],
  timeout : 300, suite : 'fuzz')
