# The host, in layers; a folder uses only the folders below it (docs/architecture.md):
#   cli -> run -> io, build -> engine -> plugin, parallel -> config -> include/hempdem (ABI)
# Core code includes core headers by their path below core/ ("engine/sim.h") and the
# ABI header by its name ("hempdem-plugin.h").
core_sources = files(
  # config/: the experiment file as a tree, units, parameter tables, materials
  'config/config.c',
  'config/materials.c',
  'config/params.c',
  'config/units.c',
  # parallel/: MPI ranks, threads
  'parallel/ranks.c',
  'parallel/threads.c',
  # plugin/: finding, checking and loading plugins; crash frames
  'plugin/crash.c',
  'plugin/registry.c',
  # engine/: the simulation state and the time step
  'engine/balls.c',
  'engine/bonds.c',
  'engine/clumps.c',
  'engine/domain.c',
  'engine/energy.c',
  'engine/escape.c',
  'engine/geometry.c',
  'engine/messages.c',
  'engine/models.c',
  'engine/motion.c',
  'engine/order.c',
  'engine/outflow.c',
  'engine/quantities.c',
  'engine/rebuild.c',
  'engine/region.c',
  'engine/wallindex.c',
  'engine/walls.c',
  # build/: what machines build: particles, templates, clusters, walls
  'build/budget.c',
  'build/cluster.c',
  'build/factory.c',
  'build/generate.c',
  'build/screen.c',
  'build/sizedist.c',
  'build/spheregrid.c',
  'build/stl.c',
  'build/templates.c',
  'build/wallspec.c',
  # io/: results.h5, summary.json, checkpoints, VTK, XDMF
  'io/checkpoint.c',
  'io/import.c',
  'io/json.c',
  'io/results.c',
  'io/reduce.c',
  'io/sampler.c',
  'io/summary.c',
  'io/vtk.c',
  'io/xdmf.c',
  # run/: the host table, experiment setup, a run, sweeps, calibration
  'run/calibrate.c',
  'run/experiment.c',
  'run/host.c',
  'run/run.c',
  'run/sweep.c',
)
# the engine's files with HDEM_HOT loops (hempdem-plugin.h), apart: tests/isa compiles them
# again without the clones for the baseline hempdem (tests/test_isa.py)
core_hot_sources = files(
  'engine/forces.c',
  'engine/neighbor.c',
  'engine/sim.c',
)
# cli/: the commands' front ends, in the hempdem executable (meson.build)
cli_sources = files(
  'cli/colorby.c',
  'cli/describe.c',
  'cli/draw.c',
  'cli/h5read.c',
  'cli/main.c',
  'cli/optionhelp.c',
  'cli/plot.c',
  'cli/render.c',
  'cli/snapshot.c',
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
# the source revision results.h5 records (io/commit.c.in): `git describe` at build time
git = find_program('git', required : false)
if git.found()
  commit_c = vcs_tag(command : [git, '-C', meson.project_source_root(), 'describe', '--always',
                                '--dirty'],
    input : 'io/commit.c.in', output : 'commit.c', replace_string : '@HEMPDEM_COMMIT@',
    fallback : 'unknown')
else
  commit_c = configure_file(input : 'io/commit.c.in', output : 'commit.c',
    configuration : {'HEMPDEM_COMMIT' : 'unknown'})
endif
hempdem_core = static_library('hempdem-core', core_sources, core_hot_sources, version_h, commit_c,
  include_directories : [core_inc, abi_inc],
  c_args : core_c_args + registry_c_args,
  dependencies : core_deps)
# for what is built on the core: the executable, the tests, the fuzz harness
core_dep = declare_dependency(link_with : hempdem_core,
  include_directories : [core_inc, abi_inc],
  compile_args : core_c_args,
  dependencies : core_deps)
