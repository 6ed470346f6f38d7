tree_plugins += shared_module('scene', 'scene.c', kwargs : plugin_kwargs, dependencies : m)
