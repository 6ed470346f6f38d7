tree_plugins += shared_module('compression_platen', 'compression_platen.c', kwargs : plugin_kwargs, dependencies : m)
