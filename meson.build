project('gelview', 'c',
  version : '0.1.0',
  license : 'MIT',
  meson_version : '>= 1.0.0',
  default_options : ['c_std=c11', 'warning_level=2', 'buildtype=release'])

cc = meson.get_compiler('c')
add_project_arguments('-D_POSIX_C_SOURCE=200809L', language : 'c')

# Every dependency is looked up here, with a message naming the Debian package when missing.
# SuiteSparse 5.12 on Debian ships no pkg-config files, so its libraries are found directly.
m_dep = cc.find_library('m', required : true)

suitesparse_libs = []
foreach name : ['klu', 'amd', 'colamd', 'btf', 'suitesparseconfig']
  lib = cc.find_library(name, required : false)
  if not lib.found()
    error('SuiteSparse library lib' + name + ' not found: apt-get install libsuitesparse-dev')
  endif
  suitesparse_libs += lib
endforeach
if not cc.has_header('suitesparse/klu.h')
  error('SuiteSparse header suitesparse/klu.h not found: apt-get install libsuitesparse-dev')
endif
suitesparse_dep = declare_dependency(dependencies : suitesparse_libs)

deps_by_package = {
  'inih' : 'libinih-dev',
  'fftw3' : 'libfftw3-dev',
  'libpng' : 'libpng-dev',
  'osmesa' : 'libosmesa6-dev',
  'freetype2' : 'libfreetype-dev',
  'ncursesw' : 'libncurses-dev',
}
found = {}
foreach name, package : deps_by_package
  d = dependency(name, required : false)
  if not d.found()
    error('dependency ' + name + ' not found: apt-get install ' + package)
  endif
  found += {name : d}
endforeach
inih_dep = found['inih']

# Layers: core (physics, numerics) <- io (presets, CSV) <- main (command line).
inc_core = include_directories('src/core')
inc_io = include_directories('src/io')

core_lib = static_library('gelcore',
  'src/core/gel_error.c',
  'src/core/gel_config.c',
  'src/core/grid1d.c',
  'src/core/column.c',
  'src/core/sparse.c',
  'src/core/esdirk.c',
  'src/core/linsys_klu.c',
  'src/core/gel1d.c',
  'src/core/fields2d.c',
  'src/core/sim.c',
  include_directories : inc_core,
  dependencies : [m_dep, suitesparse_dep])
core_dep = declare_dependency(link_with : core_lib, include_directories : inc_core,
  dependencies : [m_dep, suitesparse_dep])

io_lib = static_library('gelio',
  'src/io/preset.c',
  'src/io/csv.c',
  include_directories : [inc_io],
  dependencies : [core_dep, inih_dep])
io_dep = declare_dependency(link_with : io_lib, include_directories : inc_io,
  dependencies : [core_dep, inih_dep])

gelview = executable('gelview', 'src/main.c',
  dependencies : [io_dep],
  c_args : ['-DGELVIEW_VERSION="' + meson.project_version() + '"'],
  install : true)

subdir('tests')
