/* Points as separate processes: command lines (--jobs), a Slurm array script (--sbatch),
 * one point (--point) and merging their result files (--collect). */
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "sweep_internal.h"
#include "sweep_point.h"

enum { LINE_MAX_ = 3 * SWEEP_PATH_MAX + 1024 };

/* s in single quotes for sh ('\'' for a quote inside). */
static void put_quoted(FILE *f, const char *s)
{
    fputc('\'', f);
    for (; *s; s++)
        fputs(*s == '\'' ? "'\\''" : (char[2]){ *s, 0 }, f);
    fputc('\'', f);
}

typedef struct {
    char exe[SWEEP_PATH_MAX], file[SWEEP_PATH_MAX], parts[SWEEP_PATH_MAX];
} job_paths;

/* Absolute paths, so that every line runs from any folder on any host sharing them. */
static io_status resolve(const sweep_opts *o, job_paths *jp, io_error *err)
{
    ssize_t n = readlink("/proc/self/exe", jp->exe, sizeof jp->exe - 1);
    if (n < 0)
        return io_fail(err, IO_EFAIL, "gelview: sweep: cannot find gelview itself: %s",
                       strerror(errno));
    jp->exe[n] = '\0';
    if (mkdir(o->parts, 0777) != 0 && errno != EEXIST)
        return io_fail(err, IO_EFAIL, "gelview: sweep: cannot create %s: %s", o->parts,
                       strerror(errno));
    if (!realpath(o->file, jp->file) || !realpath(o->parts, jp->parts))
        return io_fail(err, IO_EFAIL, "gelview: sweep: cannot resolve %s: %s", o->parts,
                       strerror(errno));
    return IO_OK;
}

static void print_line(FILE *f, const sweep_plan *pl, const job_paths *jp, long i,
                       const char *end)
{
    double v[SWEEP_MAX_AXES];
    sweep_point_values(pl, i, v);
    put_quoted(f, jp->exe);
    fputs(" sweep --point", f);
    for (int k = 0; k < pl->n_axes; k++) {
        char num[40], set[128];
        sweep_format_exact(v[k], num, sizeof num);
        snprintf(set, sizeof set, "%s=%s", pl->axis[k].d->key, num);
        fputs(" --set ", f);
        put_quoted(f, set);
    }
    char result[SWEEP_PATH_MAX + 32];
    snprintf(result, sizeof result, "%s/point_%07ld.csv", jp->parts, i);
    fputs(" --result ", f);
    put_quoted(f, result);
    fputc(' ', f);
    put_quoted(f, jp->file);
    fprintf(f, "%s\n", end);
}

/* s as print_quoted, its '%' doubled: Slurm expands %A, %a, ... in an --output path. */
static void put_slurm_path(FILE *f, const char *s)
{
    char *copy = malloc(2 * strlen(s) + 1), *c = copy;
    if (!copy)
        return put_quoted(f, s);  /* out of memory: as it is */
    for (; *s; s++)
        if ((*c++ = *s) == '%')
            *c++ = '%';
    *c = '\0';
    put_quoted(f, copy);
    free(copy);
}

/* Slurm's MaxArraySize from `scontrol show config` (the highest task index is one less),
 * or its default, 1001, where scontrol cannot say: not installed, or no controller to ask
 * (it then retries for a minute: 10 s is plenty for one that answers). */
static long max_array_size(void)
{
    FILE *p = popen("timeout 10 scontrol show config 2>/dev/null", "r");
    char line[256];
    long max = 0;
    while (p && fgets(line, sizeof line, p))
        if (sscanf(line, "MaxArraySize = %ld", &max) == 1)
            break;
    if (p)
        pclose(p);
    return max > 1 ? max : 1001;
}

static void print_sbatch_head(FILE *f, const sweep_opts *o, const job_paths *jp, long tasks)
{
    fprintf(f, "#!/bin/bash\n#SBATCH --job-name=gelview-sweep\n#SBATCH --array=1-%ld\n"
            "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n#SBATCH --output=", tasks);
    put_slurm_path(f, jp->parts);
    fputs("/slurm-%A_%a.out\n# Written by gelview sweep --sbatch: one array task per point "
          "without a result (or a few\n# in turn, where there are more points than Slurm's "
          "MaxArraySize allows tasks). When all\n# have run: gelview sweep --collect --output ", f);
    put_quoted(f, o->csv);
    fputc(' ', f);
    put_quoted(f, jp->file);
    fputs("\ncase \"$SLURM_ARRAY_TASK_ID\" in\n", f);
}

/* The rows the CSV and the result files hold. */
static io_status known_rows(const sweep_opts *o, const sweep_plan *pl, sweep_rows *rs,
                            io_error *err)
{
    io_status st = sweep_rows_init(rs, pl, err);
    if (st == IO_OK)
        st = sweep_rows_read(rs, pl, o->csv, 0, err);
    if (st == IO_OK && rs->n_done > 0)
        st = sweep_check_meta(o, pl, err);
    return st == IO_OK ? sweep_rows_read_dir(rs, pl, o->parts, err) : st;
}

/* The array script: task k (1 .. tasks) runs the points k, k + tasks, ... of those without
 * a result, in turn, so that an array of at most MaxArraySize - 1 tasks covers them all. */
static void print_sbatch(const sweep_opts *o, const sweep_plan *pl, const sweep_rows *rs,
                         const job_paths *jp)
{
    long todo = pl->n_points - rs->n_done, limit = max_array_size() - 1;
    long tasks = todo < limit ? todo : limit;
    long *left = malloc((size_t)(todo > 0 ? todo : 1) * sizeof *left), n = 0;
    for (long i = 0; left && i < pl->n_points; i++)
        if (!rs->row[i])
            left[n++] = i;
    if (n == 0 || !left) {
        free(left);
        return;
    }
    print_sbatch_head(stdout, o, jp, tasks);
    for (long k = 0; k < tasks; k++) {
        printf("%ld)\n", k + 1);
        for (long j = k; j < n; j += tasks) {
            fputs("    ", stdout);
            print_line(stdout, pl, jp, left[j], j + tasks < n ? " || failed=1" : " || failed=1 ;;");
        }
    }
    fputs("*) echo \"gelview-sweep: no point for task $SLURM_ARRAY_TASK_ID\" >&2\n   exit 1 ;;\n"
          "esac\nexit ${failed:-0}\n", stdout);
    if (tasks < todo && !o->quiet)
        fprintf(stderr, "gelview: sweep: %ld points in an array of %ld tasks (Slurm's "
                "MaxArraySize %ld): a task runs up to %ld points in turn\n", todo, tasks,
                limit + 1, (todo + tasks - 1) / tasks);
    free(left);
}

io_status sweep_jobs(const sweep_opts *o, const sweep_plan *pl, io_error *err)
{
    sweep_rows rs;
    job_paths jp;
    io_status st = known_rows(o, pl, &rs, err);
    if (st == IO_OK)
        st = resolve(o, &jp, err);
    if (st == IO_OK && o->mode == MODE_SBATCH)
        print_sbatch(o, pl, &rs, &jp);
    for (long i = 0; st == IO_OK && o->mode == MODE_JOBS && i < pl->n_points; i++)
        if (!rs.row[i])
            print_line(stdout, pl, &jp, i, "");
    if (st == IO_OK && (fflush(stdout) != 0 || ferror(stdout)))
        st = io_fail(err, IO_EFAIL, "gelview: sweep: cannot write the jobs: %s", strerror(errno));
    sweep_rows_free(&rs);
    return st;
}

/* ---- one point ---- */

/* The point --set names: every axis once, with a value of that axis exactly. */
static io_status point_of_sets(const sweep_opts *o, const sweep_plan *pl, double *v, long *i,
                               io_error *err)
{
    int given[SWEEP_MAX_AXES] = { 0 };
    for (int s = 0; s < o->n_sets; s++) {
        const char *eq = strchr(o->sets[s], '=');
        int k = 0;
        while (eq && k < pl->n_axes && (strlen(pl->axis[k].d->key) != (size_t)(eq - o->sets[s]) ||
                                        strncmp(pl->axis[k].d->key, o->sets[s], eq - o->sets[s])))
            k++;
        if (!eq || k == pl->n_axes || given[k]++ ||
            preset_parse_number(eq + 1, &v[k], NULL) != IO_OK)
            return io_fail(err, IO_EINPUT, "gelview: sweep: --set %s: not an axis of %s as "
                           "AXIS=VALUE (each once)", o->sets[s], pl->path);
    }
    if (o->n_sets != pl->n_axes)
        return io_fail(err, IO_EINPUT, "gelview: sweep: --point needs a --set for each of the "
                       "%d axes", pl->n_axes);
    if ((*i = sweep_point_index(pl, v)) < 0)
        return io_fail(err, IO_EINPUT, "gelview: sweep: the --set values are not a point of %s",
                       pl->path);
    return IO_OK;
}

/* header and row to result through a temporary name, so that it appears whole or not. */
static io_status write_result(const sweep_plan *pl, const char *result, const char *header,
                              const char *row, io_error *err)
{
    char id[64];  /* which configuration made it, for --collect (sweep_rows.h) */
    snprintf(id, sizeof id, "%s%s\n", SWEEP_CONFIG_LINE, pl->config_id);
    const char *parts[] = { id, header, row };
    return sweep_write_atomic(result, parts, 3, err);
}

io_status sweep_point_job(const sweep_opts *o, const sweep_plan *pl, io_error *err)
{
    double v[SWEEP_MAX_AXES];
    long i;
    io_status st = point_of_sets(o, pl, v, &i, err);
    if (st != IO_OK)
        return st;
#ifdef _OPENMP
    omp_set_num_threads(1);  /* one core per point, as in-process: the same rows */
#endif
    sweep_outcome out;
    char header[SWEEP_ROW_MAX], row[SWEEP_ROW_MAX];
    const volatile sig_atomic_t *stop = sweep_signals_install();
    st = sweep_run_point(pl, v, stop, &out);
    sweep_signals_restore();
    if (st != IO_OK)
        return sweep_signal_status(err);
    sweep_row_header(pl, header, sizeof header);
    sweep_row_format(pl, v, &out, row, sizeof row);
    return write_result(pl, o->result, header, row, err);
}

/* ---- collecting ---- */

io_status sweep_collect(const sweep_opts *o, const sweep_plan *pl, io_error *err)
{
    sweep_rows rs;
    io_status st = known_rows(o, pl, &rs, err);
    if (st == IO_OK)
        st = sweep_write_meta(o, pl, err);
    if (st == IO_OK)
        st = sweep_rows_write(&rs, pl, o->csv, err);
    if (st == IO_OK && rs.n_done < rs.n)
        st = io_fail(err, IO_EFAIL, "gelview: sweep: %s has %ld of %ld points: %ld %s no "
                     "result yet (run their --jobs lines, then --collect again)", o->csv,
                     rs.n_done, rs.n, rs.n - rs.n_done, rs.n - rs.n_done == 1 ? "has" : "have");
    else if (st == IO_OK && !o->quiet)
        fprintf(stderr, "sweep: %s has all %ld points\n", o->csv, rs.n);
    sweep_rows_free(&rs);
    return st;
}
