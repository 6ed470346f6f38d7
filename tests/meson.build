subdir('fixtures')
subdir('plugins')
subdir('isa') # hempdem-baseline and the baseline contact models, for test_isa.py

# Every test runs its simulations on one thread unless it asks for more
# (test-threads, the checkpoint and domain tests): meson runs as many tests at
# once as there are cores, and OpenMP threads that spin at their barriers
# while another process holds the core made the suite 10x slower (a 17 s
# test took over 300 s). Passive waiting keeps the tests that do use two
# threads from starving their neighbours.
test_env = {'HEMPDEM_THREADS' : '1', 'OMP_WAIT_POLICY' : 'passive'}
test_timeout_multiplier = 1
# A sanitizer build (build-asan, .ci/run): every test fails on the first
# ASan/UBSan report, leaks included (suppressions: tools/sanitizers/), and the
# heaviest physics tests run fewer steps (HEMPDEM_TEST_LIGHT, testutil.h).
if get_option('b_sanitize') != 'none'
  sanitizer_dir = meson.project_source_root() / 'tools' / 'sanitizers'
  test_timeout_multiplier = 2
  test_env += {'ASAN_OPTIONS' : 'detect_leaks=1:halt_on_error=1:detect_stack_use_after_return=0',
               'UBSAN_OPTIONS' : 'print_stacktrace=1:halt_on_error=1',
               'LSAN_OPTIONS' : 'suppressions=' + sanitizer_dir / 'lsan.supp' + ':print_suppressions=0',
               'HEMPDEM_TEST_LIGHT' : '1'}
endif
add_test_setup('hempdem', is_default : true, timeout_multiplier : test_timeout_multiplier,
  env : test_env)

unit_tests = {
  'units' : 'test-units.c',
  'config' : 'test-config.c',
  'params' : 'test-params.c',
  'results' : 'test-results.c',
  'json' : 'test-json.c',
  'geometry' : 'test-geometry.c',
  'templates' : 'test-templates.c',
}
foreach name, src : unit_tests
  test(name, executable('test-' + name, src, dependencies : core_dep),
    env : ['G_TEST_SRCDIR=' + meson.current_source_dir(),
           'G_TEST_BUILDDIR=' + meson.current_build_dir()],
    protocol : 'tap', timeout : 120, suite : 'unit')
endforeach

test('loader', executable('test-loader', 'test-loader.c', dependencies : core_dep,
    c_args : registry_c_args),
  env : ['HEMPDEM_FIXTURE_DIR=' + fixture_dir],
  depends : fixture_modules,
  protocol : 'tap', suite : 'unit')

engine_tests = {
  'neighbor' : 'test-neighbor.c',
  'linear' : 'test-linear.c',
  'hertz' : 'test-hertz.c',
  'bonds' : 'test-bonds.c',
  'particles' : 'test-particles.c',
  'sizes' : 'test-sizes.c',
  'threads' : 'test-threads.c',
  'lab' : 'test-lab.c',
  'shear' : 'test-shear.c',
  'outflow' : 'test-outflow.c',
  'factory' : 'test-factory.c',
  'walls' : 'test-walls.c',
  'hammermill' : 'test-hammermill.c',
  'separator' : 'test-separator.c',
}
foreach name, src : engine_tests
  test(name, executable('test-' + name, src, dependencies : core_dep),
    depends : tree_plugins, protocol : 'tap', timeout : 300, suite : 'physics')
endforeach

python3 = find_program('/usr/bin/python3', 'python3')
# the layers (docs/architecture.md): plugins include only the ABI header, a core folder
# includes only from itself and the folders below it, and no calls go in a cycle between
# core files (read from the objects of the core library and the executable with nm)
test('layers', python3, args : [files('test_layers.py'), meson.project_source_root(),
                                meson.project_build_root()],
  depends : [hempdem_core, hempdem_exe], suite : 'unit')
test('cli', python3, args : [files('test_cli.py'), hempdem_exe, test_plugin_dir],
  depends : [hempdem_exe] + test_plugins + tree_plugins, timeout : 600, suite : 'cli')
test('plot', python3, args : [files('test_plot.py'), hempdem_exe],
  depends : [hempdem_exe] + tree_plugins, timeout : 120, suite : 'cli')
test('vtk', python3, args : [files('test_vtk.py'), hempdem_exe, test_plugin_dir],
  depends : [hempdem_exe] + test_plugins + tree_plugins, timeout : 120, suite : 'cli')
test('fuzz-regressions', python3, args : [files('test_fuzz_regressions.py'), hempdem_exe],
  depends : [hempdem_exe] + tree_plugins, timeout : 120, suite : 'cli')
# valgrind memcheck of a short run (not under the sanitizers: they do not mix)
valgrind = find_program('valgrind', required : false)
if valgrind.found() and get_option('b_sanitize') == 'none'
  test('valgrind', python3, args : [files('test_valgrind.py'), valgrind.full_path(), hempdem_exe,
                                    meson.project_source_root()],
    depends : [hempdem_exe] + tree_plugins, timeout : 300, suite : 'cli')
endif
test('safety', python3, args : [files('test_safety.py'), hempdem_exe],
  depends : [hempdem_exe] + tree_plugins, timeout : 120, suite : 'cli')
test('crash', python3, args : [files('test_crash.py'), hempdem_exe, crash_plugin_dir],
  depends : [hempdem_exe, crash_plugin] + tree_plugins, timeout : 120, suite : 'cli')
test('checkpoint', python3, args : [files('test_checkpoint.py'), hempdem_exe, test_plugin_dir],
  depends : [hempdem_exe] + test_plugins + tree_plugins, timeout : 300, suite : 'cli')
test('import', python3, args : [files('test_import.py'), hempdem_exe, test_plugin_dir],
  depends : [hempdem_exe] + tree_plugins, timeout : 300, suite : 'cli')

# docs/config-reference.md is what `hempdem describe --all --markdown` prints
# (regenerate: ninja -C BUILD config-reference), and each of its core sections
# lists exactly the keys the parser accepts
plugin_class_names = ','.join(contact_model_names + machine_names)
reference_md = files('../docs/config-reference.md')
test('config-reference', python3,
  args : [files('../tools/config-reference.py'), '--check', '--expect', plugin_class_names,
          hempdem_exe, reference_md],
  depends : [hempdem_exe] + tree_plugins, suite : 'docs')
test('reference-keys', python3, args : [files('test_reference.py'), hempdem_exe, reference_md],
  depends : [hempdem_exe] + tree_plugins, timeout : 300, suite : 'docs')

# the plugin SDK: stage `meson install`, build plugins/template against it, run its plugins
meson_prog = find_program('meson')
test('plugin-sdk', python3,
  args : [files('test_plugin_sdk.py'), meson.project_build_root(), meson.project_source_root(),
          meson_prog.full_path()],
  depends : [hempdem_exe] + tree_plugins, timeout : 300, suite : 'cli')

if get_option('fuzz')
  subdir('fuzz')
endif

# sweeps over 2 MPI ranks equal the serial sweep (skipped without MPI in the build)
test('mpi', python3, args : [files('test_mpi.py'), hempdem_exe, test_plugin_dir],
  depends : [hempdem_exe] + test_plugins + tree_plugins, timeout : 300, suite : 'cli')

# one experiment decomposed over 1, 2 and 4 MPI ranks (skipped without MPI in the build)
# (4 ranks on 2 cores: 41 s alone, 150 s beside another test on a loaded machine)
test('domain', python3, args : [files('test_domain.py'), hempdem_exe],
  depends : [hempdem_exe] + tree_plugins, timeout : 600, suite : 'cli')

# the baseline and the dispatched instruction-set paths of the HDEM_HOT loops give the same
# bits (docs/performance.md); skipped where HDEM_HOT makes no clones (tests/isa/meson.build)
if isa_skip == ''
  test('isa', python3, args : [files('test_isa.py'), hempdem_exe, isa_hempdem,
                               meson.current_build_dir() / 'isa', isa_level],
    depends : [hempdem_exe] + tree_plugins + isa_depends, timeout : 300, suite : 'cli')
else
  test('isa', python3, args : [files('test_isa.py'), '--skip', isa_skip], suite : 'cli')
endif

# the Python package python/hempdem against the built hempdem
test('python', python3, args : [files('test_python.py'), hempdem_exe, meson.project_source_root()],
  depends : [hempdem_exe] + tree_plugins, timeout : 120, suite : 'cli')
