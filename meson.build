project('hempdem', 'c',
  version : '0.1.0',
  license : 'MIT',
  meson_version : '>= 1.0.0',
  default_options : ['c_std=c11', 'warning_level=2', 'buildtype=release', 'b_ndebug=if-release'])

# ---------------------------------------------------------------------------
# Plugin ABI version. Bump rules:
#   - append a field to a struct shared with plugins (HdemHost, a class struct,
#     HdemContactBatch, ...) or add an enum value  -> minor + 1
#   - change the type, meaning or position of any field, remove one, or change
#     a function's signature                       -> major + 1, minor = 0
# The host loads a plugin when plugin major == host major and plugin minor <=
# host minor. The major is part of the entry symbol (hempdem_plugin_entry_v1).
# ---------------------------------------------------------------------------
abi_major = 1
abi_minor = 6 # 1.2: HdemMachineClass save/restore/flags, host checkpoint_put/count/get
              # 1.3: HDEM_MACHINE_DECOMPOSABLE, host sum (one experiment over MPI ranks)
              # 1.4: HdemGenerate growth_friction (specimen genesis), host quantity_get,
              #      material_set, bond_type_get
              # 1.5: host quantity_add_value, material_pair_value (HdemCombine)
              # 1.6: HdemContactModelClass instance_needs (history and moments per instance),
              #      HdemMachineClass state_size, HDEM_PRIM_CONE, HdemGenerate size
              #      (HdemSizeDistribution), host size_from_node, import_state (HdemImport)

cc = meson.get_compiler('c')
if get_option('native')
  add_project_arguments('-march=native', language : 'c')
endif
if get_option('fuzz')
  if cc.get_id() != 'clang'
    error('-Dfuzz=true needs clang (CC=clang meson setup build-fuzz -Dfuzz=true)')
  endif
  # coverage for libFuzzer in the core and in every plugin
  add_project_arguments('-fsanitize=fuzzer-no-link', language : 'c')
endif
# for every target, plugins included; no feature macros here: plugins are strict ISO C
# with the ABI header (core_c_args adds what the core needs)
# -fno-math-errno and -fno-trapping-math change no value (no FMA contraction in ISO C,
# no reassociation): sqrt needs no errno call, and a select over a division
# (x > 0 ? 1 / x : 0) can run in every vector lane (the pair geometry in forces.c,
# docs/performance.md)
add_project_arguments('-fno-math-errno', '-fno-trapping-math', '-Wno-missing-field-initializers',
  language : 'c')
# the core's own (POSIX and GNU extensions), also for the tests and tools built on it
core_c_args = ['-D_GNU_SOURCE']

glib = dependency('glib-2.0', version : '>= 2.66')
yaml = dependency('yaml-0.1')
hdf5 = dependency('hdf5', language : 'c')
cairo = dependency('cairo') # hempdem plot / render
dl = cc.find_library('dl', required : false)
m = cc.find_library('m', required : false)
openmp = dependency('openmp', required : get_option('openmp'))
mpi = dependency('mpi', language : 'c', required : get_option('mpi'))

plugin_dir = get_option('prefix') / get_option('libdir') / 'hempdem' / 'plugins'
if not plugin_dir.startswith('/')
  plugin_dir = '/' + plugin_dir
endif

version_conf = configuration_data()
version_conf.set('VERSION', meson.project_version())
version_conf.set('ABI_MAJOR', abi_major)
version_conf.set('ABI_MINOR', abi_minor)
subdir('core/include/hempdem') # version_h, abi_inc

# every plugin: a shared_module named after its folder, no "lib" prefix, that sees the
# ABI include directory and nothing else of the tree (tests/test_layers.py)
plugin_kwargs = {
  'name_prefix' : '',
  'include_directories' : abi_inc,
  'gnu_symbol_visibility' : 'hidden',
  'install' : true,
  'install_dir' : plugin_dir,
}
# the plugins of this tree; a build tree finds them without installing
contact_model_names = ['linear', 'parallel_bond', 'hertz_mindlin']
machine_names = ['scene', 'shear_box', 'tensile_tester', 'compression_platen', 'hammermill',
                 'vibratory_separator']
build_plugin_dirs = []
foreach name : contact_model_names
  build_plugin_dirs += meson.project_build_root() / 'contact_models' / name
endforeach
foreach name : machine_names
  build_plugin_dirs += meson.project_build_root() / 'machines' / name
endforeach

subdir('core')
hempdem_exe = executable('hempdem', cli_sources,
  dependencies : [core_dep, cairo], implicit_include_directories : false, install : true)
tree_plugins = [] # every plugin of this tree, for the tests that load them
subdir('contact_models')
subdir('machines')
subdir('tests')
subdir('bench')
subdir('docs') # hempdem.1, the config-reference target

pkg = import('pkgconfig')
pkg.generate(name : 'hempdem-plugin',
  description : 'hempdem plugin ABI (header only)',
  subdirs : 'hempdem',
  # plugindir: where the installed hempdem looks last (plugins/template installs there);
  # hempdem: the installed executable, for a plugin project's tests
  variables : ['plugindir=${libdir}/hempdem/plugins', 'abi_major=@0@'.format(abi_major),
               'abi_minor=@0@'.format(abi_minor), 'bindir=${prefix}/' + get_option('bindir'),
               'hempdem=${bindir}/hempdem'])

# the Python package (python/hempdem: read runs, start them), pure Python
# (the system's Python first: Debian's dist-packages is on its path)
py = import('python').find_installation('/usr/bin/python3', required : false)
if not py.found()
  py = import('python').find_installation('python3', required : false)
endif
if py.found()
  install_subdir('python/hempdem', install_dir : py.get_install_dir(pure : true))
endif
