tree_plugins += shared_module('vibratory_separator', 'vibratory_separator.c', kwargs : plugin_kwargs,
  dependencies : m)
