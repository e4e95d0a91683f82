# gelview-bench (not installed): work-precision, convergence and stability of the
# integrators; CVODE is an optional comparator, the application never needs SUNDIALS.
bench_cvode_deps = []
bench_cvode_args = []
foreach name : ['sundials_cvode', 'sundials_sunlinsolklu', 'sundials_sunmatrixsparse',
                'sundials_nvecserial']
  bench_cvode_deps += cc.find_library(name, required : false)
endforeach
# SUNDIALS's KLU header includes <klu.h>, which Debian keeps in /usr/include/suitesparse.
bench_klu_inc = ['-isystem', '/usr/include/suitesparse']
bench_have_cvode = cc.has_header('cvode/cvode.h') and cc.has_header('sunlinsol/sunlinsol_klu.h',
  args : bench_klu_inc)
foreach d : bench_cvode_deps
  bench_have_cvode = bench_have_cvode and d.found()
endforeach
if bench_have_cvode
  bench_cvode_args = ['-DHAVE_CVODE'] + bench_klu_inc
else
  bench_cvode_deps = []
  message('SUNDIALS CVODE not found (apt-get install libsundials-dev): gelview-bench without it')
endif

gelview_bench = executable('gelview-bench',
  'main.c', 'run.c', 'cvode_run.c', 'sweep.c', 'reference.c', 'stability.c', bench_util,
  include_directories : [inc_tests],
  dependencies : [io_dep] + bench_cvode_deps,
  c_args : bench_cvode_args + [version_arg,
    '-DBENCH_PRESET_DIR="' + meson.project_source_root() / 'presets' + '"',
    '-DBENCH_GP_DIR="' + meson.current_source_dir() + '"'],
  install : false)

# Smoke test: --quick runs every path once on tiny problems and checks the CSVs (columns,
# finite errors) and, when gnuplot is there, that the charts were made. No timing checks.
test('bench_quick', bash,
  args : [files('check_quick.sh'), gelview_bench, meson.current_build_dir() / 'quick'],
  env : ['OMP_NUM_THREADS=1'],
  suite : 'bench', timeout : 120)

# The sweep measurements (meson test --benchmark, not in the test suite): the 32 x 32 map
# on one thread and on every core, and the resident set over 1000 runs.
benchmark('sweep_map', bash, args : [files('sweep_bench.sh'), gelview, presets_dir],
  timeout : 300)
benchmark('sweep_memory', bash, args : [files('sweep_memory.sh'), gelview, presets_dir],
  timeout : 300)
# The scaling sweeps' smoke run (scaling.sh --quick: three grids a sweep, tiny runs, about 15 s
# of callgrind; not in the test suite: valgrind cannot run the sanitizer builds). The real
# measurement: src/bench/rerun_benchmarks.sh (docs/benchmarks.md, "Scaling").
benchmark('scaling_quick', bash,
  args : [files('scaling.sh'), '--quick', gelview, presets_dir,
          meson.current_build_dir() / 'scaling_quick'],
  timeout : 300)

# Every chart in media/ redrawn from the committed CSVs into a temporary directory (the
# benchmark charts through gelview-bench --charts-only, the others by their gnuplot scripts):
# each made, a real PNG, and gnuplot quiet (tests/media.sh; skipped without gnuplot).
test('media', bash,
  args : [files('../../tests/media.sh'), gelview_bench, meson.project_source_root()],
  suite : 'media', timeout : 120)
