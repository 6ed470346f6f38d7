core_sources = files(
  'balls.c',
  'bonds.c',
  'calibrate.c',
  'checkpoint.c',
  'clumps.c',
  'domain.c',
  'cluster.c',
  'config.c',
  'crash.c',
  'describe.c',
  'escape.c',
  'experiment.c',
  'forces.c',
  'budget.c',
  'generate.c',
  'geometry.c',
  'host.c',
  'json.c',
  'materials.c',
  'motion.c',
  'ranks.c',
  'neighbor.c',
  'order.c',
  'outflow.c',
  'params.c',
  'quantities.c',
  'region.c',
  'registry.c',
  'results.c',
  'run.c',
  'screen.c',
  'sampler.c',
  'sim.c',
  'summary.c',
  'sweep.c',
  'templates.c',
  'threads.c',
  'units.c',
  'vtk.c',
  'wallindex.c',
  'walls.c',
  'wallspec.c',
  'xdmf.c',
)

registry_c_args = [
  '-DHEMPDEM_BUILD_ROOT="@0@"'.format(meson.project_build_root()),
  '-DHEMPDEM_BUILD_PLUGIN_DIRS="@0@"'.format(':'.join(build_plugin_dirs)),
  '-DHEMPDEM_PLUGIN_INSTALL_DIR="@0@"'.format(plugin_dir),
]

core_inc = include_directories('.', 'include/hempdem')
core_deps = [glib, yaml, hdf5, dl, m, openmp, mpi]
if mpi.found()
  registry_c_args += '-DHEMPDEM_HAVE_MPI'
endif
hempdem_core = static_library('hempdem-core', core_sources, version_h,
  include_directories : [core_inc, abi_inc],
  c_args : registry_c_args,
  dependencies : core_deps)
core_dep = declare_dependency(link_with : hempdem_core,
  include_directories : [core_inc, abi_inc],
  dependencies : core_deps)
