# Physics tests: each links only the solver core and compares with an exact solution, a
# conservation law, a convergence order or the paper's numbers (model.md).
support = static_library('physics_support', 'support.c', 'film_support.c',
  dependencies : [core_dep])
support_dep = declare_dependency(link_with : support, dependencies : [core_dep])

physics_tests = {
  'strong_acid_1d' : 'test_strong_acid.c',
  'weak_acid_1d' : 'test_weak_acid.c',
  'exact_diffusion' : 'test_exact_diffusion.c',
  'grid_convergence_1d' : 'test_grid_convergence.c',
  'esdirk_table' : 'test_esdirk.c',
  'ode_methods' : 'test_methods.c',
  'react_point' : 'test_react_point.c',
  'stability_1d' : 'test_stability.c',
  'explicit_limits' : 'test_explicit_limits.c',
  'film_2d' : 'test_film.c',
  'stokes_mode' : 'test_stokes.c',
  'film_convergence' : 'test_film_convergence.c',
  'biot_mode' : 'test_biot_mode.c',
  'film_jacobian' : 'test_film_jacobian.c',
  'film_options' : 'test_film_options.c',
  'tracer_1d' : 'test_tracer.c',
  'thread_tuner' : 'test_thread_tuner.c',
  'gmres' : 'test_gmres.c',
  'interface_flow' : 'test_interface_flow.c',
  'derived_film' : 'test_derived_film.c',
  'material' : 'test_material.c',
  'finite_1d' : 'test_finite.c',
  'geometry' : 'test_geometry.c',
}
foreach name, src : physics_tests
  exe = executable('test_' + name, src, dependencies : [support_dep])
  # One thread each: meson runs tests side by side, and OpenMP threads spinning on a
  # shared core slow everything down many times over.
  test(name, exe, suite : 'physics', timeout : 300, env : ['OMP_NUM_THREADS=1'])
endforeach

# Benchmark (not a pass/fail test): meson test -C build --benchmark -v
bench_1d = executable('bench_1d', 'bench_1d.c', bench_util, dependencies : [io_dep, support_dep],
  include_directories : inc_tests)
benchmark('bench_1d', bench_1d,
  args : [meson.project_source_root() / 'presets' / 'strong_acid_1d', gelview],
  timeout : 600)

bench_2d = executable('bench_2d', 'bench_2d.c', bench_util, dependencies : [io_dep],
  include_directories : inc_tests)
benchmark('bench_2d', bench_2d,
  args : [meson.project_source_root() / 'presets' / 'strong_acid'],
  env : ['GOMP_SPINCOUNT=10000'], timeout : 1200) # what gelview runs with (src/main.c)

# The model each scene needs (README, docs/model_effects.md): not a test, and slow (about 5 min
# of CPU, 7 to 45 min on a busy 2-core machine).
# OMP_NUM_THREADS=1 build/tests/physics/model_effects presets [--runs N] [SCENE[:T_END]...]
model_effects = executable('model_effects', 'model_effects.c', bench_util,
  dependencies : [io_dep], include_directories : inc_tests)

# Tests that load the shipped 1D presets: the derived quantities (the paper's numbers), and
# the presets' accuracy on variants of them (docs/benchmarks.md "Speed and accuracy"; `test_accuracy_1d
# STRONG WEAK all` measures every variant).
presets_1d = [meson.project_source_root() / 'presets' / 'strong_acid_1d',
              meson.project_source_root() / 'presets' / 'weak_acid_1d']
foreach name, src : { 'derived' : 'test_derived.c', 'accuracy_1d' : 'test_accuracy_1d.c' }
  exe = executable('test_' + name, src, dependencies : [io_dep, support_dep])
  test(name, exe, args : presets_1d, suite : 'physics', timeout : 300,
    env : ['OMP_NUM_THREADS=1'])
endforeach

# The 2D film's accuracy on variants of the shipped preset (docs/benchmarks.md "Speed and accuracy"): each
# variant costs a converged 2D run (~40 s of one core), so the test takes the variant nearest
# the bound; `test_accuracy_2d PRESET all` measures them all.
accuracy_2d = executable('test_accuracy_2d', 'test_accuracy_2d.c',
  dependencies : [io_dep, support_dep])
test('accuracy_2d', accuracy_2d,
  args : [meson.project_source_root() / 'presets' / 'strong_acid'],
  suite : ['physics', 'accuracy'], timeout : 600, env : ['OMP_NUM_THREADS=1'])
