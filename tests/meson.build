# Tests: one executable (or script) per concern. Suites: 'io' (presets, CSV), 'cli' (the
# gelview command), 'source' (the source tree), 'fuzz' (clang builds only), 'faults' (fault
# injection, faults/), and the physics suites below.
presets_dir = meson.project_source_root() / 'presets'
bash = find_program('bash')
# The benchmarks' clock and median (bench_util.h).
bench_util = files('bench_util.c')
# The io tests' check and tally (unit_check.h).
unit_check = files('unit_check.c')
inc_tests = include_directories('.')

# ---- io and command line --------------------------------------------------------------

test_preset = executable('test_preset', 'test_preset.c',
  dependencies : [io_dep],
  c_args : ['-DPRESET_DIR="' + presets_dir + '"'])
test('preset', test_preset, suite : 'io')

# The output table against the CSV it drives and README.md's column table.
test_outputs = executable('test_outputs', 'test_outputs.c', dependencies : [io_dep])
test('outputs', test_outputs, args : [meson.project_source_root() / 'docs' / 'user_guide.md'],
  suite : 'io')

# The model a run resolves to for what it shows (model_choice.h).
test_model_choice = executable('test_model_choice', 'test_model_choice.c',
  dependencies : [core_dep])
test('model_choice', test_model_choice, suite : 'io')

# The progress report on stderr (progress.h), with a made-up clock.
test_progress = executable('test_progress', 'test_progress.c', unit_check, dependencies : [io_dep])
test('progress', test_progress, suite : 'io')

# The output schedule (out_schedule.h): row times, stops, ties, no drift.
test_schedule = executable('test_schedule', 'test_schedule.c', unit_check, dependencies : [io_dep])
test('schedule', test_schedule, suite : 'io')

# A toy output registered from the test and run through the one run loop (out_run.h).
test_sinks = executable('test_sinks', 'test_sinks.c', unit_check, dependencies : [io_dep])
test('sinks', test_sinks, suite : 'io')

# The fit's Jacobian through replayed steps against differences at a tight tolerance.
test_fit = executable('test_fit', 'test_fit.c', dependencies : [fit_dep],
  c_args : ['-DPRESET_DIR="' + presets_dir + '"'])
test('fit_jacobian', test_fit, suite : 'io', timeout : 120)
# gelview fit and optimize: the shipped recovery, outputs, flags, bad input.
test('fit', bash, args : [files('fit.sh'), gelview, presets_dir], suite : 'cli', timeout : 180)

test('cli', bash, args : [files('cli.sh'), gelview, presets_dir], suite : 'cli', timeout : 120)
# A short run's process: its CSV in few writes, no self-restart for the column, the libraries
# linked as archives not loaded as shared objects (issue 25.3).
test('lean', bash, args : [files('lean.sh'), gelview, presets_dir, ' '.join(linked_archives)],
  suite : 'cli', timeout : 60)
test('sweep', bash, args : [files('sweep.sh'), gelview, presets_dir], suite : 'cli',
  timeout : 120)
# The same through a Slurm array job on a one-node cluster the test starts (root only, else
# skipped); also in 'faults': arrays beyond MaxArraySize and '%' in paths (issue 23.16).
test('sweep_slurm', bash, args : [files('sweep_slurm.sh'), gelview, presets_dir],
  suite : ['cli', 'faults'], timeout : 180)
test('summary', bash, args : [files('summary.sh'), gelview, presets_dir], suite : 'cli',
  timeout : 120)

# LeakSanitizer for the tests that render: Mesa's leaks suppressed (render/lsan.supp), and
# no scan of thread-local storage, whose dynamic blocks (LLVM's, in llvmpipe) LLVM 14's
# tracer misreads on glibc 2.36 and crashes on at exit, at some lengths of the command line;
# the suppressions used are not listed, which would add lines to the messages tests read.
render_lsan = 'LSAN_OPTIONS=suppressions=' + meson.current_source_dir() / 'render' / 'lsan.supp' + \
  ':use_tls=0:print_suppressions=0'

# meson install into a temporary DESTDIR; the staged copy renders from elsewhere (install.sh).
test('install', bash, args : [files('install.sh'), meson.project_build_root(), get_option('prefix')], suite : 'cli',
  timeout : 120, depends : [gelview, render_module],
  env : [render_lsan])

# Explicit methods beyond their stability limits stop with a reason, rows kept.
test('stability', bash, args : [files('stability.sh'), gelview, presets_dir], suite : 'cli',
  timeout : 120)

test('header_names', bash, args : [files('header_names.sh'), meson.project_source_root() / 'src'],
  suite : 'source')

# --vtk (structure checked by vtk_check.py) and --checkpoint/--resume (byte-equal CSVs).
python3 = find_program('python3', required : false)
# The VTK test reads the files with VTK's own readers: a python3 that has them (python3-paraview or python3-vtk9
# installs them for Debian's /usr/bin/python3, which may not be the first python3 on PATH).
python3_vtk = ''
foreach candidate : (python3.found() ? [python3.full_path()] : []) + ['/usr/bin/python3']
  if python3_vtk == '' and run_command(candidate, '-c', 'import vtkmodules.vtkIOXML',
                                       check : false).returncode() == 0
    python3_vtk = candidate
  endif
endforeach
if python3_vtk != ''
  test('vtk', bash, args : [files('vtk.sh'), gelview, presets_dir, python3_vtk], suite : 'io',
    timeout : 60)
  # paraview/movie_s1.py: its data path, and Movie S1's frame from pvbatch where installed.
  test('paraview', bash, args : [files('paraview.sh'), gelview, presets_dir, python3_vtk,
    meson.project_source_root() / 'paraview' / 'movie_s1.py'], suite : 'io', timeout : 120)
else
  warning('no python3 with VTK (apt-get install python3-paraview): the vtk test is left out')
endif
if python3.found()
  test('checkpoint', bash, args : [files('checkpoint.sh'), gelview, presets_dir, python3.full_path()],
    suite : 'io', timeout : 60)
else
  warning('python3 not found (apt-get install python3): the vtk and checkpoint tests are left out')
endif

# The Python module (python/gelview, docs/python.md) on short runs of strong_acid_1d, with the
# python3 it is installed for; skipped (77) without pandas (apt-get install python3-pandas).
if python_for_module.found()
  test('python', python_for_module, args : [files('python_check.py'), gelview, presets_dir],
    env : ['PYTHONPATH=' + meson.project_source_root() / 'python'], suite : 'python',
    timeout : 60)
endif

# ---- the control panel, driven through tmux (suite 'tui') ----------------------------
# One test per preset and case (tui.sh says what each checks; every case ends by quitting
# with q and checking the shell); each has its own tmux socket, so they run in parallel.
# The 2D film takes seconds per tau, so its cases need no complete run (the 1D nudge cases
# check that a live change takes effect).
tmux = find_program('tmux', required : false)
if tmux.found()
  tui_cases = {
    'strong_acid_1d' : ['advance', 'pause', 'nudge', 'invalid', 'restart', 'write', 'resize',
                        'ctrl_c', 'p', 'failed', 'fail_start', 'sigterm', 'mouse_params',
                        'method', 'minimum', 'mechanics'],
    'weak_acid_1d' : ['advance', 'pause', 'nudge'],
    'strong_acid' : ['advance', 'pause', 'live', 'restart', 'p', 'mouse_params', 'minimum'],
  }
  # The film, the profiles and the comparison of runs read the screen with python3
  # (tui_screen.py decodes the braille of the h(x) plot).
  if python3.found()
    tui_cases += {
      'strong_acid_1d' : tui_cases['strong_acid_1d'] + ['profiles', 'compare', 'csv'],
      'weak_acid_1d' : tui_cases['weak_acid_1d'] + ['event'],
      'strong_acid' : tui_cases['strong_acid'] + ['film_bump', 'film_fronts', 'cursor', 'mouse',
                                                  'fit80', 'small', 'colours', 'compare'],
    }
  endif
  tui_python = python3.found() ? python3.full_path() : 'python3'
  foreach preset_name, cases : tui_cases
    foreach c : cases
      test('tui_' + preset_name + '_' + c, bash,
        args : [files('tui.sh'), gelview, presets_dir, preset_name, c, tui_python],
        # the panel's cases of issue 23 are in the faults suite too
        suite : c in ['method', 'minimum'] ? ['tui', 'faults'] : 'tui', timeout : 60,
        # 'p' renders with OSMesa, whose internal allocations LeakSanitizer would report
        env : [render_lsan])
    endforeach
  endforeach
else
  warning('tmux not found (apt-get install tmux): the tui suite is left out')
endif

# The fuzz target needs clang's libFuzzer. Its parser sources are compiled into it (rather
# than linked from io_lib) so that -fsanitize=fuzzer instruments them for coverage; it needs
# no solver code, only the parameter table (and the method table's names: ode_methods.c).
if cc.get_id() == 'clang'
  fuzz_preset = executable('fuzz_preset',
    'fuzz_preset.c',
    files('..' / 'src' / 'io' / 'preset.c', '..' / 'src' / 'io' / 'io_error.c',
          '..' / 'src' / 'io' / 'suggest.c', '..' / 'src' / 'io' / 'settings.c', '..' / 'src' / 'io' / 'settings_render.c',
          '..' / 'src' / 'core' / 'gel_config.c', '..' / 'src' / 'core' / 'ode_methods.c',
          '..' / 'src' / 'core' / 'gel_error.c'),
    include_directories : [inc_core, inc_io],
    dependencies : [inih_dep, m_dep],
    c_args : ['-fsanitize=fuzzer'],
    link_args : ['-fsanitize=fuzzer'])
  test('fuzz_preset', bash, args : [files('fuzz.sh'), fuzz_preset, presets_dir, '60'],
    suite : 'fuzz', timeout : 150)
endif

# ---- faults: fault injection, hostile input, the checkpoint fuzzer --------------------
subdir('faults')

# ---- physics (solver core; these link only core_dep) -----------------------------------
subdir('physics')

# ---- rendering (src/render: OSMesa, headless) ----------------------------------------
subdir('render')
