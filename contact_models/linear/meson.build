tree_plugins += shared_module('linear', 'linear.c', kwargs : plugin_kwargs, dependencies : m)
