# -ftrapping-math undoes the project's -fno-trapping-math for this kernel alone: with
# it GCC 12 vectorises none of the kernel's loops (8 without; 4.1 against 13.1 ns per
# contact, bench/kernel.c), while it makes hertz_mindlin's and the core's vectorise more
contact_model_args += {'linear' : ['-ftrapping-math']}
tree_plugins += shared_module('linear', 'linear.c', kwargs : plugin_kwargs,
  dependencies : m, c_args : contact_model_args['linear'])
