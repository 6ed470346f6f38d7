tree_plugins += shared_module('hertz_mindlin', 'hertz_mindlin.c', kwargs : plugin_kwargs, dependencies : m)
