# Fault injection and hostile input (suite 'faults'; docs/guarantees.md "Guarantees under faults"): one
# test per case of faults.sh. Cases that need root, mknod or mount skip (exit 77) without
# them; CI runs as root, so there they run.
if python3.found()
  fault_cases = ['paths', 'temp_names', 'probe', 'full_disk', 'numeric', 'resume_row0',
                 'crafted', 'kill_resume', 'volume', 'signals', 'input', 'profiles',
                 # issue 23, in its order
                 'collide', 'sweep_paths', 'locks', 'sweep_full_disk', 'dev_full',
                 'resume_render', 'sweep_changed', 'collect_garbage', 'long_values', 'ranges',
                 'film_points', 'sweep_base', 'endless', 'overrides', 'panel_outputs',
                 'dt_init', 'small_ones']
  foreach c : fault_cases
    test('faults_' + c, bash,
      args : [files('faults.sh'), gelview, presets_dir, python3.full_path(), c],
      suite : 'faults', timeout : 120,
      # cases that render (collide, resume_render, small_ones): OSMesa's own leaks aside, and
      # LeakSanitizer's tracer without thread-local ranges, as the render tests run it
      env : [render_lsan])
  endforeach
endif

# KLU's out-of-memory is reported as such (an allocator that fails, installed for one call).
test('faults_klu_oom', executable('test_klu_oom', 'test_klu_oom.c', dependencies : [core_dep]),
  suite : 'faults')

# The checkpoint reader's fuzzer (clang builds only, like the preset fuzzer), 20 s here.
if cc.get_id() == 'clang'
  fuzz_checkpoint = executable('fuzz_checkpoint',
    'fuzz_checkpoint.c',
    files('..' / '..' / 'src' / 'io' / 'checkpoint.c', '..' / '..' / 'src' / 'io' / 'preset.c',
          '..' / '..' / 'src' / 'io' / 'out_lock.c', '..' / '..' / 'src' / 'io' / 'suggest.c',
          '..' / '..' / 'src' / 'io' / 'io_error.c', '..' / '..' / 'src' / 'core' / 'gel_config.c',
          '..' / '..' / 'src' / 'io' / 'settings.c', '..' / '..' / 'src' / 'io' / 'settings_render.c',
          '..' / '..' / 'src' / 'core' / 'ode_methods.c',
          '..' / '..' / 'src' / 'core' / 'gel_error.c'),
    include_directories : [inc_core, inc_io],
    dependencies : [inih_dep, m_dep, zlib_dep],
    c_args : ['-fsanitize=fuzzer'],
    link_args : ['-fsanitize=fuzzer'])
  test('fuzz_checkpoint', bash,
    args : [files('fuzz_checkpoint.sh'), fuzz_checkpoint, gelview, presets_dir, '20'],
    suite : ['fuzz', 'faults'], timeout : 120)
endif
