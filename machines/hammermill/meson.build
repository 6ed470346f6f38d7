tree_plugins += shared_module('hammermill', 'hammermill.c', kwargs : plugin_kwargs, dependencies : m)
