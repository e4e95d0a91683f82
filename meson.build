project('gelview', 'c',
  version : '0.1.0',
  license : 'MIT',
  meson_version : '>= 1.0.0',
  default_options : ['c_std=c11', 'warning_level=2', 'buildtype=release'])

cc = meson.get_compiler('c')
add_project_arguments('-D_POSIX_C_SOURCE=200809L', language : 'c')
# Under the sanitizers clang cannot vectorize the `omp simd` loops (the instrumented loads) and
# says so for each; the loops are correct either way, so that notice is not a warning here.
if cc.get_id() == 'clang' and get_option('b_sanitize') != 'none'
  add_project_arguments('-Wno-pass-failed', language : 'c')
endif

# Every dependency is looked up here, with a message naming the Debian package when missing.
# SuiteSparse 5.12 on Debian ships no pkg-config files, so its libraries are found directly.
m_dep = cc.find_library('m', required : true)

# Where Debian ships an archive, it is linked in (option static_libs): a headless column run
# lasts a few milliseconds, of which loading each shared object takes a share
# (docs/benchmarks.md, "The whole column process"). archive_or_shared[name] is the archive,
# else the shared library, else not found.
# linked_archives: the names linked so (tests/lean.sh checks their shared objects stay unloaded).
archive_or_shared = {}
linked_archives = []
foreach name : ['klu', 'amd', 'colamd', 'btf', 'suitesparseconfig', 'fftw3', 'fftw3_threads',
                'inih', 'jansson', 'ncursesw', 'tinfo', 'z']
  lib = dependency('', required : false)
  if not get_option('static_libs').disabled()
    lib = cc.find_library(name, static : true, required : get_option('static_libs'))
  endif
  if lib.found()
    linked_archives += name
  else
    lib = cc.find_library(name, required : false)
  endif
  archive_or_shared += {name : lib}
endforeach

suitesparse_libs = []
foreach name : ['klu', 'amd', 'colamd', 'btf', 'suitesparseconfig']
  lib = archive_or_shared[name]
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
  'freetype2' : 'libfreetype-dev',
  'fontconfig' : 'libfontconfig-dev',
  'jansson' : 'libjansson-dev',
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
# pkg-config's flags with the library archive_or_shared found (ncursesw's archive needs tinfo's)
linked_as = {'inih' : ['inih'], 'fftw3' : ['fftw3'], 'jansson' : ['jansson'],
             'ncursesw' : ['ncursesw', 'tinfo']}
foreach name, libs : linked_as
  if archive_or_shared[libs[0]].found()
    d = [found[name].partial_dependency(compile_args : true, includes : true)]
    foreach lib : libs
      d += archive_or_shared[lib].found() ? [archive_or_shared[lib]] : []
    endforeach
    found += {name : declare_dependency(dependencies : d)}
  endif
endforeach
inih_dep = found['inih']
fftw_dep = found['fftw3']
# OpenMP spreads the 2D solver's Fourier modes over the cores (gcc: libgomp; clang: libomp).
omp_dep = dependency('openmp', required : false)
if not omp_dep.found()
  error('OpenMP not found: apt-get install libomp-dev (for clang; gcc ships libgomp)')
endif

# Layers: core (physics, numerics) <- io (presets, CSV) <- main (command line).
inc_core = include_directories('src/core')
inc_io = include_directories('src/io')

core_lib = static_library('gelcore',
  'src/core/gel_error.c',
  'src/core/gel_stats.c',
  'src/core/gel_config.c',
  'src/core/species.c',
  'src/core/grid1d.c',
  'src/core/column.c',
  'src/core/material.c',
  'src/core/sparse.c',
  'src/core/ode.c',
  'src/core/ode_methods.c',
  'src/core/ode_esdirk.c',
  'src/core/ode_multistep.c',
  'src/core/ode_split.c',
  'src/core/driver.c',
  'src/core/ode_tableaus.c',
  'src/core/react_point.c',
  'src/core/explicit_limits.c',
  'src/core/linsys_klu.c',
  'src/core/gel1d.c',
  'src/core/gel1d_finite.c',
  'src/core/gmres.c',
  'src/core/thread_tuner.c',
  'src/core/gel2d.c',
  'src/core/gel2d_ops.c',
  'src/core/gel2d_flow.c',
  'src/core/gel2d_split.c',
  'src/core/gel2d_prec.c',
  'src/core/stokes.c',
  'src/core/gel_fields.c',
  'src/core/output_table.c',
  'src/core/derived.c',
  'src/core/model_choice.c',
  'src/core/geometry.c',
  'src/core/sim.c',
  include_directories : inc_core,
  dependencies : [m_dep, suitesparse_dep, fftw_dep, omp_dep])
core_dep = declare_dependency(link_with : core_lib, include_directories : inc_core,
  dependencies : [m_dep, suitesparse_dep, fftw_dep, omp_dep])
# What the renderer takes from the core besides its headers' types: gel_error's helpers, no
# solver (render_api.h: snapshots cross, the simulation does not).
core_data_lib = static_library('gelcoredata', 'src/core/gel_error.c',
  include_directories : inc_core, dependencies : [m_dep])
core_data_dep = declare_dependency(link_with : core_data_lib, include_directories : inc_core,
  dependencies : [m_dep])

# zlib (CRC-32 of checkpoints, compressed VTK files) comes with libpng-dev.
zlib_dep = dependency('zlib', required : false)
if not zlib_dep.found()
  error('dependency zlib not found: apt-get install zlib1g-dev')
endif
if archive_or_shared['z'].found()
  zlib_dep = declare_dependency(dependencies : [
    zlib_dep.partial_dependency(compile_args : true, includes : true), archive_or_shared['z']])
endif
# Where the installed files are (src/io/data_dirs.h): the configured directories, and the same
# relative to bindir so that a staged or relocated copy finds its own (fs.relative_to needs
# meson 1.3; Debian 12 has 1.0).
data_dir = get_option('prefix') / get_option('datadir') / 'gelview'
module_install_dir = get_option('prefix') / get_option('libdir') / 'gelview'
doc_dir = get_option('prefix') / get_option('datadir') / 'doc' / 'gelview'
bin_up = ''
foreach part : get_option('bindir').split('/')
  bin_up += '../'
endforeach
rel_data_dir = get_option('datadir').startswith('/') ? '' : bin_up + get_option('datadir') / 'gelview'
rel_module_dir = get_option('libdir').startswith('/') ? '' : bin_up + get_option('libdir') / 'gelview'
if get_option('bindir').startswith('/')
  rel_data_dir = ''
  rel_module_dir = ''
endif
dirs_args = ['-DGELVIEW_DATA_DIR="' + data_dir + '"', '-DGELVIEW_MODULE_DIR="' + module_install_dir + '"',
  '-DGELVIEW_REL_DATA_DIR="' + rel_data_dir + '"', '-DGELVIEW_REL_MODULE_DIR="' + rel_module_dir + '"']
# The build tree's marker (never installed): this is the uninstalled build, its data is here.
configure_file(input : 'src/gelview-uninstalled.in', output : 'gelview-uninstalled',
  configuration : {'SOURCE_ROOT' : meson.project_source_root()})
paths_lib = static_library('gelpaths', 'src/io/data_dirs.c', c_args : dirs_args)
paths_dep = declare_dependency(link_with : paths_lib, include_directories : inc_io)

# The commit for --version and the provenance record (gelview_commit.h.in).
commit_h = vcs_tag(input : 'src/gelview_commit.h.in', output : 'gelview_commit.h',
  command : ['git', '-C', meson.project_source_root(), 'describe', '--always', '--dirty',
             '--abbrev=12'],
  fallback : '')

io_lib = static_library('gelio', commit_h,
  'src/io/io_error.c',
  'src/io/preset.c',
  'src/io/preset_sets.c',
  'src/io/settings.c',
  'src/io/settings_render.c',
  'src/io/csv.c',
  'src/io/profiles.c',
  'src/io/vtk.c',
  'src/io/checkpoint.c',
  'src/io/run_hooks.c',
  'src/io/run_model.c',
  'src/io/suggest.c',
  'src/io/out_paths.c',
  'src/io/out_lock.c',
  'src/io/summary.c',
  'src/io/sweep_plan.c',
  'src/io/sweep_point.c',
  'src/io/sweep_rows.c',
  'src/io/progress.c',
  'src/io/provenance.c',
  'src/io/out_schedule.c',
  'src/io/out_sink.c',
  'src/io/out_run.c',
  include_directories : [inc_io],
  dependencies : [core_dep, inih_dep, zlib_dep, found['jansson']])
io_dep = declare_dependency(link_with : io_lib, include_directories : inc_io,
  dependencies : [core_dep, inih_dep, zlib_dep, found['jansson']])

# The control panel (src/tui): ncursesw and a solver thread, over core and io.
threads_dep = dependency('threads')
inc_tui = include_directories('src/tui')
tui_lib = static_library('geltui',
  'src/tui/run.c',
  'src/tui/worker.c',
  'src/tui/keys.c',
  'src/tui/draw.c',
  'src/tui/draw_film.c',
  'src/tui/film_view.c',
  'src/tui/record.c',
  'src/tui/plot.c',
  'src/tui/params.c',
  'src/tui/samples.c',
  'src/tui/theme.c',
  'src/tui/tui_text.c',
  'src/tui/files.c',
  include_directories : [inc_tui],
  dependencies : [io_dep, found['ncursesw'], threads_dep])
tui_dep = declare_dependency(link_with : tui_lib, include_directories : inc_tui,
  dependencies : [io_dep, found['ncursesw'], threads_dep])

# Off-screen rendering (src/render): OSMesa or EGL, FreeType, fontconfig, libpng and a writer
# thread, over core only. Shaders are files in shaders/, found at run time
# ($GELVIEW_SHADERS, then data_dirs.h).
install_data(files('shaders/solid.vert', 'shaders/solid.frag', 'shaders/field.vert',
  'shaders/field.frag', 'shaders/text.vert', 'shaders/text.frag', 'shaders/grid.vert',
  'shaders/grid.frag'),
  install_dir : data_dir / 'shaders')
install_data(files('presets/strong_acid', 'presets/strong_acid_1d', 'presets/weak_acid',
  'presets/weak_acid_1d', 'presets/strong_acid_finite_1d', 'presets/strong_burst_finite_1d'),
  install_dir : data_dir / 'presets')
install_data(files('README.md', 'LICENSE', 'CITATION.cff'), install_dir : doc_dir)
install_subdir('docs', install_dir : doc_dir)
install_data(files('paraview/movie_s1.py'), install_dir : data_dir / 'paraview')
# Two OpenGL backends (src/render/fb.h): OSMesa, gone from Mesa 25.1 on, and EGL on Mesa's
# surfaceless platform; either is enough, both are built where both are found.
osmesa_dep = dependency('osmesa', required : false)
egl_dep = dependency('egl', required : false)
if not osmesa_dep.found() and not egl_dep.found()
  error('neither OSMesa nor EGL found: apt-get install libegl-dev (or libosmesa6-dev)')
endif
if not cc.has_header('GL/glcorearb.h')
  error('GL/glcorearb.h not found: apt-get install libgl-dev')
endif
fb_sources = ['src/render/fb_common.c']
fb_args = []
if osmesa_dep.found()
  fb_sources += 'src/render/fb_osmesa.c'
  fb_args += '-DGV_HAVE_OSMESA'
endif
if egl_dep.found()
  fb_sources += 'src/render/fb_egl.c'
  fb_args += '-DGV_HAVE_EGL'
endif
# EGL's headers only: fb_egl.c opens libEGL when it is used.
render_deps = [core_data_dep, paths_dep, osmesa_dep, egl_dep.partial_dependency(compile_args : true),
               found['freetype2'], found['fontconfig'], found['libpng'], dependency('threads'),
               cc.find_library('dl', required : false)]
inc_render = include_directories('src/render')
render_lib = static_library('gelrender',
  fb_sources,
  'src/render/findfile.c',
  'src/render/colormap.c',
  'src/render/geom.c',
  'src/render/streamline.c',
  'src/render/font.c',
  'src/render/draw.c',
  'src/render/canvas.c',
  'src/render/film.c',
  'src/render/column_view.c',
  'src/render/renderer.c',
  'src/render/png_out.c',
  'src/render/sink.c',
  'src/render/render_job.c',
  include_directories : [inc_render],
  c_args : fb_args,
  dependencies : render_deps)
render_dep = declare_dependency(link_with : render_lib, include_directories : inc_render,
  dependencies : render_deps)

# The renderer is a module that gelview loads only when a run renders (render_api.h): OSMesa
# brings LLVM, whose start-up would cost every CSV-only run ~50 ms.
# It exports only its entry point (module.map): the core and renderer linked into it stay
# private, so they cannot bind to, or be bound by, the executable's copies.
version_arg = '-DGELVIEW_VERSION="' + meson.project_version() + '"'
module_map = files('src/render/module.map')
module_link_args = ['-Wl,--version-script=' + meson.project_source_root() / 'src/render/module.map']
module_c = files('src/render/module.c')
render_module = shared_module('gelview-render', module_c,
  dependencies : [render_dep],
  c_args : [version_arg],
  link_args : module_link_args, link_depends : module_map,
  name_prefix : 'lib', name_suffix : 'so',
  install : true, install_dir : module_install_dir)

# Sweeps run 2D solvers on several threads at once: FFTW's planner is made thread-safe
# (fftw_make_planner_thread_safe, in libfftw3_threads).
fftw_threads_dep = archive_or_shared['fftw3_threads']
if not fftw_threads_dep.found()
  error('libfftw3_threads not found: apt-get install libfftw3-dev')
endif
# Fits (MINPACK's Levenberg-Marquardt) and optimization (NLopt) over core and io (src/fit).
cminpack_dep = dependency('cminpack', required : false)
if not cminpack_dep.found()
  error('dependency cminpack not found: apt-get install libcminpack-dev')
endif
nlopt_dep = dependency('nlopt', required : false)
if not nlopt_dep.found()
  error('dependency nlopt not found: apt-get install libnlopt-dev')
endif
inc_fit = include_directories('src/fit')
fit_lib = static_library('gelfit',
  'src/fit/fit_spec.c', 'src/fit/fit_data.c', 'src/fit/fit_eval.c', 'src/fit/fit_lm.c',
  'src/fit/fit_opt.c', 'src/fit/run_pool.c', 'src/shipped_presets.c',
  include_directories : [inc_fit, include_directories('src')],
  dependencies : [io_dep, paths_dep, cminpack_dep, nlopt_dep, threads_dep, fftw_threads_dep])
fit_dep = declare_dependency(link_with : fit_lib, include_directories : inc_fit,
  dependencies : [io_dep, paths_dep, cminpack_dep, nlopt_dep, threads_dep, fftw_threads_dep])

# The manual page's date: the build's, or SOURCE_DATE_EPOCH's for a reproducible build.
build_date = run_command('sh', '-c', 'date -u -d "@${SOURCE_DATE_EPOCH:-$(date +%s)}" +%Y-%m-%d',
  check : true).stdout().strip()
gelview = executable('gelview', 'src/main.c', commit_h, 'src/cli_help.c',
  'src/render_load.c', 'src/render_sink.c',
  'src/sweep/sweep_cli.c', 'src/sweep/sweep_local.c', 'src/sweep/sweep_jobs.c',
  'src/sweep/sweep_meta.c',
  'src/fit/fit_cli.c', 'src/fit/fit_out.c',
  dependencies : [io_dep, tui_dep, paths_dep, fftw_threads_dep, threads_dep, fit_dep,
                  cc.find_library('dl', required : false)],
  include_directories : [inc_render, include_directories('src/sweep')],
  c_args : [version_arg] + dirs_args + ['-DGELVIEW_DOC_DIR="' + doc_dir + '"',
                                        '-DGELVIEW_BUILD_DATE="' + build_date + '"'],
  install : true)

# The manual page, from the same tables as --help (cli_help.h).
custom_target('gelview.1', output : 'gelview.1', command : [gelview, '--man'], capture : true,
  install : true, install_dir : get_option('mandir') / 'man1')

subdir('python')
subdir('tests')
subdir('src/bench')
