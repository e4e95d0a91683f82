# The renderer (suite 'render'): headless on small frames, against synthetic 2D fields and
# the real 1D solver; the streamline integration alone; the --frames/--movie command line.
synth = files('synth.c')
# The test programs are not gelview: they find the shaders through $GELVIEW_SHADERS.
render_env = [render_lsan,
              'GELVIEW_SHADERS=' + meson.project_source_root() / 'shaders',
              'LIBGL_ALWAYS_SOFTWARE=1']

test_streamline = executable('test_streamline', 'test_streamline.c',
  dependencies : [render_dep])
test('streamline', test_streamline, suite : 'render')

test_render = executable('test_render', 'test_render.c', synth,
  c_args : fb_args, dependencies : [render_dep, core_dep])
test('render', test_render, suite : 'render', timeout : 240, env : render_env)

# The module's exports and stamp (module.sh); its mismatched twin is a test-only build.
mismatch_module = shared_module('gelview-render-mismatch', module_c,
  dependencies : [render_dep],
  c_args : [version_arg, '-DGV_STAMP_TEST_MISMATCH'],
  link_args : module_link_args, link_depends : module_map,
  name_prefix : 'lib', name_suffix : 'so')
test('module', bash, args : [files('module.sh'), gelview, render_module, mismatch_module,
  presets_dir, find_program('nm').full_path()],
  suite : 'render', timeout : 60, env : render_env)

test('render_cli', bash, args : [files('render_cli.sh'), gelview, presets_dir],
  suite : 'render', timeout : 60, env : render_env)

bench_render = executable('bench_render', 'bench_render.c', synth, bench_util,
  include_directories : inc_tests,
  dependencies : [render_dep, core_dep])
benchmark('render_1280x512', bench_render, timeout : 120, env : render_env)
