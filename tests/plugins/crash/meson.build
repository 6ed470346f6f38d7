# A plugin that crashes on purpose (test_crash.py), in a directory of its own
# so that the other tests' plugin path does not see it.
crash_plugin = shared_module('crasher', 'crasher.c',
  name_prefix : '', include_directories : abi_inc, gnu_symbol_visibility : 'hidden',
  install : false)
crash_plugin_dir = meson.current_build_dir()
