tree_plugins += shared_module('shear_box', 'shear_box.c', kwargs : plugin_kwargs, dependencies : m)
