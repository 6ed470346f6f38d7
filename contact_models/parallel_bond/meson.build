tree_plugins += shared_module('parallel_bond', 'parallel_bond.c', kwargs : plugin_kwargs, dependencies : m)
