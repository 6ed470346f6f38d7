tree_plugins += shared_module('tensile_tester', 'tensile_tester.c', kwargs : plugin_kwargs, dependencies : m)
