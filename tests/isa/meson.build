# The baseline instruction-set path, for tests/test_isa.py: hempdem-baseline is hempdem
# with the files of HDEM_HOT loops (core_hot_sources) compiled again with -DHDEM_NO_CLONES
# (every other object is the tree's own, unchanged), and this folder holds baseline copies
# of the contact models (each a plugin with HDEM_HOT, compiled with its contact_model_args),
# which --plugin-path puts before the tree's. Nothing here is installed.
#
# Only where HDEM_HOT is active: the header's own condition, evaluated with the flags of
# this build (GCC on x86-64 ELF, not -march=native on an AVX-512 CPU, not ASan).
isa_check_args = ['-I' + meson.project_build_root() / 'core' / 'include' / 'hempdem']
if get_option('native')
  isa_check_args += '-march=native'
endif
if get_option('b_sanitize') != 'none'
  isa_check_args += '-fsanitize=' + get_option('b_sanitize')
endif
isa_check = '''
#include "hempdem-plugin.h"
#define ISA_TEXT_(x) #x
#define ISA_TEXT(x) ISA_TEXT_(x)
int main(void) { return (int)sizeof ISA_TEXT(HDEM_HOT); }
'''
# the header compiles, so that a NO below means no clones, not a broken check
if not cc.compiles(isa_check, include_directories : abi_inc, args : isa_check_args,
                   name : 'hempdem-plugin.h')
  error('tests/isa: hempdem-plugin.h does not compile for the HDEM_HOT check (meson-log.txt)')
endif
isa_clones = cc.compiles(isa_check + '_Static_assert(sizeof ISA_TEXT(HDEM_HOT) > 1, "none");',
  include_directories : abi_inc, args : isa_check_args, name : 'HDEM_HOT makes clones')

isa_skip = ''
isa_depends = []
if isa_clones
  baseline_args = ['-DHDEM_NO_CLONES']
  # a static library as the core is (the same flags, -fPIC included; tests/test_isa.py
  # compares the compile commands)
  isa_core = static_library('hempdem-core-baseline', core_hot_sources, commit_c, version_h,
    objects : hempdem_core.extract_objects(core_sources),
    include_directories : [core_inc, abi_inc],
    c_args : core_c_args + registry_c_args + baseline_args,
    dependencies : core_deps, install : false)
  isa_hempdem = executable('hempdem-baseline', objects : hempdem_exe.extract_all_objects(
      recursive : false), link_with : isa_core, dependencies : core_deps + [cairo],
    install : false)
  isa_plugins = []
  foreach name : contact_model_names
    src = files('..' / '..' / 'contact_models' / name / name + '.c')
    isa_plugins += shared_module(name, src, kwargs : plugin_kwargs + {'install' : false},
      c_args : contact_model_args.get(name, []) + baseline_args, dependencies : m)
  endforeach
  isa_level = executable('isa-level', 'isa-level.c', install : false)
  isa_depends = [isa_hempdem, isa_level] + isa_plugins
else
  isa_skip = 'HDEM_HOT makes no clones in this build (not GCC on x86-64 ELF, -march=native ' + \
             'with AVX-512, ASan or -DHDEM_NO_CLONES): there is one instruction-set path only'
endif
